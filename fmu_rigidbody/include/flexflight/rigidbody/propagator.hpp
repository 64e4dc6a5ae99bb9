// Advances the rigid body over one communication step with the integrator of
// the settings (ode_integrator.hpp: ARKODE explicit Runge–Kutta by default,
// CVODE Adams or BDF).
#pragma once

#include <flexflight/rigidbody/dynamics.hpp>
#include <flexflight/rigidbody/ode_integrator.hpp>

#include <memory>

namespace ff::rb {

struct StepReport {
  IntegrationStats stats;
  double quat_norm_error = 0.0;  // | |q| - 1 | at the end, before renormalising
};

class RigidBodyPropagator {
 public:
  RigidBodyPropagator(RigidBodyDynamics dynamics, const IntegratorSettings& settings);

  const RigidBodyDynamics& dynamics() const { return dynamics_; }
  const IntegratorSettings& settings() const { return integrator_->settings(); }

  // The state after h > 0 seconds from s under loads linear over the step
  // (tau = 0 at its start). The integrator starts afresh at every call, so
  // the result depends on (s, h, loads, first_step) only; the quaternion is
  // renormalised at the end. `first_step`: the first internal step to try
  // (explicit RK; 0: estimated), e.g. report->stats.next_step of the step
  // before. Throws std::invalid_argument on a non-finite load or state
  // component.
  State advance(const State& s, double h, const Loads& loads, StepReport* report = nullptr,
                double first_step = 0.0);

 private:
  class System;
  RigidBodyDynamics dynamics_;
  std::unique_ptr<OdeIntegrator> integrator_;
};

// Throws std::invalid_argument naming `name[i]` (1-based) when v has a NaN or
// an infinite component.
void require_finite(const Eigen::Vector3d& v, const char* name);

}  // namespace ff::rb
