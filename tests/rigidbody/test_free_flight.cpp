// Translational motion against closed forms: the ballistic parabola, loads
// that ramp linearly over a step (input derivatives), and independence of
// the result from how a span is cut into communication steps.
#include <flexflight/rigidbody/propagator.hpp>

#include "measured.hpp"
#include "references.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace ff::rb {
namespace {

constexpr double g0 = 9.80665;

double rel(const Eigen::Vector3d& a, const Eigen::Vector3d& ref) {
  return (a - ref).norm() / ref.norm();
}

using test::expect_within;

class Ballistic : public testing::TestWithParam<Method> {};

TEST_P(Ballistic, ParabolaWithoutAir) {
  // A spinning, tumbling body: with no force its attitude must not leak into
  // the translation.
  const RigidBodyDynamics dyn(MassProperties(2.5, InertiaParameters{0.1, 1.0, 1.2, 0.0, 0.05, 0.0}),
                              g0);
  RigidBodyPropagator prop(dyn, IntegratorSettings{GetParam(), 1e-12, 1e-12});
  State s;
  s.r_I = {0.0, 0.0, -1500.0};
  s.v_I = {320.0, 4.0, -180.0};
  s.q = quat_from_euler321({0.1, 0.5, 0.0});
  s.omega_B = {60.0, 0.3, -0.2};
  const State s0 = s;
  const Eigen::Vector3d g(0.0, 0.0, g0);
  double worst_r = 0.0, worst_v = 0.0;
  const double h = 0.25;
  for (int k = 1; k <= 160; ++k) {  // 40 s, the body climbs and falls back
    s = prop.advance(s, h, Loads{});
    const double t = k * h;
    worst_r = std::max(worst_r, rel(s.r_I, s0.r_I + s0.v_I * t + 0.5 * g * t * t));
    worst_v = std::max(worst_v, rel(s.v_I, s0.v_I + g * t));
  }
  expect_within("ballistic position, max relative error", worst_r, 1e-10);
  expect_within("ballistic velocity, max relative error", worst_v, 1e-10);
}

INSTANTIATE_TEST_SUITE_P(OneStepAndAdams, Ballistic,
                         testing::Values(Method::Dopri5, Method::Erk, Method::Adams),
                         [](const auto& p) { return std::string(method_name(p.param)); });

TEST(FreeFlight, LinearlyRampingLoadsOverOneStep) {
  // Fixed attitude, rotation about the principal x axis only: the force ramp
  // integrates to a cubic in position and the moment ramp to a cubic in roll.
  const double m = 3.0, ixx = 0.2;
  const RigidBodyDynamics dyn(MassProperties(m, InertiaParameters{ixx, 1.0, 1.0}), g0);
  RigidBodyPropagator prop(dyn, IntegratorSettings{Method::Adams, 1e-12, 1e-14});
  State s;
  s.r_I = {10.0, -5.0, -100.0};
  s.v_I = {50.0, 1.0, -20.0};
  s.q = quat_from_euler321({0.3, 0.2, 0.0});
  Loads loads;
  loads.F_B = {30.0, -6.0, 9.0};
  loads.F_B_dot = {-12.0, 4.0, 3.0};
  loads.M_B = {0.4, 0.0, 0.0};
  loads.M_B_dot = {-0.1, 0.0, 0.0};
  const double h = 2.0;
  const State e = prop.advance(s, h, loads);

  const Eigen::Matrix3d c_bi =
      test::dcm_321(0.3, 0.2, 0.0);  // the roll axis is body x: R(t) = R0 Rx
  // Roll angle phi(t) = (M0 t^2/2 + dM t^3/6) / Ixx; the force in inertial
  // axes is R0 Rx(phi(t)) F(t): integrate it in closed form only where phi
  // leaves F unchanged, so use the x-components (along the roll axis) and
  // check the rest through the roll angle.
  const double phi = (0.4 * h * h / 2 - 0.1 * h * h * h / 6) / ixx;
  const Eigen::Quaterniond q_ref =
      quat_from_euler321({0.3, 0.2, 0.0}) *
      Eigen::Quaterniond(Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX()));
  expect_within(
      "moment ramp: roll rate relative error",
      std::abs(e.omega_B.x() - (0.4 * h - 0.1 * h * h / 2) / ixx) / std::abs(e.omega_B.x()), 1e-10);
  expect_within("moment ramp: attitude error (rad)", test::attitude_error(e.q, q_ref), 1e-10);

  // Along the body x axis (which does not move while rolling about it):
  const Eigen::Vector3d x_I = c_bi.transpose().col(0);
  const double fx = 30.0, dfx = -12.0;
  const double dv_ref = (fx * h + dfx * h * h / 2) / m + g0 * x_I.z() * h;
  const double dr_ref = (s.v_I.dot(x_I)) * h + (fx * h * h / 2 + dfx * h * h * h / 6) / m +
                        0.5 * g0 * x_I.z() * h * h;
  expect_within("force ramp: axial velocity change relative error",
                std::abs((e.v_I - s.v_I).dot(x_I) - dv_ref) / std::abs(dv_ref), 1e-10);
  expect_within("force ramp: axial displacement relative error",
                std::abs((e.r_I - s.r_I).dot(x_I) - dr_ref) / std::abs(dr_ref), 1e-10);
}

TEST(FreeFlight, RampWithoutRotationIsCubic) {
  const double m = 3.0;
  const RigidBodyDynamics dyn(MassProperties(m, InertiaParameters{}), g0);
  RigidBodyPropagator prop(dyn, IntegratorSettings{Method::Adams, 1e-12, 1e-14});
  State s;
  s.v_I = {50.0, 1.0, -20.0};
  s.q = quat_from_euler321({-0.7, 0.4, 1.1});
  Loads loads;
  loads.F_B = {30.0, -6.0, 9.0};
  loads.F_B_dot = {-12.0, 4.0, 3.0};
  const double h = 1.5;
  const State e = prop.advance(s, h, loads);
  const Eigen::Matrix3d r = test::dcm_321(-0.7, 0.4, 1.1).transpose();
  const Eigen::Vector3d g(0.0, 0.0, g0);
  const Eigen::Vector3d v_ref = s.v_I + r * (loads.F_B * h + loads.F_B_dot * h * h / 2) / m + g * h;
  const Eigen::Vector3d r_ref =
      s.v_I * h + r * (loads.F_B * h * h / 2 + loads.F_B_dot * h * h * h / 6) / m + g * h * h / 2;
  expect_within("force ramp, fixed attitude: velocity relative error", rel(e.v_I, v_ref), 1e-10);
  expect_within("force ramp, fixed attitude: position relative error", rel(e.r_I, r_ref), 1e-10);
}

TEST(FreeFlight, SameSpanInOneTenOrThousandSteps) {
  const RigidBodyDynamics dyn(
      MassProperties(20.0, InertiaParameters{0.05, 0.9, 0.9, 0.0, 0.01, 0.0}), g0);
  const IntegratorSettings settings{};  // the FMU's defaults: rtol 1e-10, atol 1e-12
  State s0;
  s0.r_I = {0.0, 0.0, -10.0};
  s0.v_I = {800.0, 0.0, -30.0};
  s0.q = quat_from_euler321({0.0, 0.04, 0.0});
  s0.omega_B = {300.0, 2.0, -1.0};
  Loads loads;
  loads.F_B = {-400.0, 15.0, -20.0};
  loads.M_B = {-0.5, 3.0, -2.0};
  auto run = [&](int n) {
    RigidBodyPropagator prop(dyn, settings);
    State s = s0;
    for (int k = 0; k < n; ++k) s = prop.advance(s, 1.0 / n, loads);
    return s;
  };
  const State a = run(1), b = run(10), c = run(1000);
  // The split runs end internal steps at every point (and CVODE would begin
  // again at order 1), so they accumulate their own local errors: compare at
  // 100 rtol, the attitude relative to the angle swept.
  const double tol = 100 * settings.rtol;
  const double swept = s0.omega_B.norm() * 1.0;
  for (const State* x : {&b, &c}) {
    const char* label = x == &b ? "10 vs 1 steps" : "1000 vs 1 steps";
    const double dr = rel(x->r_I, a.r_I), dv = rel(x->v_I, a.v_I);
    const double dq = test::attitude_error(x->q, a.q) / swept, dw = rel(x->omega_B, a.omega_B);
    std::printf(
        "[measured] %s: r %.2e v %.2e q %.2e (of the angle swept) omega %.2e (tolerance %.0e)\n",
        label, dr, dv, dq, dw, tol);
    EXPECT_LE(std::max({dr, dv, dq, dw}), tol) << label;
  }
}

}  // namespace
}  // namespace ff::rb
