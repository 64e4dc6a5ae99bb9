// The exact discrete modal oscillator against closed forms: step, ramp,
// harmonic (second-order convergence of its piecewise-linear input), the
// critically and over-damped cases, step-size independence.
#include "references.hpp"

#include <flexflight/modal/modal_oscillator.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

using ff::modal::ModalOscillator;
using ff::modal::ModalState;
using ff::modal::test::Oscillator;

TEST(ModalOscillator, StepResponseIsExactAtEveryStep) {
  const double w = 2 * std::numbers::pi * 33.0, zeta = 0.02, M = 1.7, F = 5.0;
  const ModalOscillator osc(w, zeta, M);
  const Oscillator ref{w, zeta, M};
  ModalState s;
  const double h = 1.3e-3;
  double worst = 0.0;
  for (int i = 1; i <= 2000; ++i) {
    s = osc.step(s, F, 0.0, h);
    worst = std::max(worst, std::abs(s.q - ref.step(F, i * h)) / osc.static_response(F));
  }
  std::printf(
      "[measured] modal step response, 2000 steps: max error %.2e of the static deflection "
      "(tolerance 1e-11)\n",
      worst);
  EXPECT_LT(worst, 1e-11);
}

TEST(ModalOscillator, LinearInputIsIntegratedExactlyWhateverTheSteps) {
  const ModalOscillator osc(150.0, 0.05, 1.0);
  const double Q0 = 2.0, Q1 = -30.0, T = 0.37;
  const ModalState one = osc.step({0.01, -0.2}, Q0, Q1, T);
  ModalState many{0.01, -0.2};
  const int n = 1000;
  for (int i = 0; i < n; ++i) many = osc.step(many, Q0 + Q1 * i * (T / n), Q1, T / n);
  EXPECT_NEAR(many.q, one.q, 1e-13);
  EXPECT_NEAR(many.qdot, one.qdot, 1e-11);
  // The ramp's steady solution q = (Q − 2ζω Q1/ω²... ) is reached with q̇ = Q1/K.
  const ModalState late = osc.step({0.0, 0.0}, Q0, Q1, 5.0);
  EXPECT_NEAR(late.qdot, Q1 / osc.stiffness(), 1e-12);
}

TEST(ModalOscillator, HarmonicResponseConvergesAtSecondOrder) {
  const double w = 2 * std::numbers::pi * 20.0, zeta = 0.03, F = 1.0, Omega = 0.8 * w;
  const ModalOscillator osc(w, zeta, 1.0);
  const Oscillator ref{w, zeta, 1.0};
  const double T = 0.5;
  auto run = [&](int n) {
    const double h = T / n;
    ModalState s;
    double worst = 0.0;
    for (int i = 0; i < n; ++i) {
      const double Qa = F * std::sin(Omega * i * h), Qb = F * std::sin(Omega * (i + 1) * h);
      s = osc.step(s, Qa, (Qb - Qa) / h, h);  // piecewise-linear input
      worst = std::max(worst, std::abs(s.q - ref.harmonic(F, Omega, (i + 1) * h)));
    }
    return worst;
  };
  const double amplitude = F / (w * w) / (2 * zeta);  // bound near resonance
  const double e1 = run(500), e2 = run(1000);
  std::printf(
      "[measured] modal harmonic response: error %.2e (500 steps), %.2e (1000), order %.2f, "
      "of amplitude bound %.2e\n",
      e1, e2, std::log2(e1 / e2), amplitude);
  EXPECT_NEAR(std::log2(e1 / e2), 2.0, 0.15);
  EXPECT_LT(e2, 1e-4 * amplitude);
}

TEST(ModalOscillator, CriticallyAndOverDampedStepResponses) {
  const double w = 40.0, F = 3.0;
  const double t = 0.13;
  {
    const ModalOscillator osc(w, 1.0, 1.0);
    const double ref = F / (w * w) * (1 - std::exp(-w * t) * (1 + w * t));
    EXPECT_NEAR(osc.step({}, F, 0.0, t).q, ref, 1e-15);
  }
  {
    const double zeta = 2.5, s = zeta * w, mu = w * std::sqrt(zeta * zeta - 1);
    const ModalOscillator osc(w, zeta, 1.0);
    const double ref =
        F / (w * w) * (1 - std::exp(-s * t) * (std::cosh(mu * t) + s / mu * std::sinh(mu * t)));
    EXPECT_NEAR(osc.step({}, F, 0.0, t).q, ref, 1e-15);
  }
  // Next to ζ = 1 the formula stays continuous.
  const ModalOscillator below(w, 1 - 1e-12, 1.0), above(w, 1 + 1e-12, 1.0), at(w, 1.0, 1.0);
  EXPECT_NEAR(below.step({}, F, 0, t).q, at.step({}, F, 0, t).q, 1e-12);
  EXPECT_NEAR(above.step({}, F, 0, t).q, at.step({}, F, 0, t).q, 1e-12);
  EXPECT_THROW(ModalOscillator(0.0, 0.1, 1.0), std::invalid_argument);
  EXPECT_THROW(ModalOscillator(1.0, -0.1, 1.0), std::invalid_argument);
  EXPECT_THROW(ModalOscillator(1.0, 0.1, 0.0), std::invalid_argument);
}

// Strongly over-damped (mu h = 8e5, far beyond cosh's overflow at ~710): the
// free decay against the two-exponential closed form in long double,
// e(t) = A exp(l1 t) + B exp(l2 t), l1,2 = -sigma +- mu. Before the fix the
// step formed cosh(mu h) * exp(-sigma h) = inf * 0 = NaN.
TEST(ModalOscillator, StronglyOverDampedModeStaysFiniteAndExact) {
  const long double w = 1.0L, zeta = 1000.0L, h = 800.0L, q0 = 0.3L, qdot0 = -0.002L;
  const ModalOscillator osc(static_cast<double>(w), static_cast<double>(zeta), 2.0);
  const ModalState s = osc.step({static_cast<double>(q0), static_cast<double>(qdot0)}, 0.0, 0.0,
                                static_cast<double>(h));
  const long double mu = w * std::sqrt(zeta * zeta - 1.0L);
  const long double l1 = -zeta * w + mu, l2 = -zeta * w - mu;
  const long double A = (qdot0 - l2 * q0) / (l1 - l2), B = (l1 * q0 - qdot0) / (l1 - l2);
  const long double q_ref = A * std::exp(l1 * h) + B * std::exp(l2 * h);
  const long double qdot_ref = A * l1 * std::exp(l1 * h) + B * l2 * std::exp(l2 * h);
  ASSERT_TRUE(std::isfinite(s.q) && std::isfinite(s.qdot)) << s.q << " " << s.qdot;
  std::printf("[measured] over-damped mode, mu h = 8e5: q %.12e (reference %.12Le)\n", s.q, q_ref);
  EXPECT_NEAR(s.q, static_cast<double>(q_ref), 1e-9 * std::abs(static_cast<double>(q_ref)));
  EXPECT_NEAR(s.qdot, static_cast<double>(qdot_ref),
              1e-9 * std::abs(static_cast<double>(qdot_ref)));
  // And with a force and an enormous damping ratio (zeta^2 would overflow).
  const ModalOscillator stiff(3.0, 1e200, 1.0);
  const ModalState t = stiff.step({1.0, 1.0}, 5.0, 1.0, 0.5);
  EXPECT_TRUE(std::isfinite(t.q) && std::isfinite(t.qdot)) << t.q << " " << t.qdot;
}
