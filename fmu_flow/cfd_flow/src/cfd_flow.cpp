#include <flexflight/cfd_flow/cfd_flow.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include <flexflight/cfd/ale.hpp>
#include <flexflight/cfd/state_io.hpp>
#include <flexflight/cfd/vtk_writer.hpp>
#include <flexflight/motion/modal_surface.hpp>

namespace ff::flow {

cfd::MeshOptions cfd_mesh_options(const CfdSettings& settings) {
  cfd::MeshOptions o;
  if (settings.viscous != 0) o.wall_type = cfd::BcType::NoSlipWall;
  return o;
}

namespace {

cfd::Mesh read_mesh(const std::filesystem::path& file, const CfdSettings& settings) {
  try {
    return cfd::Mesh::read(file.string(), cfd_mesh_options(settings));
  } catch (const std::exception& e) {
    throw std::invalid_argument("mesh_file " + file.string() + ": " + e.what());
  }
}

modal::ModalData first_modes(const modal::ModalData* data, int n) {
  modal::ModalData out;
  if (data == nullptr) return out;
  out = *data;
  out.modes.resize(static_cast<std::size_t>(n));
  return out;
}

cfd::SpatialOptions spatial_options(const CfdSettings& s, double wall_extent) {
  if (s.order != 1 && s.order != 2)
    throw std::invalid_argument("cfd_order must be 1 or 2, got " + std::to_string(s.order));
  cfd::SpatialOptions o;
  o.order = s.order;
  if (s.viscous < 0 || s.viscous > 2)
    throw std::invalid_argument("cfd_viscous must be 0 (euler), 1 (laminar) or 2 (sa), got " +
                                std::to_string(s.viscous));
  constexpr cfd::ViscousModel models[] = {cfd::ViscousModel::Euler, cfd::ViscousModel::Laminar,
                                          cfd::ViscousModel::SpalartAllmaras};
  o.viscous = models[s.viscous];
  if (!(s.limiter_length >= 0) || !std::isfinite(s.limiter_length))
    throw std::invalid_argument("cfd_limiter_length must be >= 0 and finite");
  o.ref_length = s.limiter_length > 0 ? s.limiter_length : wall_extent;
  return o;
}

cfd::SolverOptions solver_options(const CfdSettings& s) {
  if (!(s.cfl > 0)) throw std::invalid_argument("cfd_cfl must be > 0");
  if (s.inner_iterations < 1) throw std::invalid_argument("cfd_inner_iterations must be >= 1");
  if (!(s.inner_load_tolerance >= 0))
    throw std::invalid_argument("cfd_inner_load_tolerance must be >= 0");
  if (s.predictor < 0 || s.predictor > 1)
    throw std::invalid_argument("cfd_predictor must be 0 or 1");
  if (s.krylov_vectors < 0) throw std::invalid_argument("cfd_krylov_vectors must be >= 0");
  if (!(s.krylov_cfl > 0)) throw std::invalid_argument("cfd_krylov_cfl must be > 0");
  if (s.steady_iterations < 0) throw std::invalid_argument("cfd_steady_iterations must be >= 0");
  cfd::SolverOptions o;
  o.cfl = s.cfl;
  o.cfl_start = std::min(5.0, s.cfl);
  o.inner_iterations = s.inner_iterations;
  o.inner_drop = s.inner_drop;
  o.predictor = s.predictor;
  o.krylov_vectors = s.krylov_vectors;
  o.krylov_cfl = s.krylov_cfl;
  o.max_iterations = s.steady_iterations;
  o.residual_drop = s.steady_drop;
  return o;
}

}  // namespace

CfdFlow::CfdFlow(const std::filesystem::path& mesh_file, double x_cg, const CfdSettings& settings,
                 const modal::ModalData* modal, int n_modes)
    : CfdFlow(read_mesh(mesh_file, settings), nullptr, {}, nullptr, mesh_file.string(), x_cg,
              settings, modal, n_modes) {}

CfdFlow::CfdFlow(const cfd::Mesh& whole, CfdPartition partition, double x_cg,
                 const CfdSettings& settings, const modal::ModalData* modal, int n_modes)
    : CfdFlow(std::move(partition.mesh), &whole, partition.global_node, partition.coupling,
              "the whole mesh", x_cg, settings, modal, n_modes) {
  if (partition.coupling == nullptr)
    throw std::invalid_argument("CfdFlow: a partition needs its coupling");
}

CfdFlow::CfdFlow(cfd::Mesh reference, const cfd::Mesh* whole, const std::vector<int>& global_node,
                 cfd::PartitionCoupling* coupling, const std::string& mesh_name, double x_cg,
                 const CfdSettings& settings, const modal::ModalData* modal, int n_modes)
    : settings_(settings),
      reference_(std::move(reference)),
      mesh_(reference_),
      placement_{Eigen::Vector3d(-1.0, 1.0, -1.0).asDiagonal(), cfd::Vec3(x_cg, 0.0, 0.0),
                 cfd::Vec3::Zero()},
      rigid_(placement_),
      coupling_(coupling),
      gas_{settings.gamma, settings.gas_constant},
      pool_(settings.threads),
      n_modes_(n_modes) {
  if (settings.threads < 1) throw std::invalid_argument("cfd_threads must be >= 1");
  const cfd::Mesh& full = whole != nullptr ? *whole : reference_;
  if (whole != nullptr && global_node.size() != reference_.nodes.size())
    throw std::invalid_argument("CfdFlow: a partition needs the whole-mesh number of every node");
  const cfd::SurfaceLoads whole_wall(full);
  if (whole_wall.wall_faces().empty())
    throw std::invalid_argument("mesh_file " + mesh_name + " has no wall patch");
  // The moment arm of the load convergence: the wall's largest extent across the axis (mesh
  // x), i.e. the body's diameter or its span with fins.
  cfd::Vec3 lo = cfd::Vec3::Constant(1e300), hi = cfd::Vec3::Constant(-1e300);
  for (int node : whole_wall.wall_nodes()) {
    lo = lo.cwiseMin(full.nodes[static_cast<std::size_t>(node)]);
    hi = hi.cwiseMax(full.nodes[static_cast<std::size_t>(node)]);
  }
  const double arm = std::max(hi.y() - lo.y(), hi.z() - lo.z());
  surface_ = std::make_unique<cfd::SurfaceLoads>(
      reference_, coupling_ != nullptr ? coupling_->owned_cells() : -1);
  if (n_modes_ > 0) {
    if (modal == nullptr) throw std::invalid_argument("n_modes > 0 needs modal data");
    modal_ = first_modes(modal, n_modes_);
    motion::DeformerOptions options;
    options.check_validity = whole == nullptr;  // a partition checks its own cells (place)
    deformer_ = std::make_unique<motion::ElasticDeformer>(
        full, placement_, &modal_, options, whole != nullptr ? global_node : std::vector<int>{});
    // Phi_i per wall face: the modal surface at the wall nodes, averaged over each face.
    std::vector<cfd::Vec3> points;
    for (int node : surface_->wall_nodes())
      points.push_back(placement_.body_from_mesh *
                       (reference_.nodes[static_cast<std::size_t>(node)] - placement_.nose_mesh));
    const motion::ModalSurface ms(modal_, points);
    motion::SurfaceMotion m;
    for (int i = 0; i < n_modes_; ++i) {
      Eigen::VectorXd q = Eigen::VectorXd::Zero(n_modes_);
      q[i] = 1.0;
      ms.evaluate(q, Eigen::VectorXd::Zero(n_modes_), m);
      shapes_.push_back(surface_->face_means(reference_, m.displacement));
    }
    if (whole != nullptr)
      validity_ = std::make_unique<motion::MeshValidity>(reference_, reference_.nodes);
  }
  double mode_scale = 0.0;  // the largest translation of a mode at a beam node
  for (const auto& mode : modal_.modes)
    for (Eigen::Index k = 0; k < mode.shape.rows(); ++k)
      mode_scale = std::max(mode_scale, mode.shape.row(k).head<3>().norm());
  convergence_ = std::make_unique<LoadConvergence>(std::max(arm, 1e-12), mode_scale);
  const cfd::Vec5 still = (cfd::Vec5() << 1.0, 0.0, 0.0, 0.0, 1e5).finished();
  bc_ = std::make_unique<cfd::BoundaryConditions>(mesh_, gas_, still);
  solver_ = std::make_unique<cfd::Solver>(mesh_, gas_, *bc_,
                                          spatial_options(settings_, std::max(arm, 1e-12)),
                                          solver_options(settings_), pool_, coupling_);
  loads_.Q = Eigen::VectorXd::Zero(n_modes_);
}

void CfdFlow::place(const CfdInputs& in, std::vector<cfd::Vec3>& nodes,
                    std::vector<cfd::Vec3>& velocities) {
  std::string error;
  try {
    motion::RigidPose pose;
    pose.quat = in.quat;
    pose.omega_B = in.omega_B;
    if (deformer_) {
      if (in.q.size() < n_modes_ || in.qdot.size() < n_modes_)
        throw std::invalid_argument("modal.q and modal.qdot need n_modes entries");
      const motion::DeformedMesh& d =
          deformer_->deform_modal(in.q.head(n_modes_), in.qdot.head(n_modes_));
      if (validity_) validity_->require(d.nodes);
      rigid_.place(pose, d.nodes, &d.velocity, nodes, velocities);
    } else {
      rigid_.place(pose, reference_.nodes, nullptr, nodes, velocities);
    }
  } catch (const std::exception& e) {
    if (coupling_ == nullptr) throw;
    error = e.what();
  }
  if (coupling_ == nullptr) return;
  const std::string first = coupling_->first_message(error);
  if (!first.empty()) throw std::runtime_error(first);
}

cfd::Vec5 CfdFlow::freestream(const CfdInputs& in) const {
  if (!(in.density > 0) || !(in.pressure > 0))
    throw std::invalid_argument("cfd: free-stream density and pressure must be > 0");
  cfd::Vec5 w;
  w << in.density, in.v_air_I.x(), in.v_air_I.y(), in.v_air_I.z(), in.pressure;
  return w;
}

const CfdLoads& CfdFlow::steady(const CfdInputs& in) {
  if (solver_->moving())
    throw std::logic_error("CfdFlow::steady: only before the first physical step");
  std::vector<cfd::Vec3> nodes, velocities;
  place(in, nodes, velocities);
  std::string error;
  try {
    cfd::update_mesh_geometry(mesh_, nodes);
  } catch (const std::exception& e) {
    if (coupling_ == nullptr) throw;
    error = e.what();
  }
  if (coupling_ != nullptr) {
    const std::string first = coupling_->first_message(error);
    if (!first.empty()) throw std::runtime_error(first);
  }
  solver_->spatial().update_geometry();
  const cfd::Vec5 w = freestream(in);
  bc_->set_freestream(w);
  if (!solved_) solver_->initialise(w);
  solved_ = true;
  if (settings_.steady_iterations > 0) {
    const cfd::SteadyResult r = solver_->run_steady();
    loads_.inner_iterations = r.iterations;
    loads_.residual_drop = r.orders_dropped;
  }
  solver_->spatial().freeze_limiter(false);
  compute_loads(in);
  return loads_;
}

const CfdLoads& CfdFlow::step(const CfdInputs& end, double dt) {
  using Clock = std::chrono::steady_clock;
  auto since = [](Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
  };
  if (!(dt > 0)) throw std::invalid_argument("cfd: communication step must be > 0");
  const auto start = Clock::now();
  std::vector<cfd::Vec3> nodes, velocities;
  place(end, nodes, velocities);
  cost_.motion += since(start);
  const cfd::Vec5 w = freestream(end);
  bc_->set_freestream(w);
  if (!solved_) solver_->initialise(w);
  solved_ = true;
  solver_->set_node_positions(std::move(nodes), std::move(velocities));
  // With a load tolerance the loads are integrated after every sub-iteration (the same on every
  // partition: they are sums over all of them, so every partition stops at the same one).
  convergence_->start();
  double loads_seconds = 0.0;
  cfd::Solver::InnerStop stop;
  if (settings_.inner_load_tolerance > 0)
    stop = [&](const cfd::IterationRecord&) {
      const auto t = Clock::now();
      compute_loads(end);
      const double e = convergence_->add(loads_.F_B, loads_.M_B, loads_.Q);
      loads_seconds += since(t);
      return e <= settings_.inner_load_tolerance;
    };
  solver_->advance(dt, {}, stop);
  const cfd::StepReport& r = solver_->last_step();
  cost_.geometry += r.geometry_seconds;
  cost_.iterations += r.iteration_seconds - loads_seconds;  // without the loads stop asked for
  const auto t = Clock::now();
  compute_loads(end);
  cost_.loads += loads_seconds + since(t);
  loads_.inner_iterations = r.iterations;
  loads_.residual_drop = r.orders_dropped;
  loads_.converged = r.converged;
  loads_.load_error = convergence_->error();
  ++inner_.steps;
  if (!r.converged) {
    inner_.worst_drop =
        inner_.unconverged == 0 ? r.orders_dropped : std::min(inner_.worst_drop, r.orders_dropped);
    inner_.worst_load_error = std::max(inner_.worst_load_error, loads_.load_error);
    ++inner_.unconverged;
  }
  return loads_;
}

void CfdFlow::compute_loads(const CfdInputs& in) {
  cfd::BodyAxes axes;
  axes.body_from_mesh = motion::body_to_inertial(in.quat).transpose();
  axes.cg_mesh = cfd::Vec3::Zero();
  const cfd::SurfaceLoadResult r =
      surface_->integrate(mesh_, solver_->spatial().boundary_pressure(), in.pressure, axes, shapes_,
                          &solver_->spatial().wall_shear());
  loads_.F_B = r.force_body;
  loads_.M_B = r.moment_body;
  loads_.Q = r.generalised;
  if (coupling_ == nullptr) return;
  std::vector<double> sum(static_cast<std::size_t>(6 + n_modes_));  // the partitions' parts
  for (int k = 0; k < 3; ++k) {
    sum[static_cast<std::size_t>(k)] = loads_.F_B[k];
    sum[static_cast<std::size_t>(k + 3)] = loads_.M_B[k];
  }
  for (int i = 0; i < n_modes_; ++i) sum[static_cast<std::size_t>(6 + i)] = loads_.Q[i];
  coupling_->sum(sum);
  for (int k = 0; k < 3; ++k) {
    loads_.F_B[k] = sum[static_cast<std::size_t>(k)];
    loads_.M_B[k] = sum[static_cast<std::size_t>(k + 3)];
  }
  for (int i = 0; i < n_modes_; ++i) loads_.Q[i] = sum[static_cast<std::size_t>(6 + i)];
}

void CfdFlow::write_vtk(const std::string& prefix, double p_inf, double q_inf) const {
  const int owned = coupling_ != nullptr ? coupling_->owned_cells() : -1;  // -1: every cell
  cfd::write_volume_vtu(prefix + ".vtu", mesh_, gas_, solver_->primitive(), owned);
  cfd::write_surface_vtp(prefix + "_surface.vtp", mesh_, solver_->spatial().boundary_pressure(),
                         p_inf, q_inf, owned);
}

void CfdFlow::save(std::vector<char>& bytes) const {
  std::vector<char> solver;
  solver_->save_state(solver);
  cfd::StateWriter out;
  out.put_vector(solver);
  out.put(bc_->freestream());
  out.put(loads_.F_B);
  out.put(loads_.M_B);
  out.put_vector(std::vector<double>(loads_.Q.data(), loads_.Q.data() + loads_.Q.size()));
  out.put(loads_.inner_iterations);
  out.put(loads_.residual_drop);
  out.put(loads_.converged);
  out.put(loads_.load_error);
  out.put(inner_);
  out.put(solved_);
  bytes = std::move(out.bytes());
}

void CfdFlow::restore(const std::vector<char>& bytes) {
  cfd::StateReader in(bytes);
  std::vector<char> solver;
  in.get_vector(solver);
  solver_->restore_state(solver);
  bc_->set_freestream(in.get<cfd::Vec5>());
  loads_.F_B = in.get<Eigen::Vector3d>();
  loads_.M_B = in.get<Eigen::Vector3d>();
  std::vector<double> q;
  in.get_vector(q);
  loads_.Q = Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size()));
  loads_.inner_iterations = in.get<int>();
  loads_.residual_drop = in.get<double>();
  loads_.converged = in.get<bool>();
  loads_.load_error = in.get<double>();
  inner_ = in.get<CfdInnerStatistics>();
  solved_ = in.get<bool>();
  if (!in.at_end()) throw std::runtime_error("CFD FMU state: trailing bytes");
}

}  // namespace ff::flow
