#pragma once
// Time integration: steady local time stepping and unsteady dual time stepping (BDF2), both with
// implicit LU-SGS; stops on non-physical states.
#include <functional>
#include <memory>
#include <stdexcept>

#include <flexflight/cfd/ale.hpp>
#include <flexflight/cfd/krylov_solver.hpp>
#include <flexflight/cfd/lusgs.hpp>
#include <flexflight/cfd/spatial_operator.hpp>
#include <flexflight/cfd/turbulence_transport.hpp>

namespace ff::cfd {

struct SolverOptions {
  double cfl = 50.0;
  double cfl_start = 5.0;
  int cfl_ramp_iterations = 50;  ///< linear ramp from cfl_start to cfl
  int max_iterations = 5000;
  double residual_drop = 8.0;  ///< steady: stop after this many orders (all equations)
  /// Steady: stop with DivergedError when the residual rises this many orders above its first
  /// value (0: never).
  double divergence_rise = 4.0;
  double limiter_freeze_drop = 4.0;  ///< freeze the limiter after this many orders (0: never)
  int blocks = 2;                    ///< LU-SGS sweep blocks
  double omega = 1.0;                ///< LU-SGS relaxation
  /// > 1: line-implicit LU-SGS through the lines of cells whose anisotropy (largest over
  /// smallest face area / centroid distance) is at least this (ImplicitLines; stretched
  /// boundary layers); 0: point LU-SGS.
  double line_anisotropy = 0.0;
  /// Largest fraction by which one update may lower a cell's density or pressure; larger
  /// decreases are scaled down (halving the update; no update when 30 halvings do not do), and
  /// the cell's next pseudo-time step shrinks by the same factor (regrowing 20 % an iteration).
  /// 0 switches this off.
  double update_limit = 0.5;
  /// Local first order: a cell whose update the update limit scaled reconstructs piecewise
  /// constant for this many iterations (renewed while it recurs; for good once the limiter is
  /// frozen, and in steady runs when steady_hold_permanent). 0 switches this off.
  int local_first_order_hold = 50;
  /// Steady runs: a cell held at first order stays so for good. A renewed hold switches the
  /// cell between first and second order again and again where the update keeps being scaled
  /// (the corners of a base wake): a limit cycle that keeps the loads from settling.
  bool steady_hold_permanent = true;
  /// Steady first-order start (order 2 only): first order until the residual fell
  /// first_order_drop orders or for first_order_iterations iterations, whichever comes first
  /// (0 and 0: no first-order start).
  int first_order_iterations = 0;
  double first_order_drop = 0.0;
  /// Newton–Krylov: each pseudo-time iteration solves (V/dtau + dR*/dU) dU = -R* by matrix-free
  /// GMRES with this many Krylov vectors (finite-difference Jacobian-vector products of the
  /// residual with the limiter values held, right-preconditioned by the LU-SGS sweep); 0: the
  /// LU-SGS sweep alone. One partition only (a distributed solver refuses it).
  int krylov_vectors = 0;
  double krylov_tolerance = 0.1;  ///< GMRES's relative residual reduction per Newton step
  /// Steady runs: LU-SGS until the residual fell this many orders (at second order), then
  /// Newton–Krylov with the limiter frozen. With the default, limiter_freeze_drop's 4, the
  /// limiter freezes where LU-SGS alone freezes it and both reach the same solution (an earlier
  /// freeze keeps the limiter values of a less converged state: on the cone slice p_c moves by
  /// 0.1-0.3 %). Dual-time steps use Newton–Krylov from their first sub-iteration, with that
  /// sub-iteration's limiter values.
  double krylov_start_drop = 4.0;
  /// Largest pseudo-time CFL of the Newton–Krylov iterations: dual time uses it from the first
  /// sub-iteration; steady runs grow the CFL from where Newton–Krylov began in proportion to
  /// the residual's fall (switched evolution relaxation) up to it.
  double krylov_cfl = 200.0;
  // Unsteady dual time stepping
  int inner_iterations = 40;
  double inner_drop = 3.0;  ///< orders per physical step
  /// Where the sub-iterations of a physical step start: 0 at the previous step's solution U^n;
  /// 1 at its linear extrapolation U^n + (dt / dt_prev)(U^n - U^(n-1)) (cell by cell; a cell whose
  /// extrapolated density or pressure falls below half its U^n value starts at U^n). The
  /// sub-iterations stop at a drop relative to their first residual, so what they leave
  /// unconverged scales with the distance of the start from the step's solution: from U^n that is
  /// O(dt) a step, and a systematic lag (a rotating mesh's flow behind the body) adds up over the
  /// steps to an O(dt) error of the flight; from the extrapolation it is O(dt^2) a step.
  int predictor = 0;
  /// Moving mesh: normal grid speeds from swept volumes (GCL) or, for tests only, node velocities.
  GridFlux grid_flux = GridFlux::SweptVolume;
  /// RANS (SpatialOptions::viscous = SpalartAllmaras): the nu~ equation, one implicit step after
  /// every mean-flow update at the same pseudo-time step (TurbulenceTransport).
  TurbulenceOptions turbulence;
};

/// A non-physical state (NaN, rho <= 0 or p <= 0) after an update; the solution kept in the solver
/// is the last good one.
class NonPhysicalStateError : public std::runtime_error {
 public:
  NonPhysicalStateError(const std::string& what, int cell, std::int64_t element, int iteration)
      : std::runtime_error(what), cell_(cell), element_(element), iteration_(iteration) {}
  [[nodiscard]] int cell() const { return cell_; }
  [[nodiscard]] std::int64_t element() const { return element_; }
  [[nodiscard]] int iteration() const { return iteration_; }

 private:
  int cell_;
  std::int64_t element_;
  int iteration_;
};

/// The steady residual rose past SolverOptions::divergence_rise: the run diverged.
class DivergedError : public std::runtime_error {
 public:
  DivergedError(const std::string& what, int iteration)
      : std::runtime_error(what), iteration_(iteration) {}
  [[nodiscard]] int iteration() const { return iteration_; }

 private:
  int iteration_;
};

struct IterationRecord {
  int iteration = 0;  ///< pseudo-time iteration (counted across physical steps)
  int time_step = 0;  ///< physical step (0 for steady)
  Vec5 residual;      ///< RMS of R_i / V_i per equation
  /// RANS: RMS of the nu~ equation's R_i / V_i (m^2/s^2) before this iteration's update; 0
  /// otherwise.
  double turbulence_residual = 0;
  /// relative_residual(residual, first residual); RANS: the larger of that and the nu~
  /// residual relative to its largest so far (steady) or its first in the step (dual time).
  double relative = 1;
  double cfl = 0;
  int first_order_cells = 0;  ///< cells reconstructed piecewise constant
};

/// What the last physical step (Solver::advance) did.
struct StepReport {
  int iterations = 0;            ///< sub-iterations
  int krylov_iterations = 0;     ///< GMRES iterations over the sub-iterations (Newton–Krylov)
  double orders_dropped = 0.0;   ///< residual drop over the step's sub-iterations
  bool converged = false;        ///< inner_drop reached, or the caller's stop said so
  double geometry_seconds = 0;   ///< moving the mesh: geometry, GCL swept volumes, operator update
  double iteration_seconds = 0;  ///< the sub-iterations (with the monitor and stop calls)
};

struct SteadyResult {
  int iterations = 0;
  int krylov_iterations = 0;  ///< GMRES iterations in all (Newton–Krylov)
  double orders_dropped = 0.0;
  bool converged = false;
};

/// Largest of the mass, momentum-vector and energy residuals relative to the first ones.
[[nodiscard]] double relative_residual(const Vec5& rms, const Vec5& first);

class Solver {
 public:
  using Monitor = std::function<void(const IterationRecord&)>;
  /// Asked after every sub-iteration of a physical step whether the step has converged by the
  /// caller's measure (e.g. its loads); with a coupling it must answer the same on every
  /// partition.
  using InnerStop = std::function<bool(const IterationRecord&)>;

  /// With a coupling, the mesh is one partition of a distributed mesh (partition_coupling.hpp):
  /// the solver updates its own cells (LU-SGS within them: block Jacobi across partitions, the
  /// halo's increments taken as zero), copies the halo's new states from their owners after each
  /// update, and sums residual norms and first-order counts over all partitions. Every partition
  /// then takes the same decisions (CFL, limiter freeze, stop) at the same iteration.
  Solver(const Mesh& mesh, const Gas& gas, const BoundaryConditions& bc,
         const SpatialOptions& spatial, const SolverOptions& options, ThreadPool& pool,
         PartitionCoupling* coupling = nullptr);
  /// A solver whose mesh may move (set_node_positions); the same as the fixed-mesh solver until
  /// node positions are given. With a coupling, every partition moves its own mesh (own and halo
  /// cells) to the same whole-mesh motion, and an inverted cell on any partition stops all.
  Solver(Mesh& mesh, const Gas& gas, const BoundaryConditions& bc, const SpatialOptions& spatial,
         const SolverOptions& options, ThreadPool& pool, PartitionCoupling* coupling = nullptr);

  void initialise(const Vec5& primitive);
  void initialise(const std::function<Vec5(const Vec3&)>& primitive_at);
  [[nodiscard]] StateField& state() { return u_; }
  [[nodiscard]] const StateField& state() const { return u_; }
  [[nodiscard]] SpatialOperator& spatial() { return spatial_; }
  [[nodiscard]] const SpatialOperator& spatial() const { return spatial_; }
  /// RANS: the nu~ field and its transport (nullptr otherwise).
  [[nodiscard]] const TurbulenceTransport* turbulence() const { return turbulence_.get(); }
  [[nodiscard]] TurbulenceTransport* turbulence() { return turbulence_.get(); }
  /// The lines of the line-implicit sweep (nullptr: point sweeps).
  [[nodiscard]] const ImplicitLines* implicit_lines() const { return lusgs_.lines(); }
  [[nodiscard]] SolverOptions& options() { return options_; }
  /// Primitive state of the current solution.
  [[nodiscard]] StateField primitive() const;

  /// Steady state by local time stepping; throws NonPhysicalStateError or DivergedError. The
  /// residual drop is measured against the first residual of the solver's first steady run, so
  /// that a run from an earlier solution (the same body at a nearby state) stops when it is as
  /// converged as a run from the free stream, not residual_drop orders below where it started.
  SteadyResult run_steady(const Monitor& monitor = {});
  /// One physical step dt of BDF2 dual time stepping (BDF1 on the first step); returns the
  /// inner iterations used. The sub-iterations end after inner_iterations, when the residual
  /// fell inner_drop orders, or when `stop` (may be empty) returns true.
  int advance(double dt, const Monitor& monitor = {}, const InnerStop& stop = {});
  /// The last physical step's iterations, convergence and wall times.
  [[nodiscard]] const StepReport& last_step() const { return last_step_; }
  [[nodiscard]] double time() const { return time_; }

  /// Moving mesh (ALE, needs the Mesh& constructor): node positions (mesh.nodes order) at the
  /// end of the next physical step, optionally their velocities there (empty: BDF differences of
  /// the positions; they only set the tangential grid velocity of the faces, the normal one
  /// comes from the swept volumes). The next advance(dt) moves the mesh, recomputes its geometry
  /// and solves the ALE equations on it; a step without new positions keeps the mesh where it
  /// is. Throws std::logic_error for a solver on a const mesh; advance throws MeshError for an
  /// inverted cell (on every partition, with the first partition's message).
  void set_node_positions(std::vector<Vec3> nodes, std::vector<Vec3> velocities = {});
  /// True once node positions were given.
  [[nodiscard]] bool moving() const { return ale_ != nullptr; }

  /// The whole state (solution levels n-1, n, n+1, counters, the spatial operator's limiter and
  /// first-order holds, the moving-mesh levels and the mesh geometry) as bytes, and back, so
  /// that a restored solver continues bit for bit (solver_state.cpp). Restoring needs a solver
  /// built the same way on the same mesh; a size mismatch throws std::runtime_error.
  void save_state(std::vector<char>& out) const;
  void restore_state(const std::vector<char>& in);

 private:
  /// One pseudo-time iteration: residual (+ source), LU-SGS, checked update; returns RMS residual.
  Vec5 iterate(double cfl, double physical_dt, double bdf_a, int iteration);
  /// Throws NonPhysicalStateError when a cell's update is not physical (on any partition).
  void check_update(const std::vector<int>& bad, const Vec5& rms, int iteration);
  /// Cells held at first order (all partitions).
  [[nodiscard]] int first_order_cells() const;
  /// Adds the BDF term V (a u - b U^n + c U^(n-1)) / dt of the field u to r.
  void physical_source(const StateField& u, StateField& r, double dt, double a) const;
  /// The Newton–Krylov increment du_ for the right-hand side r_ = -R* (iterate()).
  void newton_krylov_step(double cfl, double physical_dt, double bdf_a);
  /// The ALE step of the mesh (MeshError on every partition when one has an inverted cell).
  void move_mesh(double dt, bool bdf2);
  /// u_ = U^n + ratio (U^n - U^(n-1)) where that keeps density and pressure
  /// (SolverOptions::predictor).
  void predict(double ratio);

  const Mesh& mesh_;
  Mesh* movable_ = nullptr;  ///< the same mesh, when constructed non-const
  std::unique_ptr<AleGeometry> ale_;
  Gas gas_;
  SolverOptions options_;
  ThreadPool& pool_;
  PartitionCoupling* coupling_ = nullptr;
  int owned_ = 0;           ///< cells this solver updates: [0, owned_), all on a whole mesh
  double total_cells_ = 0;  ///< cells of all partitions
  SpatialOperator spatial_;
  LuSgs lusgs_;
  std::unique_ptr<TurbulenceTransport> turbulence_;
  double turbulence_residual_ = 0.0;  ///< of the last iterate()
  double turbulence_peak_ = 0.0;      ///< steady: the largest nu~ residual of the run
  std::vector<double> turbulence_diag_;
  StateField u_, r_, du_, un_, unm1_;
  std::vector<double> diag_, scale_;
  std::vector<double> cfl_factor_;        ///< local CFL reduction where updates were scaled
  std::unique_ptr<KrylovSolver> krylov_;  ///< with krylov_vectors > 0
  StateField perturbed_, perturbed_residual_, krylov_weight_;  ///< Newton–Krylov scratch
  int krylov_iterations_ = 0;  ///< GMRES iterations of the current run or step
  bool newton_ = false;        ///< iterate() takes the Newton–Krylov step
  int iteration_ = 0;
  int step_ = 0;
  double time_ = 0.0;
  double dt_previous_ = 0.0;
  StepReport last_step_;
  /// The steady runs' reference residual from the first iteration's RMS residual.
  [[nodiscard]] Vec5 residual_reference(const Vec5& rms) const;
  Vec5 steady_reference_ = Vec5::Zero();  ///< first residual of the first steady run
};

}  // namespace ff::cfd
