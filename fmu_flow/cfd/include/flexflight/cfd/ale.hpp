#pragma once
// Arbitrary Lagrangian-Eulerian (moving-mesh) geometry: the mesh geometry recomputed for new node
// positions, the volumes swept by the faces between time levels, and face grid speeds that satisfy
// the discrete geometric conservation law (GCL) of BDF1/BDF2 dual time stepping.
#include <vector>

#include <flexflight/cfd/mesh.hpp>

namespace ff::cfd {

class StateWriter;
class StateReader;

/// Sets mesh.nodes = nodes and recomputes cell volumes and centroids and face normals, areas and
/// centroids (the same formulas as Mesh::build). Throws MeshError naming the gmsh element if a
/// cell became inverted or flat (smallest sub-tetrahedron <= 0).
void update_mesh_geometry(Mesh& mesh, const std::vector<Vec3>& nodes);

/// Signed volume swept by face f when its nodes move linearly from x0 to x1 (node arrays of the
/// mesh), positive for a motion along the face normal (out of the owner). It is the volume of
/// the closed polyhedron bounded by the face at x1, the face at x0 and the ruled side quads of
/// its edges, each polygon fanned about its node mean like the cells' faces in cell_geometry, so
/// that for every cell V(x1) - V(x0) = sum over its faces of +-sweptVolume, to round-off.
[[nodiscard]] double face_swept_volume(const Mesh& mesh, int face, const std::vector<Vec3>& x0,
                                       const std::vector<Vec3>& x1);

/// How the normal grid speed of a face is obtained on a moving mesh.
enum class GridFlux {
  SweptVolume,  ///< from the swept volumes with the BDF weights (GCL exact; the default)
  NodeVelocity  ///< node velocities at n+1 dotted with the n+1 normal (violates the GCL; tests)
};

/// The moving-mesh state of a solver: node positions and cell volumes at n-1 and n, the swept
/// volumes of the last step, and the face grid speeds of the current step.
class AleGeometry {
 public:
  explicit AleGeometry(Mesh& mesh);

  /// Node positions at the end of the next physical step and, optionally (empty: none), their
  /// velocities there. Without velocities the grid velocity of a node is the BDF difference of
  /// its positions.
  void set_next_nodes(std::vector<Vec3> nodes, std::vector<Vec3> velocities = {});

  /// Moves the mesh from level n to n+1 (the nodes of set_next_nodes, or the current ones) for a
  /// step dt, BDF2 weights if bdf2 (else BDF1), and computes per face the normal grid speed
  /// vgn and the grid velocity vector vg (normal part vgn, tangential part from the nodes).
  /// BDF2: vgn A^{n+1} dt = 3/2 d_v^{n,n+1} - 1/2 d_v^{n-1,n} (BDF1: d_v^{n,n+1}), so that
  /// sum over a cell's faces of vgn A = (3/2 V^{n+1} - 2 V^n + 1/2 V^{n-1}) / dt.
  void advance(double dt, bool bdf2, GridFlux mode, std::vector<double>& vgn,
               std::vector<Vec3>& vg);

  /// Cell volumes at n (before the last advance's new level) and n-1.
  [[nodiscard]] const std::vector<double>& volume_n() const { return vol_n_; }
  [[nodiscard]] const std::vector<double>& volume_nm1() const { return vol_nm1_; }

  /// Levels, swept volumes and pending nodes, for Solver::save_state (solver_state.cpp).
  void save_state(StateWriter& out) const;
  void restore_state(StateReader& in);

 private:
  Mesh& mesh_;
  std::vector<Vec3> x_nm1_, x_n_, next_, next_velocity_;
  std::vector<double> vol_n_, vol_nm1_;
  std::vector<double> swept_prev_, swept_;  ///< per face, d_v^{n-1,n} and d_v^{n,n+1}
  bool pending_ = false;
};

}  // namespace ff::cfd
