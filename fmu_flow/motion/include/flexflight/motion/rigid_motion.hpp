#pragma once
// Rigid motion of every mesh node (the paper's Eq. 1-2), no remeshing:
//   r = r0 + dr_cg + (T - I)(r0 - r0_cg)  ==  r_cg + T (r0 - r0_cg),
// with T the rotation from the reference placement to the current one, and the node velocities
// for the ALE flux, v = v_cg + omega x (r - r_cg).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <utility>
#include <vector>

namespace ff::motion {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

/// Where the mesh sits in the body: mesh axes -> body axes (x forward, y right, z down), the
/// centroid and the nose in mesh coordinates. A CFD mesh with x aft and z up has
/// body_from_mesh = diag(-1, 1, -1).
struct BodyPlacement {
  Mat3 body_from_mesh = Mat3::Identity();
  Vec3 cg_mesh = Vec3::Zero();
  Vec3 nose_mesh = Vec3::Zero();
};

/// The rigid-body state as the RigidBody FMU outputs it (DESIGN.md frames): centroid position and
/// velocity in inertial axes, the unit quaternion (scalar first) of the inertial->body rotation,
/// i.e. the one whose matrix takes body components to inertial ones, and omega in body axes.
struct RigidPose {
  Vec3 r_I = Vec3::Zero();
  Vec3 v_I = Vec3::Zero();
  Eigen::Vector4d quat = Eigen::Vector4d(1.0, 0.0, 0.0, 0.0);  ///< w, x, y, z
  Vec3 omega_B = Vec3::Zero();
};

/// Body-to-inertial matrix of a (normalised) scalar-first quaternion.
[[nodiscard]] Mat3 body_to_inertial(const Eigen::Vector4d& quat_wxyz);

class RigidMotion {
 public:
  explicit RigidMotion(BodyPlacement placement) : placement_(std::move(placement)) {}

  /// Mesh coordinates -> inertial axes at a pose: r = r_cg + T_IB C_BM (x - cg).
  /// `mesh_nodes` may be already elastically deformed (mesh axes); `elastic_velocity` (mesh axes,
  /// may be null) is added rotated. Outputs are resized.
  void place(const RigidPose& pose, const std::vector<Vec3>& mesh_nodes,
             const std::vector<Vec3>* elastic_velocity, std::vector<Vec3>& positions,
             std::vector<Vec3>& velocities) const;

  /// Rotation taking mesh axes to inertial axes at a pose.
  [[nodiscard]] Mat3 inertial_from_mesh(const RigidPose& pose) const;
  /// The centroid's inertial position at a pose (= pose.r_I).
  [[nodiscard]] const BodyPlacement& placement() const { return placement_; }

 private:
  BodyPlacement placement_;
};

}  // namespace ff::motion
