// The Flow FMU's model = cfd parts: parameters, building the CFD case, the physical step and the
// FMU state of the CFD solution (cfd_flow.hpp does the work).
#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <sstream>
#include <string>

#include "cfd_job_client.hpp"
#include "flow_model.hpp"

namespace ff::flow {

void FlowModel::register_cfd_parameters() {
  auto& t = variables();
  t.string("mesh_file", mesh_file_,
           "CFD mesh, gmsh MSH 4.1 (model = cfd): nose at the origin, x aft, z up, walls named "
           "wall*, far field farfield*; resources/ first")
      .parameter();
  t.real("cfd_cfl", cfd_settings_.cfl, "pseudo-time CFL of the dual-time sub-iterations")
      .parameter()
      .min(0.0);
  t.integer("cfd_inner_iterations", cfd_settings_.inner_iterations,
            "dual-time sub-iterations per communication step, at most")
      .parameter()
      .min(1);
  t.real("cfd_inner_drop", cfd_settings_.inner_drop,
         "orders of residual drop that end the sub-iterations")
      .parameter()
      .min(0.0);
  t.real("cfd_inner_load_tolerance", cfd_settings_.inner_load_tolerance,
         "also end the sub-iterations when the loads' estimated error is below this, relative "
         "(0: the residual drop alone)")
      .parameter()
      .min(0.0);
  t.integer("cfd_predictor", cfd_settings_.predictor,
            "start of a step's sub-iterations: 0 the previous step's flow, 1 its linear "
            "extrapolation in time")
      .parameter()
      .min(0)
      .max(1);
  t.integer("cfd_order", cfd_settings_.order, "spatial order, 1 or 2").parameter().min(1).max(2);
  t.enumeration("cfd_viscous", "Flow.Viscous", cfd_settings_.viscous,
                "viscous model: euler, laminar or sa (RANS, Spalart-Allmaras); the last two make "
                "the mesh's walls no-slip")
      .parameter();
  t.integer("cfd_krylov_vectors", cfd_settings_.krylov_vectors,
            "Newton-Krylov sub-iterations with this many GMRES vectors, LU-SGS-preconditioned "
            "(0: LU-SGS sweeps alone; cfd_ranks = 1 only)")
      .parameter()
      .min(0);
  t.real("cfd_krylov_cfl", cfd_settings_.krylov_cfl,
         "pseudo-time CFL of the Newton-Krylov sub-iterations (cfd_krylov_vectors > 0)")
      .parameter()
      .min(0.0);
  t.integer("cfd_steady_iterations", cfd_settings_.steady_iterations,
            "iterations of the initial steady solution, at most (0: start from the free stream)")
      .parameter()
      .min(0);
  t.real("cfd_steady_drop", cfd_settings_.steady_drop,
         "orders of residual drop that end the initial steady solution")
      .parameter()
      .min(0.0);
  t.real("cfd_limiter_length", cfd_settings_.limiter_length,
         "reference length of the Venkatakrishnan limiter, eps^2 = (K h / length)^3 scale^2 "
         "(0: d_ref, the length the CFD's grid studies use)")
      .parameter()
      .unit("m")
      .min(0.0);
  t.integer("cfd_threads", cfd_settings_.threads, "CFD worker threads").parameter().min(1);
  t.integer("cfd_ranks", cfd_ranks_,
            "MPI ranks of the CFD: 1 = the solver inside the FMU; N > 1 = a separate job "
            "(cfd_mpirun -np N cfd_server --serve), cfd_threads threads per rank")
      .parameter()
      .min(1)
      .max(kMaxCfdRanks);
  t.string("cfd_mpirun", cfd_mpirun_,
           "MPI launcher of the CFD job (cfd_ranks > 1): a path or a name on PATH")
      .parameter();
  t.string("cfd_server", cfd_server_,
           "flexflight-cfd of the CFD job (cfd_ranks > 1); empty: $FLEXFLIGHT_CFD, else the "
           "build tree's, else flexflight-cfd on PATH")
      .parameter();
  t.real("cfd_timeout", cfd_timeout_,
         "CFD job (cfd_ranks > 1): longest wait for its start-up and for each reply; no reply "
         "in time ends the job and gives fmi2Error")
      .parameter()
      .unit("s")
      .min(0.0);
  t.integer("vtk_every", vtk_every_, "write the CFD fields every k communication steps (0: never)")
      .parameter()
      .min(0);
  t.string("vtk_prefix", vtk_prefix_, "path prefix of the VTK files (<prefix>_<step>.vtu/.vtp)")
      .parameter();
  t.integer("cfd_inner_used", cfd_inner_used_,
            "sub-iterations of the last step (initialization: steady iterations)")
      .output();
  t.integer("cfd_cells", cfd_cells_, "cells of the CFD mesh").output();
  t.integer("cfd_unconverged_steps", cfd_unconverged_steps_,
            "steps so far whose sub-iterations ended at cfd_inner_iterations, short of "
            "cfd_inner_drop and cfd_inner_load_tolerance")
      .output();
  t.real("cfd_worst_inner_drop", cfd_worst_inner_drop_,
         "smallest residual drop (orders) of those steps (0 when there are none)")
      .output();
}

void FlowModel::build_cfd() {
  std::filesystem::path mesh;
  try {
    mesh = context().resolve(mesh_file_);
  } catch (const std::exception& e) {
    throw std::invalid_argument("mesh_file = '" + mesh_file_ + "': " + e.what());
  }
  std::filesystem::path path;  // the modal file, when n_modes > 0
  if (n_modes_ > 0) {
    try {
      path = context().resolve(modal_file_);
    } catch (const std::exception& e) {
      throw std::invalid_argument("modal_file = '" + modal_file_ + "': " + e.what());
    }
  }
  cfd_.reset();  // a job of the last build ends before the next starts
  CfdSettings settings = cfd_settings_;
  if (settings.limiter_length == 0.0) settings.limiter_length = d_ref_;
  if (cfd_ranks_ > 1) {
    // The job reads the mesh and the modal file itself, on every rank.
    CfdJobOptions options;
    options.ranks = cfd_ranks_;
    options.mpirun = cfd_mpirun_;
    options.server = cfd_server_;
    options.timeout = cfd_timeout_;
    cfd_job::InitRequest init;
    init.mesh_file = mesh.string();
    init.x_cg = x_cg_;
    init.settings = settings;
    init.modal_file = path.string();
    init.n_modes = n_modes_;
    cfd_ = std::make_unique<CfdJob>(options, init);
    cfd_cells_ = static_cast<int>(cfd_->cells());
    cfd_steps_ = 0;
    cfd_unconverged_steps_ = cfd_timed_steps_ = 0;
    cfd_worst_inner_drop_ = cfd_step_seconds_ = 0.0;
    cfd_started_ = false;
    return;
  }
  std::unique_ptr<modal::ModalData> data;
  if (n_modes_ > 0) {
    data = std::make_unique<modal::ModalData>(modal::read_modal_data(path));
    if (data->modes.size() < static_cast<std::size_t>(n_modes_))
      throw std::invalid_argument("n_modes = " + std::to_string(n_modes_) + " but modal_file " +
                                  path.string() + " has " + std::to_string(data->modes.size()) +
                                  " modes");
  }
  cfd_ = std::make_unique<InProcessCfd>(
      std::make_unique<CfdFlow>(mesh, x_cg_, settings, data.get(), n_modes_));
  cfd_cells_ = static_cast<int>(cfd_->cells());
  cfd_steps_ = 0;
  cfd_unconverged_steps_ = cfd_timed_steps_ = 0;
  cfd_worst_inner_drop_ = cfd_step_seconds_ = 0.0;
  cfd_started_ = false;
}

CfdInputs FlowModel::cfd_inputs(const atmosphere::AtmosphereState& air, double h) const {
  CfdInputs in;
  Eigen::Quaterniond q(quat_[0], quat_[1], quat_[2], quat_[3]);
  if (!(q.norm() > 0)) throw std::invalid_argument("input quat is zero");
  q.normalize();
  const Eigen::Vector3d v_I = q.toRotationMatrix() * Eigen::Vector3d(v_B_[0], v_B_[1], v_B_[2]);
  in.v_air_I = Eigen::Vector3d(wind_I_[0], wind_I_[1], wind_I_[2]) - v_I;
  // The attitude at the end of the step, q' = q (x) exp(omega_B h / 2) (body rates held).
  const Eigen::Vector3d w(omega_B_[0], omega_B_[1], omega_B_[2]);
  const double angle = w.norm() * h;
  if (angle > 0)
    q = (q * Eigen::Quaterniond(Eigen::AngleAxisd(angle, w.normalized()))).normalized();
  in.quat = Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
  in.omega_B = w;
  in.q.resize(n_modes_);
  in.qdot.resize(n_modes_);
  for (int i = 0; i < n_modes_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    in.q[i] = q_[k] + h * qdot_[k];  // modal coordinates at the end of the step
    in.qdot[i] = qdot_[k];
  }
  in.density = air.density;
  in.pressure = air.pressure;
  return in;
}

std::vector<double> FlowModel::cfd_signature() const {
  std::vector<double> s{x_cg_,
                        h0_,
                        static_cast<double>(n_modes_),
                        cfd_settings_.cfl,
                        static_cast<double>(cfd_settings_.inner_iterations),
                        cfd_settings_.inner_drop,
                        cfd_settings_.inner_load_tolerance,
                        static_cast<double>(cfd_settings_.order),
                        static_cast<double>(cfd_settings_.viscous),
                        static_cast<double>(cfd_settings_.krylov_vectors),
                        cfd_settings_.krylov_cfl,
                        static_cast<double>(cfd_settings_.steady_iterations),
                        cfd_settings_.steady_drop,
                        cfd_settings_.limiter_length,
                        static_cast<double>(cfd_settings_.threads),
                        static_cast<double>(cfd_ranks_),
                        static_cast<double>(std::hash<std::string>{}(mesh_file_)),
                        static_cast<double>(std::hash<std::string>{}(modal_file_))};
  s.insert(s.end(), wind_I_.begin(), wind_I_.end());
  s.insert(s.end(), r_I_.begin(), r_I_.end());
  s.insert(s.end(), v_B_.begin(), v_B_.end());
  s.insert(s.end(), quat_.begin(), quat_.end());
  s.insert(s.end(), omega_B_.begin(), omega_B_.end());
  s.insert(s.end(), q_.begin(), q_.end());
  s.insert(s.end(), qdot_.begin(), qdot_.end());
  return s;
}

void FlowModel::advance_cfd(double h) {
  const auto start = std::chrono::steady_clock::now();
  const atmosphere::AtmosphereState air = air_at_altitude();
  const CfdLoads& l = cfd_->step(cfd_inputs(air, h), h);
  cfd_inner_used_ = l.inner_iterations;
  const CfdInnerStatistics& inner = cfd_->inner_statistics();
  cfd_unconverged_steps_ = inner.unconverged;
  cfd_worst_inner_drop_ = inner.worst_drop;
  ++cfd_steps_;
  cfd_step_seconds_ +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ++cfd_timed_steps_;
  if (vtk_every_ > 0 && cfd_steps_ % vtk_every_ == 0) {
    const Eigen::Vector3d v(v_B_[0], v_B_[1], v_B_[2]);
    cfd_->write_vtk(vtk_prefix_ + "_" + std::to_string(cfd_steps_), air.pressure,
                    0.5 * air.density * v.squaredNorm());
  }
}

void FlowModel::terminate() {
  if (!cfd_ || cfd_timed_steps_ == 0) return;
  // The cost of a physical step by part; the exchange is what the step took beyond the CFD's
  // own parts: the FMU's inputs and outputs and, with a job, the socket and the broadcast.
  const CfdStepCost& c = cfd_->cost();
  const CfdInnerStatistics& inner = cfd_->inner_statistics();
  const double n = cfd_timed_steps_, ms = 1e3 / n;
  const double parts = c.motion + c.geometry + c.iterations + c.loads;
  std::ostringstream m;
  m << std::fixed << std::setprecision(2) << "CFD: " << cfd_timed_steps_ << " physical steps of "
    << cfd_cells_ << " cells, " << cfd_step_seconds_ * ms << " ms a step: mesh motion "
    << c.motion * ms << ", geometry and GCL " << c.geometry * ms << ", sub-iterations "
    << c.iterations * ms << ", loads and Q " << c.loads * ms << ", FMU exchange "
    << std::max(0.0, cfd_step_seconds_ - parts) * ms << " ms; " << inner.unconverged << " of "
    << inner.steps << " steps missed the inner tolerance";
  if (inner.unconverged > 0)
    m << std::setprecision(3) << " (smallest residual drop " << inner.worst_drop
      << " orders, largest estimated load error " << inner.worst_load_error << ")";
  logger().info(m.str());
}

void FlowModel::save_state(md::ByteWriter& out) const {
  out.put(static_cast<std::int32_t>(cfd_steps_));
  out.put_vector(cfd_solved_for_);
  out.put(static_cast<std::uint8_t>(cfd_ ? 1 : 0));
  if (!cfd_) return;
  std::vector<char> bytes;
  cfd_->save(bytes);
  out.put_bytes(bytes);
}

void FlowModel::restore_state(md::ByteReader& in) {
  // The restored outputs are the saved ones, and the state may be one of initialization mode
  // (parameters still open): no memo until the next exitInitializationMode.
  computed_valid_ = stepping_ = cfd_started_ = false;
  const auto steps = in.get<std::int32_t>();
  std::vector<double> solved_for = in.get_vector<double>();
  const bool has_cfd = in.get<bool>();
  if (steps < 0 || (has_cfd && model_ != Cfd))
    throw std::runtime_error("FMU state: CFD data do not fit model = " + std::to_string(model_));
  if (has_cfd) {
    const std::vector<char> bytes = in.get_bytes();
    if (!cfd_) build();
    cfd_->restore(bytes);
  }
  cfd_steps_ = steps;
  cfd_solved_for_ = std::move(solved_for);
}

}  // namespace ff::flow
