#include <flexflight/aero/coefficient_model.hpp>

#include <Eigen/Geometry>

#include <cmath>

namespace ff::aero {

CoefficientModel::CoefficientModel(CoefficientTable table, const ReferenceGeometry& ref)
    : table_(std::move(table)), ref_(ref) {
  ref_.check();
}

AeroLoads CoefficientModel::loads(const FlightCondition& fc, double roll_deflection) const {
  AeroLoads out;
  const double V = fc.speed;
  if (!(V > 0)) return out;
  const AeroCoefficients c = table_.at(fc.mach);
  const double v = fc.v_B.y(), w = fc.v_B.z();
  const double d = ref_.diameter;
  const double qs = fc.qbar * ref_.area;
  const double qsd = qs * d;
  const double P = fc.omega_B.x() * d / V;
  const double sin2 = (v * v + w * w) / (V * V);
  const double sin_total = std::sqrt(sin2);
  const double CN = c.CNa + c.CN2 * sin_total;  // normal force per unit sin(alpha_t)
  const double Cm = c.Cma + c.Cm2 * sin_total;

  out.F_B = {-qs * (c.CX0 + c.CX2 * sin2), -qs * CN * v / V + qs * P * c.CNpa * w / V,
             -qs * CN * w / V - qs * P * c.CNpa * v / V};
  const Eigen::Vector3d m_ref =
      qsd * (Cm * Eigen::Vector3d(0.0, w, -v) / V + P * c.Cmpa * Eigen::Vector3d(0.0, v, w) / V);
  const Eigen::Vector3d arm(ref_.x_cg - ref_.x_ref, 0.0, 0.0);
  out.M_B = m_ref + arm.cross(out.F_B);
  out.M_B.x() += qsd * (c.Cld * roll_deflection + c.Clp * P);
  out.M_B.y() += qsd * c.Cmq * fc.omega_B.y() * d / V;
  out.M_B.z() += qsd * c.Cmq * fc.omega_B.z() * d / V;
  return out;
}

}  // namespace ff::aero
