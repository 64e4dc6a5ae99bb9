#include "rigidbody_model.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace ff::rb {

namespace {

Eigen::Vector3d vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

void put(std::array<double, 3>& a, const Eigen::Vector3d& v) {
  for (std::size_t i = 0; i < 3; ++i) a[i] = v[static_cast<Eigen::Index>(i)];
}

std::array<md::ValueReference, 3> three(const std::vector<md::ValueReference>& v) {
  return {v.at(0), v.at(1), v.at(2)};
}

}  // namespace

RigidBodyModel::RigidBodyModel(const fmi::ModelContext& context) : Model(context) {
  auto& t = variables();
  // Units (and the deg display units) come from the SI catalogue of modeldesc.
  t.add_type(
      {"RigidBody.Method",
       "integration method",
       md::VarType::Enumeration,
       "",
       "",
       std::nullopt,
       std::nullopt,
       {{"adams", Adams, "CVODE Adams-Moulton with fixed-point iteration"},
        {"bdf", Bdf, "CVODE BDF with Newton iteration and a dense difference-quotient Jacobian"},
        {"erk", Erk, "SUNDIALS ARKODE explicit Runge-Kutta, Dormand-Prince 7-4-5 (one-step)"},
        {"dopri5", Dopri5, "Boost.Odeint Dormand-Prince 5(4), controlled (one-step; default)"}}});
  register_parameters();
  register_inputs_and_outputs();
  vr_F_B_ = three(t.value_references("F_B"));
  vr_M_B_ = three(t.value_references("M_B"));
  load_initial_state();
  update_outputs(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
}

void RigidBodyModel::register_parameters() {
  auto& t = variables();
  t.real("mass", mass_, "mass").parameter().unit("kg").min(0.0);
  t.real("Ixx", inertia_.Ixx, "moment of inertia about body x (axis), centroid")
      .parameter()
      .unit("kg.m2")
      .min(0.0);
  t.real("Iyy", inertia_.Iyy, "moment of inertia about body y").parameter().unit("kg.m2").min(0.0);
  t.real("Izz", inertia_.Izz, "moment of inertia about body z").parameter().unit("kg.m2").min(0.0);
  t.real("Ixy", inertia_.Ixy, "product of inertia int(x y dm); tensor entry -Ixy")
      .parameter()
      .unit("kg.m2");
  t.real("Ixz", inertia_.Ixz, "product of inertia int(x z dm); tensor entry -Ixz")
      .parameter()
      .unit("kg.m2");
  t.real("Iyz", inertia_.Iyz, "product of inertia int(y z dm); tensor entry -Iyz")
      .parameter()
      .unit("kg.m2");
  t.real("g", g_, "gravitational acceleration, along +z (down)").parameter().unit("m/s2");
  t.real_array("r_I0", r_I0_,
               "initial centroid position, inertial axes (x downrange, y right, z down)")
      .parameter()
      .unit("m");
  t.real_array("v_I0", v_I0_, "initial centroid velocity, inertial axes").parameter().unit("m/s");
  t.real_array("euler0", euler0_,
               "initial Euler angles 3-2-1: [1] psi (yaw), [2] theta (pitch), [3] phi (roll)")
      .parameter()
      .unit("rad")
      .display_unit("deg");
  t.real_array("omega_B0", omega_B0_, "initial body rates (p, q, r)")
      .parameter()
      .unit("rad/s")
      .display_unit("deg/s");
  t.real("rtol", rtol_, "integrator relative tolerance").parameter().min(0.0).max(1.0);
  t.real("atol", atol_, "integrator absolute tolerance (every state component)")
      .parameter()
      .min(0.0);
  t.real("max_step", max_step_, "largest internal step, 0 for no limit")
      .parameter()
      .unit("s")
      .min(0.0);
  t.enumeration("method", "RigidBody.Method", method_, "integration method").parameter();
  t.integer("max_steps", max_steps_, "most internal steps in one doStep")
      .parameter()
      .min(1)
      .max(1e6);
}

void RigidBodyModel::register_inputs_and_outputs() {
  auto& t = variables();
  t.real_array("F_B", F_B_, "applied force (aerodynamic), body axes").input().unit("N");
  t.real_array("M_B", M_B_, "applied moment about the centroid, body axes").input().unit("N.m");

  t.real_array("r_I", r_I_, "centroid position, inertial axes")
      .output()
      .unit("m")
      .depends_on({"r_I0"});
  t.real_array("v_I", v_I_, "centroid velocity, inertial axes")
      .output()
      .unit("m/s")
      .depends_on({"v_I0"});
  t.real_array("v_B", v_B_, "centroid velocity, body axes (u, v, w)")
      .output()
      .unit("m/s")
      .depends_on({"v_I0", "euler0"});
  t.real_array("quat", quat_,
               "attitude quaternion, scalar first, inertial axes to body axes: v_I = R(q) v_B")
      .output()
      .depends_on({"euler0"});
  t.real_array("euler", euler_,
               "Euler angles 3-2-1: [1] psi (yaw), [2] theta (pitch), [3] phi (roll)")
      .output()
      .unit("rad")
      .display_unit("deg")
      .depends_on({"euler0"});
  t.real_array("omega_B", omega_B_, "body rates (p, q, r)")
      .output()
      .unit("rad/s")
      .display_unit("deg/s")
      .depends_on({"omega_B0"});
  t.real_array("a_B", a_B_, "centroid acceleration (inertial, gravity included), body axes")
      .output()
      .unit("m/s2")
      .depends_on({"F_B", "mass", "g", "euler0"});
  t.real_array("omegadot_B", omegadot_B_, "angular acceleration, body axes")
      .output()
      .unit("rad/s2")
      .depends_on({"M_B", "omega_B0", "Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz"});
  t.real("alpha", alpha_, "angle of attack atan2(w, u)")
      .output()
      .unit("rad")
      .display_unit("deg")
      .depends_on({"v_I0", "euler0"});
  t.real("beta", beta_, "sideslip angle asin(v / |V|)")
      .output()
      .unit("rad")
      .display_unit("deg")
      .depends_on({"v_I0", "euler0"});
  t.real("alpha_total", alpha_total_, "total angle of attack acos(u / |V|)")
      .output()
      .unit("rad")
      .display_unit("deg")
      .depends_on({"v_I0", "euler0"});
  t.real("erk_step", erk_step_,
         "Runge-Kutta (dopri5, erk): first internal step of the next doStep (0: none yet)")
      .local()
      .unit("s");
}

fmi::ModelInfo RigidBodyModel::info() const {
  fmi::ModelInfo i;
  i.model_name = "RigidBody";
  i.model_identifier = "RigidBody";
  i.description =
      "6-DOF rigid-body flight dynamics over a flat earth (quaternion attitude; Dormand-Prince "
      "Runge-Kutta of Boost.Odeint or SUNDIALS ARKODE, or SUNDIALS CVODE)";
  i.version = "1.0";
  i.capabilities.can_handle_variable_communication_step_size = true;
  i.capabilities.can_interpolate_inputs = true;
  i.capabilities.can_get_and_set_fmu_state = true;
  i.capabilities.can_serialize_fmu_state = true;
  i.default_experiment = {0.0, 1.0, std::nullopt, 1e-3};
  return i;
}

void RigidBodyModel::configure() {
  IntegratorSettings s;
  switch (method_) {
    case Adams:
      s.method = Method::Adams;
      break;
    case Bdf:
      s.method = Method::Bdf;
      break;
    case Erk:
      s.method = Method::Erk;
      break;
    case Dopri5:
      s.method = Method::Dopri5;
      break;
    default:
      throw std::invalid_argument("method must be 1 (adams), 2 (bdf), 3 (erk) or 4 (dopri5), got " +
                                  std::to_string(method_));
  }
  s.rtol = rtol_;
  s.atol = atol_;
  s.max_step = max_step_;
  s.max_steps = max_steps_;
  propagator_ = std::make_unique<RigidBodyPropagator>(
      RigidBodyDynamics(MassProperties(mass_, inertia_), g_), s);
}

void RigidBodyModel::load_initial_state() {
  State s;
  s.r_I = vec(r_I0_);
  s.v_I = vec(v_I0_);
  s.q = quat_from_euler321({euler0_[0], euler0_[1], euler0_[2]});
  s.omega_B = vec(omega_B0_);
  store(s);
  erk_step_ = 0.0;
}

State RigidBodyModel::state() const {
  State s;
  s.r_I = vec(r_I_);
  s.v_I = vec(v_I_);
  s.q = Eigen::Quaterniond(quat_[0], quat_[1], quat_[2], quat_[3]);
  s.omega_B = vec(omega_B_);
  return s;
}

void RigidBodyModel::store(const State& s) {
  put(r_I_, s.r_I);
  put(v_I_, s.v_I);
  quat_ = {s.q.w(), s.q.x(), s.q.y(), s.q.z()};
  put(omega_B_, s.omega_B);
}

Loads RigidBodyModel::loads() const {
  Loads l;
  l.F_B = vec(F_B_);
  l.M_B = vec(M_B_);
  for (std::size_t i = 0; i < 3; ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    l.F_B_dot[k] = input_derivative(vr_F_B_[i], 1);
    l.M_B_dot[k] = input_derivative(vr_M_B_[i], 1);
  }
  require_finite(l.F_B, "F_B");
  require_finite(l.M_B, "M_B");
  require_finite(l.F_B_dot, "der(F_B)");
  require_finite(l.M_B_dot, "der(M_B)");
  return l;
}

void RigidBodyModel::update_outputs(const Eigen::Vector3d& F_B, const Eigen::Vector3d& M_B) {
  const State s = state();
  // Before initialization the parameters may still be invalid: outputs that
  // need the mass properties stay as they are until they are checked.
  const Eigen::Matrix3d c_bi = body_to_inertial(s.q).transpose();
  const Eigen::Vector3d v_B = c_bi * s.v_I;
  const EulerAngles e = euler321_from_quat(s.q);
  const AeroAngles a = aero_angles(v_B);
  put(v_B_, v_B);
  euler_ = {e.psi, e.theta, e.phi};
  alpha_ = a.alpha;
  beta_ = a.beta;
  alpha_total_ = a.alpha_total;
  if (propagator_) {
    const Kinematics k = propagator_->dynamics().kinematics(s, F_B, M_B);
    put(a_B_, k.a_B);
    put(omegadot_B_, k.omegadot_B);
  }
}

void RigidBodyModel::enter_initialization() { in_initialization_ = true; }

void RigidBodyModel::exit_initialization() {
  configure();
  for (const auto& [name, v] : {std::pair{"r_I0", &r_I0_},
                                {"v_I0", &v_I0_},
                                {"euler0", &euler0_},
                                {"omega_B0", &omega_B0_}}) {
    require_finite(vec(*v), name);
  }
  load_initial_state();
  const Loads l = loads();
  update_outputs(l.F_B, l.M_B);
  in_initialization_ = false;
  std::ostringstream msg;
  msg << "RigidBody: mass " << mass_ << " kg, "
      << (method_ == Bdf     ? "CVODE BDF"
          : method_ == Adams ? "CVODE Adams"
                             : "ARKODE ERK")
      << ", rtol " << rtol_ << ", atol " << atol_;
  logger().info(msg.str());
}

void RigidBodyModel::compute_outputs() {
  if (in_initialization_) {
    // Parameters may change until exitInitializationMode: follow them.
    propagator_.reset();
    load_initial_state();
    try {
      configure();
    } catch (const std::invalid_argument&) {
      // Reported by exitInitializationMode; outputs needing them wait.
    }
  }
  const Loads l = loads();
  update_outputs(l.F_B, l.M_B);
}

void RigidBodyModel::check_rotation_per_step(const Loads& l, double h) const {
  // The integrator's work grows with the angle turned in one communication
  // step (its internal steps resolve each turn): bounded work means refusing
  // rates or moments that would turn the body more than this in one step.
  constexpr double kMaxTurn = 1e4;  // rad, ~1600 revolutions
  const State s = state();
  const Kinematics k = propagator_->dynamics().kinematics(s, l.F_B, l.M_B);
  const double turn = s.omega_B.norm() * h + 0.5 * k.omegadot_B.norm() * h * h;
  if (!(turn <= kMaxTurn)) {
    std::ostringstream msg;
    msg << "omega_B = " << s.omega_B.norm() << " rad/s and M_B (angular acceleration "
        << k.omegadot_B.norm() << " rad/s2) would turn the body by " << turn
        << " rad in one step of " << h << " s (at most " << kMaxTurn << ")";
    throw std::invalid_argument(msg.str());
  }
}

void RigidBodyModel::do_step(double /*t*/, double h) {
  if (!propagator_) configure();
  const Loads l = loads();
  check_rotation_per_step(l, h);
  StepReport report;
  const State next = propagator_->advance(state(), h, l, &report, erk_step_);
  store(next);
  erk_step_ = report.stats.next_step;
  // Outputs at the step's end, with the inputs as interpolated there.
  update_outputs(l.force(h), l.moment(h));
}

void RigidBodyModel::save_state(md::ByteWriter& out) const {
  out.put(in_initialization_);
  // Configured after exitInitializationMode, whose parameters are then fixed
  // (in initialization mode they may have changed since the last configure()).
  out.put(propagator_ != nullptr && !in_initialization_);
}

void RigidBodyModel::restore_state(md::ByteReader& in) {
  const bool in_initialization = in.get<bool>();
  const bool configured = in.get<bool>();
  // The layer has restored the parameters already; rebuild from them (the
  // propagator keeps nothing between steps), or stay unconfigured as the saved
  // instance was, so that a state saved before initialization always restores.
  propagator_.reset();
  if (configured) configure();
  in_initialization_ = in_initialization;
}

}  // namespace ff::rb

FF_FMI2_MODEL(ff::rb::RigidBodyModel)
