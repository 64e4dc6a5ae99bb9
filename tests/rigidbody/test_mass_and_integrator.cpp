// Parameter checks and the integrators (Odeint and ARKODE Dormand–Prince,
// CVODE Adams and BDF) on problems with known solutions.
#include <flexflight/rigidbody/cvode_integrator.hpp>
#include <flexflight/rigidbody/dopri_integrator.hpp>
#include <flexflight/rigidbody/erk_integrator.hpp>
#include <flexflight/rigidbody/mass_properties.hpp>
#include <flexflight/rigidbody/propagator.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

namespace ff::rb {
namespace {

std::string message_of(auto&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no std::invalid_argument)";
}

TEST(MassProperties, RefusesBadMassNamingIt) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const double m : {0.0, -1.0, nan}) {
    EXPECT_NE(message_of([&] { MassProperties(m, InertiaParameters{}); }).find("mass"),
              std::string::npos);
  }
}

TEST(MassProperties, RefusesInertiaThatIsNotPositiveDefinite) {
  InertiaParameters p;
  p.Ixy = 2.0;  // eigenvalues 1 - 2 < 0
  EXPECT_NE(message_of([&] { MassProperties(1.0, p); }).find("not positive definite"),
            std::string::npos);
  InertiaParameters neg;
  neg.Izz = -1.0;
  EXPECT_NE(message_of([&] { MassProperties(1.0, neg); }).find("inertia"), std::string::npos);
  InertiaParameters nan;
  nan.Ixz = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message_of([&] { MassProperties(1.0, nan); }).find("inertia"), std::string::npos);
}

TEST(MassProperties, ProductsOfInertiaEnterWithMinusSign) {
  InertiaParameters p{2.0, 3.0, 4.0, 0.1, 0.2, 0.3};
  const MassProperties mp(5.0, p);
  EXPECT_EQ(mp.inertia()(0, 1), -0.1);
  EXPECT_EQ(mp.inertia()(0, 2), -0.2);
  EXPECT_EQ(mp.inertia()(1, 2), -0.3);
  EXPECT_LT((mp.inertia() * mp.inertia_inverse() - Eigen::Matrix3d::Identity()).norm(), 1e-14);
}

TEST(IntegratorSettings, RefusesBadTolerancesNamingThem) {
  IntegratorSettings s;
  s.rtol = 0.0;
  EXPECT_NE(message_of([&] { s.validate(); }).find("rtol"), std::string::npos);
  s = {};
  s.atol = -1.0;
  EXPECT_NE(message_of([&] { s.validate(); }).find("atol"), std::string::npos);
  s = {};
  s.max_steps = 0;
  EXPECT_NE(message_of([&] { s.validate(); }).find("max_steps"), std::string::npos);
}

// y'' = -y as a first-order system: y = cos t, y' = -sin t.
class Oscillator final : public OdeSystem {
 public:
  void rhs(double, std::span<const double> y, std::span<double> ydot) override {
    ydot[0] = y[1];
    ydot[1] = -y[0];
    ++calls;
  }
  long calls = 0;
};

class Throwing final : public OdeSystem {
 public:
  void rhs(double t, std::span<const double>, std::span<double> ydot) override {
    ++calls;
    if (t > 0.5) throw std::invalid_argument("thrown from the right-hand side");
    ydot[0] = 1.0;
  }
  long calls = 0;
};

class IntegratorMethods : public testing::TestWithParam<Method> {};

TEST_P(IntegratorMethods, HarmonicOscillatorMeetsTolerance) {
  IntegratorSettings s;
  s.method = GetParam();
  // BDF (order <= 5) needs a tighter tolerance than Adams (order <= 12) or the
  // Dormand–Prince Runge–Kutta for the same global error over 1.6 periods.
  s.rtol = GetParam() == Method::Bdf ? 1e-12 : 1e-10;
  s.atol = s.rtol * 1e-2;
  const auto made = make_integrator(2, s);
  OdeIntegrator& integrator = *made;
  Oscillator osc;
  std::array<double, 2> y{1.0, 0.0};
  const IntegrationStats stats = integrator.integrate(osc, 0.0, 10.0, y);
  EXPECT_NEAR(y[0], std::cos(10.0), 1e-8);
  EXPECT_NEAR(y[1], -std::sin(10.0), 1e-8);
  EXPECT_GT(stats.steps, 10);
  EXPECT_EQ(stats.rhs_evaluations, osc.calls);
  // Restarting from the same data gives the same bits.
  std::array<double, 2> again{1.0, 0.0};
  integrator.integrate(osc, 0.0, 10.0, again);
  EXPECT_EQ(y, again);
}

TEST_P(IntegratorMethods, RethrowsTheRightHandSidesException) {
  IntegratorSettings s;
  s.method = GetParam();
  const auto made = make_integrator(1, s);
  OdeIntegrator& integrator = *made;
  Throwing sys;
  std::array<double, 1> y{0.0};
  EXPECT_THROW(integrator.integrate(sys, 0.0, 1.0, y), std::invalid_argument);
  EXPECT_LT(sys.calls, 1000);  // the failure stops CVODE instead of being retried
  // Still usable afterwards.
  EXPECT_NO_THROW(integrator.integrate(sys, 0.0, 0.25, y));
  EXPECT_NEAR(y[0], 0.25, 1e-12);
}

TEST_P(IntegratorMethods, TooFewStepsIsAnErrorWithTheSolversMessage) {
  IntegratorSettings s;
  s.method = GetParam();
  s.max_steps = 5;
  const auto made = make_integrator(2, s);
  Oscillator osc;
  std::array<double, 2> y{1.0, 0.0};
  try {
    made->integrate(osc, 0.0, 100.0, y);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    const char* flag = GetParam() == Method::Erk      ? "ARK_TOO_MUCH_WORK"
                       : GetParam() == Method::Dopri5 ? "too much work"
                                                      : "CV_TOO_MUCH_WORK";
    EXPECT_NE(std::string(e.what()).find(flag), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(All, IntegratorMethods,
                         testing::Values(Method::Dopri5, Method::Erk, Method::Adams, Method::Bdf),
                         [](const auto& p) { return std::string(method_name(p.param)); });

class OneStep : public testing::TestWithParam<Method> {};

TEST_P(OneStep, SplitSpansGiveTheSameSolutionAsOneLongIntegration) {
  // 1000 calls over 10 s, each starting with the step the last one proposed:
  // the same accuracy as one call (a one-step method loses nothing at a
  // restart), and at most one internal step more per call (the cut last step).
  IntegratorSettings s;
  s.method = GetParam();
  s.rtol = 1e-12;
  s.atol = 1e-14;
  const auto one_made = make_integrator(2, s), split_made = make_integrator(2, s);
  OdeIntegrator &one = *one_made, &split = *split_made;
  Oscillator a, b;
  std::array<double, 2> ya{1.0, 0.0}, yb{1.0, 0.0};
  const IntegrationStats whole = one.integrate(a, 0.0, 10.0, ya);
  double next = 0.0;
  long steps = 0;
  for (int k = 0; k < 1000; ++k) {
    const IntegrationStats st = split.integrate(b, 0.01 * k, 0.01 * (k + 1), yb, next);
    next = st.next_step;
    steps += st.steps;
    EXPECT_GT(next, 0.0);
  }
  EXPECT_NEAR(ya[0], std::cos(10.0), 1e-9);
  EXPECT_NEAR(yb[0], std::cos(10.0), 1e-9);
  EXPECT_NEAR(yb[1], -std::sin(10.0), 1e-9);
  std::printf("[measured] %s oscillator 10 s: %ld internal steps in one call, %ld in 1000 calls\n",
              method_name(GetParam()), whole.steps, steps);
  EXPECT_LE(steps, whole.steps + 1000);
}

TEST_P(OneStep, SameArgumentsSameBits) {
  IntegratorSettings s;
  s.method = GetParam();
  const auto made = make_integrator(2, s);
  OdeIntegrator& erk = *made;
  Oscillator osc;
  std::array<double, 2> y1{1.0, 0.0}, y2{1.0, 0.0}, y3{1.0, 0.0};
  const double next = erk.integrate(osc, 0.0, 0.3, y1, 0.05).next_step;
  erk.integrate(osc, 0.0, 2.0, y3);  // something else in between
  EXPECT_EQ(erk.integrate(osc, 0.0, 0.3, y2, 0.05).next_step, next);
  EXPECT_EQ(y1, y2);
}

INSTANTIATE_TEST_SUITE_P(DopriAndErk, OneStep, testing::Values(Method::Dopri5, Method::Erk),
                         [](const auto& p) { return std::string(method_name(p.param)); });

TEST(Integrators, RefuseTheOthersMethod) {
  IntegratorSettings s;
  s.method = Method::Erk;
  EXPECT_THROW(CvodeIntegrator(2, s), std::invalid_argument);
  s.method = Method::Adams;
  EXPECT_THROW(ErkIntegrator(2, s), std::invalid_argument);
  EXPECT_THROW(DopriIntegrator(2, s), std::invalid_argument);
}

TEST(Integrator, RefusesAnEmptyOrBackwardStep) {
  for (Method m : {Method::Dopri5, Method::Erk, Method::Adams}) {
    IntegratorSettings s;
    s.method = m;
    const auto integrator = make_integrator(2, s);
    Oscillator osc;
    std::array<double, 2> y{1.0, 0.0};
    EXPECT_THROW(integrator->integrate(osc, 1.0, 1.0, y), std::invalid_argument);
    EXPECT_THROW(integrator->integrate(osc, 1.0, 0.5, y), std::invalid_argument);
  }
}

TEST(Propagator, RefusesNonFiniteInputsNamingThem) {
  RigidBodyPropagator prop(RigidBodyDynamics(MassProperties(1.0, InertiaParameters{}), 9.81), {});
  Loads loads;
  loads.M_B[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message_of([&] { prop.advance(State{}, 0.1, loads); }).find("M_B[2]"),
            std::string::npos);
  loads = {};
  loads.F_B_dot[0] = std::numeric_limits<double>::infinity();
  EXPECT_NE(message_of([&] { prop.advance(State{}, 0.1, loads); }).find("der(F_B)[1]"),
            std::string::npos);
  EXPECT_NE(message_of([&] { prop.advance(State{}, 0.0, Loads{}); }).find("step size"),
            std::string::npos);
}

}  // namespace
}  // namespace ff::rb
