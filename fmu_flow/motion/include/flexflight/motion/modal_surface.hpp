#pragma once
// Elastic surface displacement from modal data (the paper's Eq. 11, w = sum Phi_i q_i): the beam's
// translations t(s) and small rotations theta(s) (body axes, interpolated between the beam
// stations by ff::modal::sample_shape) carried to every surface point of the cross-section at
// station s:  d = sum_i q_i (t_i(s) + theta_i(s) x arm),  arm = point - axis point at s.
// Velocities likewise from qdot. Points beyond the beam's ends move rigidly with the end section.
#include <Eigen/Core>
#include <vector>

#include <flexflight/motion/rigid_motion.hpp>
#include "flexflight/modal/modal_data.hpp"

namespace ff::motion {

/// Displacement, small rotation vector and their rates at the surface points, body axes.
struct SurfaceMotion {
  std::vector<Vec3> displacement;
  std::vector<Vec3> rotation;
  std::vector<Vec3> velocity;
  std::vector<Vec3> angular_velocity;
};

class ModalSurface {
 public:
  /// `points_body`: surface points in body axes relative to the nose (station s = -x); the beam
  /// axis is the body x axis. Samples every mode at every point once.
  ModalSurface(const ff::modal::ModalData& data, const std::vector<Vec3>& points_body);

  [[nodiscard]] int num_modes() const { return num_modes_; }
  [[nodiscard]] int num_points() const { return static_cast<int>(arm_.size()); }

  /// Modal coordinates q and rates qdot (size >= used modes; extra entries ignored, missing
  /// modes refused with std::invalid_argument).
  void evaluate(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot, SurfaceMotion& out) const;

 private:
  int num_modes_ = 0;
  std::vector<Vec3> arm_;
  // Per point, per mode: translation and rotation of the section (point-major).
  std::vector<Vec3> translation_;
  std::vector<Vec3> rotation_;
};

}  // namespace ff::motion
