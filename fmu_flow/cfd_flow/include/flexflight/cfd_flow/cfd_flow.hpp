// The Flow FMU's CFD model (model = cfd): the finite-volume solver (ff_cfd) on a mesh moved
// with the rigid body and deformed by the modal coordinates (ff_mesh_motion), loads from the
// wall pressure (ff::cfd::SurfaceLoads). No FMI code here.
//
// Frame: the mesh is solved in axes parallel to the inertial ones with the origin at the
// centroid (a frame translating with the centroid): nodes x = T_IB C_BM (x_el - cg), T_IB from
// the attitude quaternion, C_BM mesh -> body axes, x_el the elastically deformed mesh-axes
// nodes; grid velocities omega x x (+ the rotated elastic velocity); free stream = the air
// velocity relative to the centroid, wind_I - v_I. The rotation and the elastic motion enter as
// ALE grid motion (GCL-exact swept volumes); the centroid's translation enters through the far
// field (its acceleration's inertial force on the air in the frame is neglected).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <flexflight/cfd/boundary.hpp>
#include <flexflight/cfd/mesh.hpp>
#include <flexflight/cfd/partition_coupling.hpp>
#include <flexflight/cfd/solver.hpp>
#include <flexflight/cfd/surface_loads.hpp>
#include <flexflight/cfd/thread_pool.hpp>
#include <flexflight/cfd_flow/load_convergence.hpp>
#include <flexflight/motion/elastic_deformer.hpp>
#include <flexflight/motion/mesh_validity.hpp>
#include <flexflight/motion/rigid_motion.hpp>
#include "flexflight/modal/modal_data.hpp"

namespace ff::flow {

struct CfdSettings {
  double cfl = 20.0;          ///< pseudo-time CFL (dual time) and steady CFL
  int inner_iterations = 20;  ///< dual-time sub-iterations per physical step, at most
  double inner_drop = 2.0;    ///< orders of residual drop ending the sub-iterations
  /// Also end the sub-iterations when the loads' estimated error (load_convergence.hpp) is below
  /// this, relative (0: the residual drop alone).
  double inner_load_tolerance = 0.0;
  /// Start of a step's sub-iterations (SolverOptions::predictor): 0 the previous step's
  /// solution, 1 its linear extrapolation in time.
  int predictor = 0;
  int order = 2;  ///< 1 or 2
  /// cfd::ViscousModel's value: 0 Euler, 1 laminar Navier–Stokes with adiabatic no-slip walls
  /// (the mesh's wall patches; Sutherland's law at the air's temperature), 2 RANS with the
  /// Spalart–Allmaras model (one rank only).
  int viscous = 0;
  /// Newton–Krylov sub-iterations with this many GMRES vectors (SolverOptions::krylov_vectors);
  /// 0: LU-SGS sweeps. One rank only.
  int krylov_vectors = 0;
  double krylov_cfl = 200.0;    ///< pseudo-time CFL of the Newton–Krylov sub-iterations
  int steady_iterations = 300;  ///< the initial steady solution: at most this many iterations
  double steady_drop = 4.0;     ///< ... or this many orders
  /// The Venkatakrishnan limiter's reference length, m (SpatialOptions::ref_length: eps^2 =
  /// (K h / length)^3 scale^2): the body's diameter, as the CLI's grid studies use it. 0: the
  /// wall's largest extent across the axis (the diameter, or the span with fins).
  double limiter_length = 0.0;
  int threads = 2;
  double gamma = 1.4, gas_constant = 287.05;
};

/// The mesh options of a CFD run with these settings (viscous: the walls no-slip).
[[nodiscard]] cfd::MeshOptions cfd_mesh_options(const CfdSettings& settings);

/// The flight state a step needs, in the FMU's variables.
struct CfdInputs {
  Eigen::Vector3d v_air_I = Eigen::Vector3d::Zero();   ///< wind_I - v_I, m/s
  Eigen::Vector4d quat = Eigen::Vector4d(1, 0, 0, 0);  ///< scalar first, body -> inertial matrix
  Eigen::Vector3d omega_B = Eigen::Vector3d::Zero();
  Eigen::VectorXd q, qdot;  ///< modal coordinates (size n_modes)
  double density = 1.225, pressure = 101325.0;
};

struct CfdLoads {
  Eigen::Vector3d F_B = Eigen::Vector3d::Zero(), M_B = Eigen::Vector3d::Zero();
  Eigen::VectorXd Q;
  int inner_iterations = 0;  ///< of the last step (steady: iterations)
  double residual_drop = 0;  ///< orders dropped (steady, or the last step's sub-iterations)
  bool converged = false;    ///< the last step met inner_drop or inner_load_tolerance
  /// The last step's estimated load error (load_convergence.hpp; infinite when unknown).
  double load_error = 0.0;
};

/// The physical steps so far: how many missed the inner tolerance, and the worst of them.
struct CfdInnerStatistics {
  int steps = 0;
  int unconverged = 0;            ///< steps that ended at inner_iterations
  double worst_drop = 0.0;        ///< smallest residual drop of those, orders
  double worst_load_error = 0.0;  ///< largest estimated load error of those
};

/// Wall time of the physical steps so far, by part (s).
struct CfdStepCost {
  double motion = 0;      ///< mesh motion: IDW deformation, rigid placement, validity check
  double geometry = 0;    ///< new geometry, GCL swept volumes, operator update
  double iterations = 0;  ///< the sub-iterations (without the loads they ask for)
  double loads = 0;       ///< loads and Q_i
};

/// One partition of a distributed mesh (cfd/subdomain.hpp), for CfdFlow's partition
/// constructor; DistributedCfdFlow builds it.
struct CfdPartition {
  cfd::Mesh mesh;                              ///< own cells first, then the halo
  std::vector<int> global_node;                ///< per node of mesh, its node in the whole mesh
  cfd::PartitionCoupling* coupling = nullptr;  ///< halo exchange and sums; outlives the CfdFlow
};

class CfdFlow {
 public:
  /// Mesh axes: nose at the origin, x aft, z up; the centroid at x = x_cg. `modal` (may be
  /// null when n_modes = 0) gives the elastic deformation and the mode shapes of Q.
  CfdFlow(const std::filesystem::path& mesh_file, double x_cg, const CfdSettings& settings,
          const modal::ModalData* modal, int n_modes);
  /// The same on one partition of `whole` (needed during construction only: the wall of the
  /// mesh deformation and the limiter's length scale are the whole mesh's). Every call is then
  /// collective over the partitions, with the same arguments on each: each moves and solves its
  /// part (block Jacobi LU-SGS across partitions), the loads and Q are the whole body's on every
  /// partition, and an error on one partition (an inverted cell, a non-physical state) is thrown
  /// on every partition.
  CfdFlow(const cfd::Mesh& whole, CfdPartition partition, double x_cg, const CfdSettings& settings,
          const modal::ModalData* modal, int n_modes);

  /// Places the mesh at the inputs' attitude and deformation and solves for the steady flow
  /// there from the current solution (uniform free stream the first time).
  const CfdLoads& steady(const CfdInputs& in);
  /// One physical step dt: the mesh moved to the attitude and deformation of `end` (the pose at
  /// the end of the step), BDF2 dual time.
  const CfdLoads& step(const CfdInputs& end, double dt);
  [[nodiscard]] const CfdLoads& loads() const { return loads_; }
  [[nodiscard]] const CfdInnerStatistics& inner_statistics() const { return inner_; }
  [[nodiscard]] const CfdStepCost& cost() const { return cost_; }

  /// Cells of the whole mesh.
  [[nodiscard]] int cells() const {
    return coupling_ != nullptr ? static_cast<int>(coupling_->total_cells()) : mesh_.num_cells();
  }
  /// <prefix>.vtu and <prefix>_surface.vtp (a partition: its own cells).
  void write_vtk(const std::string& prefix, double p_inf, double q_inf) const;

  void save(std::vector<char>& bytes) const;
  void restore(const std::vector<char>& bytes);

 private:
  /// whole: null when reference is the whole mesh.
  CfdFlow(cfd::Mesh reference, const cfd::Mesh* whole, const std::vector<int>& global_node,
          cfd::PartitionCoupling* coupling, const std::string& mesh_name, double x_cg,
          const CfdSettings& settings, const modal::ModalData* modal, int n_modes);
  /// Nodes and velocities of the mesh at the inputs' pose; a partition checks its cells (the
  /// error, on any partition, thrown on all).
  void place(const CfdInputs& in, std::vector<cfd::Vec3>& nodes,
             std::vector<cfd::Vec3>& velocities);
  [[nodiscard]] cfd::Vec5 freestream(const CfdInputs& in) const;
  void compute_loads(const CfdInputs& in);

  CfdSettings settings_;
  cfd::Mesh reference_, mesh_;
  motion::BodyPlacement placement_;
  motion::RigidMotion rigid_;
  modal::ModalData modal_;  ///< the first n_modes modes
  std::unique_ptr<motion::ElasticDeformer> deformer_;
  cfd::PartitionCoupling* coupling_ = nullptr;      ///< a partition's; null on a whole mesh
  std::unique_ptr<motion::MeshValidity> validity_;  ///< a partition's cell check
  std::unique_ptr<cfd::SurfaceLoads> surface_;
  std::vector<std::vector<cfd::Vec3>> shapes_;  ///< per mode, per wall face, body axes
  cfd::Gas gas_;
  cfd::ThreadPool pool_;
  std::unique_ptr<cfd::BoundaryConditions> bc_;
  std::unique_ptr<cfd::Solver> solver_;
  CfdLoads loads_;
  std::unique_ptr<LoadConvergence> convergence_;
  CfdInnerStatistics inner_;
  CfdStepCost cost_;
  int n_modes_ = 0;
  bool solved_ = false;
};

}  // namespace ff::flow
