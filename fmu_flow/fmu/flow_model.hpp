// The Flow FMU's model: the aerodynamic loads of a flight state, under the
// shared variable names of DESIGN.md. Inputs r_I, v_B, quat, omega_B, delta;
// outputs F_B, M_B (body axes, about the centroid) and diagnostics. No state:
// the outputs follow the inputs directly (direct feedthrough), so a doStep
// only recomputes them. Parameter `model`: coefficients | strip | cfd; with cfd
// the flow has a state (the CFD solution, cfd_flow.hpp) that doStep advances.
// With model = strip and n_modes > 0 the elastic terms join: inputs
// modal.q, modal.qdot (the Modal FMU's outputs), output modal.Q.
#pragma once

#include <flexflight/cfd_flow/cfd_flow.hpp>

#include "cfd_backend.hpp"

#include <flexflight/aero/coefficient_model.hpp>
#include <flexflight/aero/modal_strips.hpp>
#include <flexflight/aero/strip_model.hpp>
#include <flexflight/atmosphere/isa1976.hpp>
#include <flexflight/fmi2/model.hpp>

#include <array>
#include <memory>
#include <string>

namespace ff::flow {

class FlowModel final : public fmi::Model {
 public:
  explicit FlowModel(const fmi::ModelContext& context);

  fmi::ModelInfo info() const override;
  void exit_initialization() override;
  void do_step(double t, double h) override;
  void compute_outputs() override;
  void save_state(md::ByteWriter& out) const override;
  void restore_state(md::ByteReader& in) override;
  void terminate() override;  // model = cfd: logs the CFD's cost per step (info)

  enum Choice { Coefficients = 1, Strip = 2, Cfd = 3 };

 private:
  void register_units_and_types();
  void register_parameters();
  void register_inputs_and_outputs();
  aero::ReferenceGeometry reference() const;
  void check_work_bounds() const;  // counts and CFD settings within their caps
  void build();                    // validate parameters, read the case files, make the model
  void build_modal();
  aero::StripLoads strip_loads(const aero::FlightCondition& fc);
  void register_cfd_parameters();
  void build_cfd();
  CfdInputs cfd_inputs(const atmosphere::AtmosphereState& air, double h) const;
  std::vector<double> cfd_signature() const;
  void advance_cfd(double h);
  atmosphere::AtmosphereState air_at_altitude() const;
  using InputVector = std::array<double, 3 + 3 + 4 + 3 + 4 + 2 * 16>;
  InputVector inputs() const;

  using Vec3 = std::array<double, 3>;
  // Parameters
  int model_ = Coefficients;
  std::string coefficients_file_ = "arl_finner_coefficients.csv";
  std::string body_file_ = "arl_finner_body.csv";
  std::string fins_file_ = "arl_finner_fins.csv";
  std::string drag_file_ = "arl_finner_drag.csv";
  double d_ref_ = 0.010641, S_ref_ = 0.0, x_cg_ = 0.09211, x_ref_ = 0.09211;
  double fin_cant_ = 0.021468, h0_ = 0.0;  // ARL: 1.23 deg
  Vec3 wind_I_{};
  int body_strips_ = 200, fin_strips_ = 10;
  static constexpr int kMaxBodyStrips = 100'000, kMaxFinStrips = 10'000;
  static constexpr std::size_t kModes = 16;  // declared size of the modal arrays
  std::string modal_file_ = "aim7.modal";
  int n_modes_ = 0;
  // model = cfd
  std::string mesh_file_ = "flow_cfd_body.msh";
  CfdSettings cfd_settings_;
  int cfd_ranks_ = 1;  ///< 1: the solver in this process; > 1: an MPI job (cfd_job_client.hpp)
  std::string cfd_mpirun_ = "mpirun", cfd_server_;
  double cfd_timeout_ = 600.0;  // s
  static constexpr int kMaxCfdRanks = 4096;
  int vtk_every_ = 0;
  std::string vtk_prefix_ = "flow_cfd";
  int cfd_steps_ = 0, cfd_inner_used_ = 0, cfd_cells_ = 0;
  int cfd_unconverged_steps_ = 0;
  double cfd_worst_inner_drop_ = 0.0;  // orders
  double cfd_step_seconds_ = 0.0;      // wall time of the physical steps (not in the FMU state)
  int cfd_timed_steps_ = 0;
  bool cfd_started_ = false;  // exitInitializationMode solved the steady start
  // Inputs
  Vec3 r_I_{}, v_B_{}, omega_B_{};
  std::array<double, 4> quat_{1.0, 0.0, 0.0, 0.0};
  std::array<double, 4> delta_{};
  std::array<double, kModes> q_{}, qdot_{};
  // Outputs
  Vec3 F_B_{}, M_B_{}, CF_{}, CM_{};
  double mach_ = 0.0, alpha_ = 0.0, beta_ = 0.0, alpha_total_ = 0.0, qbar_ = 0.0;
  std::array<double, kModes> Q_{};
  double airspeed_ = 0.0, rho_ = 0.0, temperature_ = 0.0, pressure_ = 0.0, sound_ = 0.0;

  atmosphere::Isa1976 atmosphere_;
  std::unique_ptr<aero::CoefficientModel> coefficients_;
  std::unique_ptr<aero::StripModel> strip_;
  std::unique_ptr<aero::ModalStrips> modal_;
  std::unique_ptr<CfdBackend> cfd_;
  std::vector<double> cfd_solved_for_;  ///< cfd_signature() of the last steady solution
  // After initialization the parameters are fixed, so without the CFD (no state) the outputs
  // are a function of the inputs alone: the inputs they were last computed for, to skip
  // computing them again for the same inputs (the export layer brings the outputs up to date
  // before a doStep, which then has nothing new to compute).
  bool stepping_ = false;
  bool computed_valid_ = false;
  InputVector computed_for_{};
};

}  // namespace ff::flow
