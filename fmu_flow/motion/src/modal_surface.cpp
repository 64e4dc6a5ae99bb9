#include <flexflight/motion/modal_surface.hpp>

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace ff::motion {

ModalSurface::ModalSurface(const ff::modal::ModalData& data, const std::vector<Vec3>& points_body)
    : num_modes_(static_cast<int>(data.modes.size())) {
  if (data.stations.size() < 2) throw std::invalid_argument("modal data: fewer than two nodes");
  const double s_first = data.stations.front();
  const double s_last = data.stations.back();
  const auto m = data.modes.size();
  arm_.reserve(points_body.size());
  translation_.reserve(points_body.size() * m);
  rotation_.reserve(points_body.size() * m);
  for (const Vec3& p : points_body) {
    const double s = std::clamp(-p.x(), s_first, s_last);
    arm_.push_back(p - Vec3(-s, 0.0, 0.0));
    for (std::size_t k = 0; k < m; ++k) {
      const ff::modal::ShapeSample sample = ff::modal::sample_shape(data, k, s);
      translation_.push_back(sample.translation);
      rotation_.push_back(sample.rotation);
    }
  }
}

void ModalSurface::evaluate(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                            SurfaceMotion& out) const {
  if (q.size() < num_modes_ || qdot.size() < num_modes_)
    throw std::invalid_argument("modal surface: " + std::to_string(num_modes_) +
                                " modal coordinates and rates needed, got " +
                                std::to_string(q.size()) + " and " + std::to_string(qdot.size()));
  const std::size_t n = arm_.size();
  const auto m = static_cast<std::size_t>(num_modes_);
  out.displacement.assign(n, Vec3::Zero());
  out.rotation.assign(n, Vec3::Zero());
  out.velocity.assign(n, Vec3::Zero());
  out.angular_velocity.assign(n, Vec3::Zero());
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 t = Vec3::Zero(), r = Vec3::Zero(), tdot = Vec3::Zero(), rdot = Vec3::Zero();
    for (std::size_t k = 0; k < m; ++k) {
      const auto ik = static_cast<Eigen::Index>(k);
      t += q[ik] * translation_[i * m + k];
      r += q[ik] * rotation_[i * m + k];
      tdot += qdot[ik] * translation_[i * m + k];
      rdot += qdot[ik] * rotation_[i * m + k];
    }
    out.displacement[i] = t + r.cross(arm_[i]);
    out.rotation[i] = r;
    out.velocity[i] = tdot + rdot.cross(arm_[i]);
    out.angular_velocity[i] = rdot;
  }
}

}  // namespace ff::motion
