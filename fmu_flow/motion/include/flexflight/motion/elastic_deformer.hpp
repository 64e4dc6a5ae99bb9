#pragma once
// Elastic deformation of a CFD mesh in its own (mesh) axes: the wall nodes move as the modal
// surface says (or as given), every other boundary node stays, and the interior follows by the
// Luke et al. inverse-distance weighting with rotations; the result is checked cell by cell.
// Rigid motion is applied afterwards by RigidMotion::place on the deformed nodes.
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <vector>

#include <flexflight/cfd/mesh.hpp>
#include <flexflight/motion/idw_interpolation.hpp>
#include <flexflight/motion/mesh_validity.hpp>
#include <flexflight/motion/modal_surface.hpp>
#include <flexflight/motion/rigid_motion.hpp>

namespace ff::motion {

struct DeformerOptions {
  IdwParameters idw;
  double l_def_factor = 1.0;   ///< L_def = factor * diagonal of the wall nodes' bounding box
  bool check_validity = true;  ///< MeshValidity::require after every deformation
};

/// Deformed nodes and their elastic velocities, mesh axes.
struct DeformedMesh {
  std::vector<Vec3> nodes;
  std::vector<Vec3> velocity;
  double alpha = 0.0;  ///< Luke et al.'s blending used
  double max_wall_displacement = 0;
};

class ElasticDeformer {
 public:
  /// `modal` (may be null) gives the wall motion for deform_modal. `targets`: the mesh nodes
  /// whose deformed positions and velocities deform() returns, in that order (empty: every node,
  /// in mesh order); the wall and the interpolation stay the whole mesh's. A partition of a
  /// distributed mesh gives its nodes' whole-mesh numbers (Subdomain::global_node) and checks its
  /// cells itself: with targets, options.check_validity must be false, and the deformer keeps no
  /// reference to the mesh.
  ElasticDeformer(const ff::cfd::Mesh& mesh, const BodyPlacement& placement,
                  const ff::modal::ModalData* modal, DeformerOptions options = {},
                  const std::vector<int>& targets = {});

  /// Wall nodes (mesh node indices) in the order of the wall motion arrays.
  [[nodiscard]] const std::vector<int>& wall_nodes() const { return wall_nodes_; }
  [[nodiscard]] const std::vector<int>& fixed_nodes() const { return fixed_nodes_; }
  [[nodiscard]] const IdwInterpolation& idw() const { return *idw_; }

  /// Wall motion given per wall node in mesh axes (rotation = small rotation vector).
  const DeformedMesh& deform(const SurfaceMotion& wall_motion);
  /// Wall motion from the modal coordinates (body axes in the modal data).
  const DeformedMesh& deform_modal(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot);
  /// The IDW sums direct (exact) or by the tree, as configured.
  void set_direct(bool direct) { direct_ = direct; }

 private:
  BodyPlacement placement_;
  DeformerOptions options_;
  std::vector<int> wall_nodes_, fixed_nodes_;
  std::vector<Vec3> reference_;  ///< reference positions of the output nodes
  /// Output slots of the wall nodes (-1: not an output) and of the interior points.
  std::vector<int> wall_slot_, interior_slot_;
  std::vector<Vec3> interior_points_;  ///< every interior node of the mesh
  std::vector<char> wanted_;           ///< with targets: the interior points that are targets
  std::unique_ptr<IdwInterpolation> idw_;
  std::unique_ptr<ModalSurface> modal_;
  std::unique_ptr<MeshValidity> validity_;
  DeformedMesh result_;
  bool direct_ = false;
};

}  // namespace ff::motion
