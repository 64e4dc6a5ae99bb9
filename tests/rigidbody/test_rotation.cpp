// Torque-free rotation against closed forms and invariants: the symmetric
// top's precession, the Dzhanibekov (intermediate-axis) flip, pitching
// through +-90 deg, unit quaternion, Adams vs BDF.
#include <flexflight/rigidbody/propagator.hpp>

#include "measured.hpp"
#include "references.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

namespace ff::rb {
namespace {

constexpr double pi = std::numbers::pi;

using test::expect_within;

const IntegratorSettings tight{Method::Adams, 1e-13, 1e-15};

class SymmetricTop : public testing::TestWithParam<Method> {};

TEST_P(SymmetricTop, MatchesClosedFormPrecessionOver100NutationPeriods) {
  const test::AxisymmetricTop ref{
      0.5, 2.0, quat_from_euler321({0.3, -0.2, 0.1}), {20.0, 1.0, -0.5}};
  const RigidBodyDynamics dyn(MassProperties(1.0, InertiaParameters{ref.Ia, ref.It, ref.It}), 0.0);
  IntegratorSettings settings = tight;
  settings.method = GetParam();
  RigidBodyPropagator prop(dyn, settings);
  State s;
  s.q = ref.q0;
  s.omega_B = ref.omega0;
  const double period = 2 * pi / std::abs(ref.nutation_rate());
  const int steps_per_period = 4, periods = 100;
  double worst_w = 0.0, worst_q = 0.0, worst_norm = 0.0;
  for (int k = 1; k <= periods * steps_per_period; ++k) {
    StepReport rep;
    s = prop.advance(s, period / steps_per_period, Loads{}, &rep);
    const double t = k * period / steps_per_period;
    worst_w = std::max(worst_w, (s.omega_B - ref.omega_B(t)).norm() / ref.omega0.norm());
    worst_q = std::max(worst_q, test::attitude_error(s.q, ref.attitude(t)));
    worst_norm = std::max(worst_norm, rep.quat_norm_error);
  }
  // The 1e-8 holds for explicit Runge–Kutta (the FMU's default) and
  // Adams. BDF (order <= 5) at the same tolerances is held to 1e-7 and 1e-11 here.
  if (GetParam() != Method::Bdf) {
    const std::string m = std::string("top (") + method_name(GetParam()) + "): ";
    expect_within(m + "body rates, max relative error", worst_w, 1e-8);
    expect_within(m + "attitude, max error (rad)", worst_q, 1e-8);
    expect_within(m + "| |q|-1 | per step", worst_norm, 1e-12);
  } else {
    expect_within("top (BDF): body rates, max relative error", worst_w, 1e-8);
    expect_within("top (BDF): attitude, max error (rad)", worst_q, 1e-7);
    expect_within("top (BDF): | |q|-1 | per step", worst_norm, 1e-11);
  }
}

INSTANTIATE_TEST_SUITE_P(All, SymmetricTop,
                         testing::Values(Method::Dopri5, Method::Erk, Method::Adams, Method::Bdf),
                         [](const auto& p) { return std::string(method_name(p.param)); });

// Intermediate-axis rotation, principal moments (1, 2, 3) about axes given by
// `principal` (body axes), so products of inertia appear when it is not I.
void dzhanibekov(const Eigen::Matrix3d& principal, const std::string& label, Method method) {
  const Eigen::Matrix3d j =
      principal * Eigen::Vector3d(1.0, 2.0, 3.0).asDiagonal() * principal.transpose();
  const RigidBodyDynamics dyn(MassProperties(1.0, j), 0.0);
  IntegratorSettings settings = tight;
  settings.method = method;
  RigidBodyPropagator prop(dyn, settings);
  State s;
  s.q = quat_from_euler321({0.5, 0.2, -0.4});
  s.omega_B = principal * Eigen::Vector3d(1e-3, 2.0, 1e-3);
  const double e0 = dyn.rotational_energy(s);
  const Eigen::Vector3d h0 = dyn.angular_momentum_I(s);
  double worst_e = 0.0, worst_h = 0.0;
  int flips = 0;
  double previous = 2.0;
  const double h = 0.05;
  for (int k = 1; k <= 2000; ++k) {  // 100 s
    s = prop.advance(s, h, Loads{});
    worst_e = std::max(worst_e, std::abs(dyn.rotational_energy(s) - e0) / e0);
    worst_h = std::max(worst_h, (dyn.angular_momentum_I(s) - h0).norm() / h0.norm());
    const double along_intermediate = (principal.transpose() * s.omega_B).y();
    if (along_intermediate * previous < 0) ++flips;
    previous = along_intermediate;
  }
  std::printf("[measured] Dzhanibekov %s: %d sign changes of the intermediate-axis rate in 100 s\n",
              label.c_str(), flips);
  EXPECT_GE(flips, 4) << label;  // e-folding time 0.87 s: the first flip comes after ~7 s
  expect_within(std::string("Dzhanibekov ") + label + ": energy, max relative error", worst_e,
                1e-9);
  expect_within(std::string("Dzhanibekov ") + label + ": H_I vector, max relative error", worst_h,
                1e-9);
}

TEST(Dzhanibekov, PrincipalAxesConserveEnergyAndMomentumAndFlip) {
  dzhanibekov(Eigen::Matrix3d::Identity(), "principal (dopri5)", Method::Dopri5);
  dzhanibekov(Eigen::Matrix3d::Identity(), "principal (erk)", Method::Erk);
  dzhanibekov(Eigen::Matrix3d::Identity(), "principal (Adams)", Method::Adams);
}

TEST(Dzhanibekov, ProductsOfInertiaConserveEnergyAndMomentumAndFlip) {
  const Eigen::Matrix3d principal = (Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) *
                                     Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitY()))
                                        .toRotationMatrix();
  dzhanibekov(principal, "full tensor (dopri5)", Method::Dopri5);
  dzhanibekov(principal, "full tensor (erk)", Method::Erk);
  dzhanibekov(principal, "full tensor (Adams)", Method::Adams);
}

TEST(Attitude, PitchThroughPlusMinus90Degrees) {
  // Constant pitch rate about a principal axis under gravity: the nose loops
  // through straight up and straight down; closed form q(t) = q0 q_y(q t).
  const double rate = 1.3;
  const RigidBodyDynamics dyn(MassProperties(1.0, InertiaParameters{0.1, 1.0, 1.0}), 9.81);
  RigidBodyPropagator prop(dyn, {});
  State s;
  s.q = quat_from_euler321({0.2, 0.0, 0.0});
  s.omega_B = {0.0, rate, 0.0};
  s.v_I = {100.0, 0.0, 0.0};
  double worst_q = 0.0, max_theta = 0.0, min_theta = 0.0, worst_euler = 0.0;
  const double h = 0.01;
  for (int k = 1; k <= 1000; ++k) {  // 10 s, two loops
    s = prop.advance(s, h, Loads{});
    const double t = k * h;
    const Eigen::Quaterniond q_ref =
        quat_from_euler321({0.2, 0.0, 0.0}) *
        Eigen::Quaterniond(Eigen::AngleAxisd(rate * t, Eigen::Vector3d::UnitY()));
    worst_q = std::max(worst_q, test::attitude_error(s.q, q_ref));
    const Kinematics kin = dyn.kinematics(s, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    ASSERT_TRUE(std::isfinite(kin.euler.psi) && std::isfinite(kin.euler.theta) &&
                std::isfinite(kin.euler.phi));
    ASSERT_TRUE(kin.v_B.allFinite() && std::isfinite(kin.aero.alpha) &&
                std::isfinite(kin.aero.beta));
    max_theta = std::max(max_theta, kin.euler.theta);
    min_theta = std::min(min_theta, kin.euler.theta);
    // The Euler angles describe the same attitude everywhere (also past 90 deg,
    // where psi and phi jump by pi).
    worst_euler = std::max(worst_euler, test::attitude_error(quat_from_euler321(kin.euler), s.q));
    ASSERT_LT(s.omega_B.norm(), 2 * rate);
  }
  expect_within("pitch loop: attitude, max error (rad)", worst_q, 1e-8);
  expect_within("pitch loop: Euler output reproduces q (rad)", worst_euler, 1e-9);
  EXPECT_GT(max_theta, pi / 2 - h * rate);
  EXPECT_LT(min_theta, -pi / 2 + h * rate);
}

TEST(Attitude, QuaternionStaysUnitOverOneLongStep) {
  // 100 s of an asymmetric tumbling body in a single doStep: the drift of |q|
  // before the renormalisation at the step end is the integrator's.
  const RigidBodyDynamics dyn(MassProperties(1.0, InertiaParameters{1.0, 2.0, 3.0, 0.1, 0.0, 0.2}),
                              9.81);
  RigidBodyPropagator prop(dyn, tight);
  State s;
  s.omega_B = {3.0, -2.0, 5.0};
  StepReport rep;
  s = prop.advance(s, 100.0, Loads{}, &rep);
  expect_within("| |q|-1 | after one 100 s step", rep.quat_norm_error, 1e-9);
  EXPECT_EQ(s.q.norm(), s.q.normalized().norm());
}

}  // namespace
}  // namespace ff::rb
