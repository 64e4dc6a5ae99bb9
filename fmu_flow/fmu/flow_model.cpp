#include "flow_model.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <numbers>
#include <stdexcept>
#include <string>

namespace ff::flow {

namespace {

md::BaseUnit base(int kg, int m, int s, int rad = 0, int K = 0) {
  md::BaseUnit b;
  b.kg = kg;
  b.m = m;
  b.s = s;
  b.rad = rad;
  b.K = K;
  return b;
}

Eigen::Vector3d vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

void put(std::array<double, 3>& a, const Eigen::Vector3d& v) {
  for (std::size_t i = 0; i < 3; ++i) a[i] = v[static_cast<Eigen::Index>(i)];
}

void require_finite(const double* v, std::size_t n, const char* name) {
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(v[i]))
      throw std::invalid_argument(std::string("input ") + name + "[" + std::to_string(i + 1) +
                                  "] is not finite");
}

}  // namespace

FlowModel::FlowModel(const fmi::ModelContext& context) : Model(context) {
  register_units_and_types();
  register_parameters();
  register_inputs_and_outputs();
  register_cfd_parameters();
}

void FlowModel::register_units_and_types() {
  auto& t = variables();
  const double deg = 180.0 / std::numbers::pi;
  t.add_unit({"m", base(0, 1, 0), {{"mm", 1000.0, 0.0}}});
  t.add_unit({"m2", base(0, 2, 0), {}});
  t.add_unit({"s", base(0, 0, 1), {}});
  t.add_unit({"m/s", base(0, 1, -1), {}});
  t.add_unit({"N", base(1, 1, -2), {}});
  t.add_unit({"N.m", base(1, 2, -2), {}});
  t.add_unit({"Pa", base(1, -1, -2), {}});
  t.add_unit({"kg/m3", base(1, -3, 0), {}});
  t.add_unit({"K", base(0, 0, 0, 0, 1), {}});
  t.add_unit({"rad", base(0, 0, 0, 1), {{"deg", deg, 0.0}}});
  t.add_unit({"rad/s", base(0, 0, -1, 1), {{"deg/s", deg, 0.0}}});
  t.add_type({"Flow.Viscous",
              "Viscous model of the CFD",
              md::VarType::Enumeration,
              "",
              "",
              std::nullopt,
              std::nullopt,
              {{"euler", 0, "inviscid (Euler equations)"},
               {"laminar", 1, "laminar Navier-Stokes, adiabatic no-slip walls, Sutherland's law"},
               {"sa", 2, "RANS with the Spalart-Allmaras model (SA-neg), fully turbulent"}}});
  t.add_type({"Flow.Model",
              "Aerodynamic model",
              md::VarType::Enumeration,
              "",
              "",
              std::nullopt,
              std::nullopt,
              {{"coefficients", Coefficients, "aeroballistic coefficients against Mach (CSV)"},
               {"strip", Strip, "slender-body strip model: body stations, fins, drag table"},
               {"cfd", Cfd, "finite-volume Euler CFD on a moving, deforming mesh"}}});
}

void FlowModel::register_parameters() {
  auto& t = variables();
  t.enumeration("model", "Flow.Model", model_, "aerodynamic model").parameter();
  t.string("coefficients_file", coefficients_file_,
           "coefficient table (model = coefficients), resources/ first")
      .parameter();
  t.string("body_file", body_file_, "body station table x,r (model = strip)").parameter();
  t.string("fins_file", fins_file_, "fin sets (model = strip); empty for none").parameter();
  t.string("drag_file", drag_file_, "axial-force table mach,CX0,CX2 (model = strip)").parameter();
  t.real("d_ref", d_ref_, "reference diameter").parameter().unit("m").min(0.0);
  t.real("S_ref", S_ref_, "reference area; 0 for pi d_ref^2 / 4").parameter().unit("m2").min(0.0);
  t.real("x_cg", x_cg_, "centroid station from the nose (aft positive)").parameter().unit("m");
  t.real("x_ref", x_ref_, "moment reference station of the coefficient table, from the nose")
      .parameter()
      .unit("m");
  t.real("fin_cant", fin_cant_, "fin cant for the table's Cld (model = coefficients)")
      .parameter()
      .unit("rad")
      .display_unit("deg");
  t.real("h0", h0_, "altitude of the inertial origin (altitude = h0 - r_I[3])")
      .parameter()
      .unit("m");
  t.real_array("wind_I", wind_I_, "steady wind, inertial axes").parameter().unit("m/s");
  t.integer("body_strips", body_strips_, "body strips, at least (model = strip)")
      .parameter()
      .min(1)
      .max(kMaxBodyStrips);
  t.integer("fin_strips", fin_strips_, "spanwise strips per fin (model = strip)")
      .parameter()
      .min(1)
      .max(kMaxFinStrips);
  t.string("modal_file", modal_file_,
           "modal data file (fmu_modal/README.md) for the elastic terms (model = strip), "
           "resources/ first")
      .parameter();
  t.integer("n_modes", n_modes_, "modes used, the first n_modes of modal_file; 0: rigid")
      .parameter()
      .min(0)
      .max(static_cast<double>(kModes));
}

void FlowModel::register_inputs_and_outputs() {
  auto& t = variables();
  t.real_array("r_I", r_I_, "centroid position, inertial axes (z down)").input().unit("m");
  t.real_array("v_B", v_B_, "centroid velocity, body axes (u, v, w)").input().unit("m/s");
  t.real_array("quat", quat_, "attitude quaternion, scalar first, v_I = R(q) v_B").input();
  t.real_array("omega_B", omega_B_, "body rates (p, q, r)").input().unit("rad/s");
  t.real_array("delta", delta_, "fin deflections of the first fin set (positive: +roll)")
      .input()
      .unit("rad")
      .display_unit("deg");
  t.real_array("modal.q", q_, "modal coordinates of the elastic deformation (model = strip)")
      .input();
  t.real_array("modal.qdot", qdot_, "modal rates (model = strip)").input();

  t.real_array("modal.Q", Q_, "generalised forces Q_i = sum over the strips of f . Phi_i").output();
  t.real_array("F_B", F_B_, "aerodynamic force, body axes").output().unit("N");
  t.real_array("M_B", M_B_, "aerodynamic moment about the centroid, body axes")
      .output()
      .unit("N.m");
  t.real("mach", mach_, "Mach number").output();
  t.real("alpha", alpha_, "angle of attack atan2(w, u), air-relative")
      .output()
      .unit("rad")
      .display_unit("deg");
  t.real("beta", beta_, "sideslip asin(v / V), air-relative")
      .output()
      .unit("rad")
      .display_unit("deg");
  t.real("alpha_total", alpha_total_, "total angle of attack acos(u / V)")
      .output()
      .unit("rad")
      .display_unit("deg");
  t.real("qbar", qbar_, "dynamic pressure").output().unit("Pa");
  t.real("airspeed", airspeed_, "air-relative speed").output().unit("m/s");
  t.real("rho", rho_, "air density (ISA 1976)").output().unit("kg/m3");
  t.real("temperature", temperature_, "air temperature (ISA 1976)").output().unit("K");
  t.real("pressure", pressure_, "air pressure (ISA 1976)").output().unit("Pa");
  t.real("speed_of_sound", sound_, "speed of sound (ISA 1976)").output().unit("m/s");
  t.real("CX", CF_[0], "body-axis force coefficient F_B[1] / (qbar S)").output();
  t.real("CY", CF_[1], "body-axis force coefficient F_B[2] / (qbar S)").output();
  t.real("CZ", CF_[2], "body-axis force coefficient F_B[3] / (qbar S)").output();
  t.real("Cl", CM_[0], "rolling-moment coefficient M_B[1] / (qbar S d)").output();
  t.real("Cm", CM_[1], "pitching-moment coefficient about the centroid").output();
  t.real("Cn", CM_[2], "yawing-moment coefficient about the centroid").output();
}

fmi::ModelInfo FlowModel::info() const {
  fmi::ModelInfo i;
  i.model_name = "Flow";
  i.model_identifier = "Flow";
  i.description =
      "Aerodynamic loads of a flight state: ISA 1976 atmosphere, coefficient tables or "
      "slender-body strip model (default case: the ARL spinning finned projectile)";
  i.version = "1.0";
  i.capabilities.can_handle_variable_communication_step_size = true;
  i.capabilities.can_get_and_set_fmu_state = true;
  i.capabilities.can_serialize_fmu_state = true;
  i.default_experiment = {0.0, 0.1, std::nullopt, 1e-4};
  return i;
}

aero::ReferenceGeometry FlowModel::reference() const {
  aero::ReferenceGeometry ref;
  ref.diameter = d_ref_;
  ref.area = S_ref_ > 0 ? S_ref_ : 0.25 * std::numbers::pi * d_ref_ * d_ref_;
  ref.x_cg = x_cg_;
  ref.x_ref = x_ref_;
  return ref;
}

void FlowModel::check_work_bounds() const {
  // Bounded work per doStep: every count that sizes memory or a loop has a cap.
  auto at_most = [](const char* name, int value, int cap) {
    if (value > cap)
      throw std::invalid_argument(std::string(name) + " = " + std::to_string(value) +
                                  " is above its maximum " + std::to_string(cap));
  };
  at_most("body_strips", body_strips_, kMaxBodyStrips);
  at_most("fin_strips", fin_strips_, kMaxFinStrips);
  at_most("cfd_inner_iterations", cfd_settings_.inner_iterations, 100'000);
  at_most("cfd_steady_iterations", cfd_settings_.steady_iterations, 1'000'000);
  at_most("cfd_threads", cfd_settings_.threads, 256);
  at_most("cfd_ranks", cfd_ranks_, kMaxCfdRanks);
  if (cfd_ranks_ < 1)
    throw std::invalid_argument("cfd_ranks must be >= 1, got " + std::to_string(cfd_ranks_));
  if (!(cfd_timeout_ > 0) || !std::isfinite(cfd_timeout_))
    throw std::invalid_argument("cfd_timeout must be > 0 and finite, got " +
                                std::to_string(cfd_timeout_));
  if (!(cfd_settings_.cfl > 0) || !std::isfinite(cfd_settings_.cfl))
    throw std::invalid_argument("cfd_cfl must be > 0 and finite, got " +
                                std::to_string(cfd_settings_.cfl));
  for (const auto& [name, value] : {std::pair{"cfd_inner_drop", cfd_settings_.inner_drop},
                                    {"cfd_steady_drop", cfd_settings_.steady_drop},
                                    {"cfd_limiter_length", cfd_settings_.limiter_length}})
    if (!(value >= 0) || !std::isfinite(value))
      throw std::invalid_argument(std::string(name) + " must be >= 0 and finite, got " +
                                  std::to_string(value));
}

void FlowModel::build() {
  check_work_bounds();
  if (model_ == Cfd && vtk_every_ > 0)
    fmi::ModelContext::check_output_path("vtk_prefix", vtk_prefix_);
  if (!(d_ref_ > 0) || !std::isfinite(d_ref_))
    throw std::invalid_argument("d_ref must be > 0, got " + std::to_string(d_ref_));
  if (!(S_ref_ >= 0) || !std::isfinite(S_ref_))
    throw std::invalid_argument("S_ref must be >= 0 (0: pi d_ref^2 / 4), got " +
                                std::to_string(S_ref_));
  for (double v : {x_cg_, x_ref_, fin_cant_, h0_, wind_I_[0], wind_I_[1], wind_I_[2]})
    if (!std::isfinite(v))
      throw std::invalid_argument("x_cg, x_ref, fin_cant, h0 and wind_I must be finite");
  if (n_modes_ < 0 || n_modes_ > static_cast<int>(kModes))
    throw std::invalid_argument("n_modes = " + std::to_string(n_modes_) + " is outside 0.." +
                                std::to_string(kModes));
  if (n_modes_ > 0 && model_ != Strip && model_ != Cfd)
    throw std::invalid_argument("n_modes = " + std::to_string(n_modes_) +
                                " needs model = 2 (strip) or 3 (cfd): the elastic terms are "
                                "theirs");
  computed_valid_ = false;
  coefficients_.reset();
  strip_.reset();
  modal_.reset();
  cfd_.reset();
  cfd_solved_for_.clear();
  auto open = [this](const std::string& what, const std::string& file) {
    try {
      return context().resolve(file);
    } catch (const std::exception& e) {
      throw std::invalid_argument(what + " = '" + file + "': " + e.what());
    }
  };
  switch (model_) {
    case Coefficients:
      coefficients_ = std::make_unique<aero::CoefficientModel>(
          aero::CoefficientTable::read_csv(open("coefficients_file", coefficients_file_)),
          reference());
      break;
    case Strip: {
      aero::StripSettings s;
      s.body_strips = body_strips_;
      s.fin_strips = fin_strips_;
      strip_ = std::make_unique<aero::StripModel>(
          aero::BodyProfile::read_csv(open("body_file", body_file_)),
          fins_file_.empty() ? std::vector<aero::FinSet>{}
                             : aero::read_fin_sets_csv(open("fins_file", fins_file_)),
          aero::CoefficientTable::read_drag_csv(open("drag_file", drag_file_)), reference(), s);
      build_modal();
      break;
    }
    case Cfd:
      build_cfd();
      break;
    default:
      throw std::invalid_argument("model must be 1 (coefficients), 2 (strip) or 3 (cfd), got " +
                                  std::to_string(model_));
  }
}

void FlowModel::build_modal() {
  if (n_modes_ == 0) return;
  std::filesystem::path path;
  try {
    path = context().resolve(modal_file_);
  } catch (const std::exception& e) {
    throw std::invalid_argument("modal_file = '" + modal_file_ + "': " + e.what());
  }
  const modal::ModalData data = modal::read_modal_data(path);
  if (data.modes.size() < static_cast<std::size_t>(n_modes_))
    throw std::invalid_argument("n_modes = " + std::to_string(n_modes_) + " but modal_file " +
                                path.string() + " has " + std::to_string(data.modes.size()) +
                                " modes");
  modal_ = std::make_unique<aero::ModalStrips>(*strip_, data, static_cast<std::size_t>(n_modes_));
}

aero::StripLoads FlowModel::strip_loads(const aero::FlightCondition& fc) {
  Q_.fill(0.0);
  if (!modal_) return strip_->loads(fc, nullptr, delta_);
  const aero::StripElastic e = modal_->elastic(q_, qdot_);
  aero::StripLoads loads = strip_->loads(fc, &e, delta_);
  modal_->generalised_forces(loads, Q_);
  return loads;
}

atmosphere::AtmosphereState FlowModel::air_at_altitude() const {
  const double altitude = h0_ - r_I_[2];
  try {
    return atmosphere_.at(altitude);
  } catch (const std::out_of_range& e) {
    throw std::invalid_argument("h0 - r_I[3] = " + std::to_string(altitude) + " m: " + e.what());
  }
}

void FlowModel::exit_initialization() {
  // model = cfd: the steady solution of initialization mode is kept when neither the parameters
  // nor the inputs changed since (it is expensive); otherwise it is made again.
  if (model_ != Cfd || !cfd_ || cfd_signature() != cfd_solved_for_) build();
  stepping_ = true;
  compute_outputs();
  cfd_started_ = cfd_ != nullptr;  // the steady start is this one
}

FlowModel::InputVector FlowModel::inputs() const {
  InputVector x{};
  auto at = x.begin();
  for (const auto* a : {&r_I_, &v_B_, &omega_B_}) at = std::copy(a->begin(), a->end(), at);
  at = std::copy(quat_.begin(), quat_.end(), at);
  at = std::copy(delta_.begin(), delta_.end(), at);
  at = std::copy(q_.begin(), q_.end(), at);
  std::copy(qdot_.begin(), qdot_.end(), at);
  return x;
}

void FlowModel::do_step(double /*t*/, double h) {
  if (cfd_) advance_cfd(h);
  compute_outputs();
}

void FlowModel::compute_outputs() {
  // In initialization mode the importer may read the loads before exitInitializationMode
  // (fixed-point initialization, trim): build the model from the parameters set so far;
  // exit_initialization builds it again from the final ones.
  if (!coefficients_ && !strip_ && !cfd_) build();
  const bool memo = stepping_ && !cfd_;
  InputVector x{};
  if (memo) {
    x = inputs();
    if (computed_valid_ && std::memcmp(x.data(), computed_for_.data(), sizeof x) == 0) return;
    computed_valid_ = false;
  }
  require_finite(r_I_.data(), 3, "r_I");
  require_finite(v_B_.data(), 3, "v_B");
  require_finite(quat_.data(), 4, "quat");
  require_finite(omega_B_.data(), 3, "omega_B");
  require_finite(delta_.data(), 4, "delta");
  require_finite(q_.data(), kModes, "modal.q");
  require_finite(qdot_.data(), kModes, "modal.qdot");
  const atmosphere::AtmosphereState air = air_at_altitude();
  Eigen::Vector3d v_air = vec(v_B_);
  if (wind_I_[0] != 0 || wind_I_[1] != 0 || wind_I_[2] != 0) {
    Eigen::Quaterniond q(quat_[0], quat_[1], quat_[2], quat_[3]);
    if (!(q.norm() > 0)) throw std::invalid_argument("input quat is zero");
    v_air -= q.normalized().toRotationMatrix().transpose() * vec(wind_I_);
  }
  const auto fc = aero::FlightCondition::make(v_air, vec(omega_B_), air);
  aero::AeroLoads loads;
  if (cfd_) {
    // Before the first step the loads are those of the steady flow at the current inputs
    // (initialization-mode iterations, trim): solved again, from the last solution, when the
    // inputs changed. After it, the loads are those of the last step's solution. Air at rest
    // relative to the body before the first step (an importer's first read, before the
    // rigid body's outputs reached v_B) is its own steady solution with zero loads: nothing is
    // solved (the solver's stop on a residual rising from zero would refuse it), and the
    // first solve at a non-zero airspeed starts from that free stream.
    // After exitInitializationMode the start is fixed: the inputs an importer sets before the
    // first doStep are that step's (a Gauss-Seidel master gives the end-of-step state), and
    // solving the steady flow again there would only cost time.
    const bool at_rest = cfd_steps_ == 0 && !(fc.speed > 0);
    if (cfd_steps_ == 0 && !at_rest && !cfd_started_ && cfd_signature() != cfd_solved_for_) {
      const CfdLoads& l = cfd_->steady(cfd_inputs(air, 0.0));
      cfd_inner_used_ = l.inner_iterations;
      cfd_solved_for_ = cfd_signature();
    }
    Q_.fill(0.0);
    if (!at_rest) {
      loads.F_B = cfd_->loads().F_B;
      loads.M_B = cfd_->loads().M_B;
      for (Eigen::Index i = 0; i < cfd_->loads().Q.size(); ++i)
        Q_[static_cast<std::size_t>(i)] = cfd_->loads().Q[i];
    }
  } else if (coefficients_) {
    const double mean_delta = 0.25 * (delta_[0] + delta_[1] + delta_[2] + delta_[3]);
    loads = coefficients_->loads(fc, fin_cant_ + mean_delta);
  } else {
    loads = strip_loads(fc);
  }
  put(F_B_, loads.F_B);
  put(M_B_, loads.M_B);
  const auto c = aero::body_coefficients(loads, fc, reference());
  put(CF_, c.force);
  put(CM_, c.moment);
  mach_ = fc.mach;
  alpha_ = fc.alpha;
  beta_ = fc.beta;
  alpha_total_ = fc.alpha_total;
  qbar_ = fc.qbar;
  airspeed_ = fc.speed;
  rho_ = air.density;
  temperature_ = air.temperature;
  pressure_ = air.pressure;
  sound_ = air.speed_of_sound;
  if (memo) computed_for_ = x, computed_valid_ = true;
}

}  // namespace ff::flow

FF_FMI2_MODEL(ff::flow::FlowModel)
