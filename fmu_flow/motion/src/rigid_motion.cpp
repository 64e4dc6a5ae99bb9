#include <flexflight/motion/rigid_motion.hpp>

#include <cstddef>

namespace ff::motion {

Mat3 body_to_inertial(const Eigen::Vector4d& q) {
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
}

Mat3 RigidMotion::inertial_from_mesh(const RigidPose& pose) const {
  return body_to_inertial(pose.quat) * placement_.body_from_mesh;
}

void RigidMotion::place(const RigidPose& pose, const std::vector<Vec3>& mesh_nodes,
                        const std::vector<Vec3>* elastic_velocity, std::vector<Vec3>& positions,
                        std::vector<Vec3>& velocities) const {
  const Mat3 t = inertial_from_mesh(pose);
  const Vec3 omega = body_to_inertial(pose.quat) * pose.omega_B;
  positions.resize(mesh_nodes.size());
  velocities.resize(mesh_nodes.size());
  for (std::size_t i = 0; i < mesh_nodes.size(); ++i) {
    const Vec3 arm = t * (mesh_nodes[i] - placement_.cg_mesh);
    positions[i] = pose.r_I + arm;
    velocities[i] = pose.v_I + omega.cross(arm);
    if (elastic_velocity != nullptr) velocities[i] += t * (*elastic_velocity)[i];
  }
}

}  // namespace ff::motion
