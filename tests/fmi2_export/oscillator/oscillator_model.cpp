#include "oscillator_model.hpp"

#include <cmath>
#include <stdexcept>

namespace ff::testfmu {

Oscillator::Oscillator(const fmi::ModelContext& context) : Model(context) {
  auto& t = variables();
  // "N.s/m" etc. come from the SI catalogue; one unit registered by hand
  // shows that a model may define its own.
  t.add_unit({"N/m", md::BaseUnit{1, 0, -2, 0, 0, 0, 0, 0, 1.0, 0.0}, {}});
  t.add_type({"Integrator",
              "Fixed-step scheme",
              md::VarType::Enumeration,
              "",
              "",
              std::nullopt,
              std::nullopt,
              {{"euler", Euler, "explicit Euler"}, {"rk4", RungeKutta4, "classic Runge-Kutta"}}});

  t.real("m", mass_, "mass").parameter().unit("kg").min(0.0);
  t.real("c", damping_, "viscous damping").parameter().tunable().unit("N.s/m").min(0.0);
  t.real("k", stiffness_, "stiffness").parameter().unit("N/m").min(0.0);
  t.real("x0", x0_, "initial position").parameter().unit("m");
  t.real("v0", v0_, "initial velocity").parameter().unit("m/s");
  t.integer("substeps", substeps_, "integrator steps per communication step").parameter().min(1);
  t.enumeration("integrator", "Integrator", integrator_, "integration scheme").parameter();
  t.boolean("damping_on", damping_on_, "apply the damping force").parameter();
  t.string("label", label_, "free text, echoed in the status").parameter();
  vr_force_ = t.real("F", force_, "external force").input().unit("N").value_references()[0];
  vr_x_ = t.real("x", x_, "position")
              .output()
              .unit("m")
              .display_unit("mm")
              .depends_on({"x0"})
              .value_references()[0];
  vr_v_ = t.real("v", v_, "velocity").output().unit("m/s").depends_on({"v0"}).value_references()[0];
  t.real("a", a_, "acceleration")
      .output()
      .unit("m/s2")
      .depends_on({"F", "x0", "v0", "m", "c", "k"});
  t.real("energy", energy_, "kinetic plus potential energy")
      .output()
      .unit("J")
      .depends_on({"x0", "v0", "m", "k"});
  t.integer("steps_taken", steps_taken_, "integrator steps so far").output();
  t.boolean("moving", moving_, "|v| > 1e-6 m/s").output();
  t.string("status", status_, "what the model did last").output();
}

fmi::ModelInfo Oscillator::info() const {
  fmi::ModelInfo i;
  i.model_name = "Oscillator";
  i.model_identifier = "Oscillator";
  i.description = "Damped oscillator m x'' + c x' + k x = F (flexflight export-layer test FMU)";
  i.version = "1.0";
  i.capabilities.can_interpolate_inputs = true;
  i.capabilities.max_output_derivative_order = 1;
  i.capabilities.provides_directional_derivative = true;
  i.default_experiment = {0.0, 10.0, 1e-8, 0.01};
  return i;
}

void Oscillator::check_parameters() const {
  if (!(mass_ > 0) || !std::isfinite(mass_)) throw std::invalid_argument("m must be > 0");
  if (!(stiffness_ >= 0)) throw std::invalid_argument("k must be >= 0");
  if (!(damping_ >= 0)) throw std::invalid_argument("c must be >= 0");
  if (substeps_ < 1) throw std::invalid_argument("substeps must be >= 1");
  if (integrator_ != Euler && integrator_ != RungeKutta4)
    throw std::invalid_argument("integrator must be 1 (euler) or 2 (rk4)");
}

std::array<double, 2> Oscillator::rhs(double x, double v, double force) const {
  const double c = damping_on_ ? damping_ : 0.0;
  return {v, (force - c * v - stiffness_ * x) / mass_};
}

void Oscillator::compute_outputs() {
  if (!std::isfinite(force_)) throw std::invalid_argument("input F is not finite");
  a_ = rhs(x_, v_, force_)[1];
  energy_ = 0.5 * mass_ * v_ * v_ + 0.5 * stiffness_ * x_ * x_;
  moving_ = std::abs(v_) > 1e-6;
}

void Oscillator::exit_initialization() {
  check_parameters();
  x_ = x0_;
  v_ = v0_;
  steps_taken_ = 0;
  status_ = label_ + ": initialized";
  compute_outputs();
}

void Oscillator::do_step(double t, double h) {
  (void)t;
  if (!std::isfinite(force_)) throw std::invalid_argument("input F is not finite");
  const double F_dot = input_derivative(vr_force_, 1);  // N/s, F linear over the step
  const double dt = h / substeps_;
  for (int i = 0; i < substeps_; ++i) {
    const double s = i * dt;
    if (integrator_ == Euler) {
      const auto k1 = rhs(x_, v_, force_ + F_dot * s);
      x_ += dt * k1[0];
      v_ += dt * k1[1];
    } else {
      const auto k1 = rhs(x_, v_, force_ + F_dot * s);
      const auto k2 =
          rhs(x_ + 0.5 * dt * k1[0], v_ + 0.5 * dt * k1[1], force_ + F_dot * (s + 0.5 * dt));
      const auto k3 =
          rhs(x_ + 0.5 * dt * k2[0], v_ + 0.5 * dt * k2[1], force_ + F_dot * (s + 0.5 * dt));
      const auto k4 = rhs(x_ + dt * k3[0], v_ + dt * k3[1], force_ + F_dot * (s + dt));
      x_ += dt / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]);
      v_ += dt / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1]);
    }
    ++steps_taken_;
  }
  status_ = label_ + ": stepped";
  compute_outputs();
  a_ = rhs(x_, v_, force_ + F_dot * h)[1];  // with the input as interpolated to the step's end
}

double Oscillator::output_derivative(md::ValueReference vr, int order) const {
  if (order == 1 && vr == vr_x_) return v_;
  if (order == 1 && vr == vr_v_) return a_;
  return Model::output_derivative(vr, order);
}

}  // namespace ff::testfmu

FF_FMI2_MODEL(ff::testfmu::Oscillator)
