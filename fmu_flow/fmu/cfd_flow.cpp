#include "cfd_flow.hpp"

#include <stdexcept>

#include <flexflight/cfd/ale.hpp>
#include <flexflight/cfd/state_io.hpp>
#include <flexflight/cfd/vtk_writer.hpp>
#include <flexflight/motion/modal_surface.hpp>

namespace ff::flow {

namespace {

cfd::Mesh read_mesh(const std::filesystem::path& file) {
  try {
    return cfd::Mesh::read(file.string());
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

cfd::SpatialOptions spatial_options(const CfdSettings& s, const cfd::Mesh& mesh) {
  if (s.order != 1 && s.order != 2)
    throw std::invalid_argument("cfd_order must be 1 or 2, got " + std::to_string(s.order));
  cfd::SpatialOptions o;
  o.order = s.order;
  double length = 0.0;
  for (const cfd::Vec3& x : mesh.nodes) length = std::max(length, x.norm());
  o.ref_length = length > 0 ? length : 1.0;
  return o;
}

cfd::SolverOptions solver_options(const CfdSettings& s) {
  if (!(s.cfl > 0)) throw std::invalid_argument("cfd_cfl must be > 0");
  if (s.inner_iterations < 1) throw std::invalid_argument("cfd_inner_iterations must be >= 1");
  if (s.steady_iterations < 0) throw std::invalid_argument("cfd_steady_iterations must be >= 0");
  cfd::SolverOptions o;
  o.cfl = s.cfl;
  o.cfl_start = std::min(5.0, s.cfl);
  o.inner_iterations = s.inner_iterations;
  o.inner_drop = s.inner_drop;
  o.max_iterations = s.steady_iterations;
  o.residual_drop = s.steady_drop;
  return o;
}

}  // namespace

CfdFlow::CfdFlow(const std::filesystem::path& mesh_file, double x_cg, const CfdSettings& settings,
                 const modal::ModalData* modal, int n_modes)
    : settings_(settings),
      reference_(read_mesh(mesh_file)),
      mesh_(reference_),
      placement_{Eigen::Vector3d(-1.0, 1.0, -1.0).asDiagonal(), cfd::Vec3(x_cg, 0.0, 0.0),
                 cfd::Vec3::Zero()},
      rigid_(placement_),
      gas_{settings.gamma, settings.gas_constant},
      pool_(settings.threads),
      n_modes_(n_modes) {
  if (settings.threads < 1) throw std::invalid_argument("cfd_threads must be >= 1");
  surface_ = std::make_unique<cfd::SurfaceLoads>(reference_);
  if (surface_->wall_faces().empty())
    throw std::invalid_argument("mesh_file " + mesh_file.string() + " has no wall patch");
  if (n_modes_ > 0) {
    if (modal == nullptr) throw std::invalid_argument("n_modes > 0 needs modal data");
    modal_ = first_modes(modal, n_modes_);
    deformer_ = std::make_unique<motion::ElasticDeformer>(reference_, placement_, &modal_);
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
  }
  const cfd::Vec5 still = (cfd::Vec5() << 1.0, 0.0, 0.0, 0.0, 1e5).finished();
  bc_ = std::make_unique<cfd::BoundaryConditions>(mesh_, gas_, still);
  solver_ = std::make_unique<cfd::Solver>(mesh_, gas_, *bc_, spatial_options(settings_, mesh_),
                                          solver_options(settings_), pool_);
  loads_.Q = Eigen::VectorXd::Zero(n_modes_);
}

void CfdFlow::place(const CfdInputs& in, std::vector<cfd::Vec3>& nodes,
                    std::vector<cfd::Vec3>& velocities) {
  motion::RigidPose pose;
  pose.quat = in.quat;
  pose.omega_B = in.omega_B;
  if (deformer_) {
    if (in.q.size() < n_modes_ || in.qdot.size() < n_modes_)
      throw std::invalid_argument("modal.q and modal.qdot need n_modes entries");
    const motion::DeformedMesh& d =
        deformer_->deform_modal(in.q.head(n_modes_), in.qdot.head(n_modes_));
    rigid_.place(pose, d.nodes, &d.velocity, nodes, velocities);
  } else {
    rigid_.place(pose, reference_.nodes, nullptr, nodes, velocities);
  }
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
  cfd::update_mesh_geometry(mesh_, nodes);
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
  if (!(dt > 0)) throw std::invalid_argument("cfd: communication step must be > 0");
  std::vector<cfd::Vec3> nodes, velocities;
  place(end, nodes, velocities);
  const cfd::Vec5 w = freestream(end);
  bc_->set_freestream(w);
  if (!solved_) solver_->initialise(w);
  solved_ = true;
  solver_->set_node_positions(std::move(nodes), std::move(velocities));
  loads_.inner_iterations = solver_->advance(dt);
  loads_.residual_drop = 0.0;
  compute_loads(end);
  return loads_;
}

void CfdFlow::compute_loads(const CfdInputs& in) {
  cfd::BodyAxes axes;
  axes.body_from_mesh = motion::body_to_inertial(in.quat).transpose();
  axes.cg_mesh = cfd::Vec3::Zero();
  const cfd::SurfaceLoadResult r = surface_->integrate(
      mesh_, solver_->spatial().boundary_pressure(), in.pressure, axes, shapes_);
  loads_.F_B = r.force_body;
  loads_.M_B = r.moment_body;
  loads_.Q = r.generalised;
}

void CfdFlow::write_vtk(const std::string& prefix, double p_inf, double q_inf) const {
  cfd::write_volume_vtu(prefix + ".vtu", mesh_, gas_, solver_->primitive());
  cfd::write_surface_vtp(prefix + "_surface.vtp", mesh_, solver_->spatial().boundary_pressure(),
                         p_inf, q_inf);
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
  solved_ = in.get<bool>();
  if (!in.at_end()) throw std::runtime_error("CFD FMU state: trailing bytes");
}

}  // namespace ff::flow
