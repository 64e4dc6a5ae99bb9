#include <flexflight/rigidbody/propagator.hpp>

#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace ff::rb {

void require_finite(const Eigen::Vector3d& v, const char* name) {
  for (Eigen::Index i = 0; i < 3; ++i) {
    if (!std::isfinite(v[i])) {
      std::ostringstream msg;
      msg << name << "[" << i + 1 << "] is not finite (" << v[i] << ")";
      throw std::invalid_argument(msg.str());
    }
  }
}

class RigidBodyPropagator::System final : public OdeSystem {
 public:
  System(const RigidBodyDynamics& dynamics, const Loads& loads)
      : dynamics_(dynamics), loads_(loads) {}
  void rhs(double tau, std::span<const double> y, std::span<double> ydot) override {
    dynamics_.derivative(y.first<State::size>(), loads_.force(tau), loads_.moment(tau),
                         ydot.first<State::size>());
  }

 private:
  const RigidBodyDynamics& dynamics_;
  const Loads& loads_;
};

RigidBodyPropagator::RigidBodyPropagator(RigidBodyDynamics dynamics,
                                         const IntegratorSettings& settings)
    : dynamics_(std::move(dynamics)), integrator_(make_integrator(State::size, settings)) {}

State RigidBodyPropagator::advance(const State& s, double h, const Loads& loads, StepReport* report,
                                   double first_step) {
  require_finite(loads.F_B, "F_B");
  require_finite(loads.M_B, "M_B");
  require_finite(loads.F_B_dot, "der(F_B)");
  require_finite(loads.M_B_dot, "der(M_B)");
  require_finite(s.r_I, "r_I");
  require_finite(s.v_I, "v_I");
  require_finite(s.omega_B, "omega_B");
  if (!s.q.coeffs().allFinite() || !(s.q.norm() > 0.0)) {
    throw std::invalid_argument("quat is not a finite, non-zero quaternion");
  }
  if (!std::isfinite(h) || !(h > 0.0)) {
    std::ostringstream msg;
    msg << "the communication step size must be finite and > 0, got " << h;
    throw std::invalid_argument(msg.str());
  }
  std::array<double, State::size> y{};
  State start = s;
  start.q.normalize();
  start.pack(y);
  System system(dynamics_, loads);
  const IntegrationStats stats = integrator_->integrate(system, 0.0, h, y, first_step);
  State end = State::unpack(y);
  const double norm = end.q.norm();
  end.q.coeffs() /= norm;
  if (report != nullptr) {
    report->stats = stats;
    report->quat_norm_error = std::abs(norm - 1.0);
  }
  return end;
}

}  // namespace ff::rb
