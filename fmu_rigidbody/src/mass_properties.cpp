#include <flexflight/rigidbody/mass_properties.hpp>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ff::rb {

Eigen::Matrix3d InertiaParameters::tensor() const {
  Eigen::Matrix3d j;
  j << Ixx, -Ixy, -Ixz,  //
      -Ixy, Iyy, -Iyz,   //
      -Ixz, -Iyz, Izz;
  return j;
}

MassProperties::MassProperties(double mass, const Eigen::Matrix3d& inertia)
    : mass_(mass), inertia_(inertia) {
  if (!std::isfinite(mass) || mass <= 0.0) {
    std::ostringstream msg;
    msg << "mass must be finite and > 0 kg, got " << mass;
    throw std::invalid_argument(msg.str());
  }
  if (!inertia.allFinite()) {
    throw std::invalid_argument("inertia (Ixx, Iyy, Izz, Ixy, Ixz, Iyz) has a non-finite entry");
  }
  const double scale = inertia.cwiseAbs().maxCoeff();
  if ((inertia - inertia.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale) {
    throw std::invalid_argument("inertia tensor is not symmetric");
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d& principal = eig.eigenvalues();
  // Positive definite, with a margin against round-off: a tensor whose
  // smallest principal moment is 1e-12 of the largest cannot be inverted usefully.
  if (!(principal.minCoeff() > 1e-12 * scale)) {
    std::ostringstream msg;
    msg << "inertia (Ixx, Iyy, Izz, Ixy, Ixz, Iyz) is not positive definite: principal moments "
        << principal[0] << ", " << principal[1] << ", " << principal[2] << " kg m^2";
    throw std::invalid_argument(msg.str());
  }
  inertia_inverse_ = inertia.inverse();
}

}  // namespace ff::rb
