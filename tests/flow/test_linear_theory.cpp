// The 6-DOF (fmu_rigidbody's equations) with the coefficient model against
// projectile linear theory (McCoy, Modern Exterior Ballistics, ch. 10): at
// small yaw the complex yaw xi(s) = K1 exp((l1 + i f1) s) + K2 exp((l2 + i f2) s)
// with, per metre of arc length s,
//   f1,2 = (P +- sqrt(P^2 - 4 M)) / 2,   l1,2 = -(H -+ P (2T - H) / sqrt(P^2 - 4 M)) / 2
//   P = Ix p / (Iy V),   M = rho S d Cma / (2 Iy),
//   H = rho S / (2 m) (CNa - 2 CX0 - (m d^2 / Iy) Cmq),
//   T = rho S / (2 m) (CNa - CX0 + (m d^2 / Ix) Cmpa)
// in the sign conventions of our coefficient model (CL_alpha = CNa - CX0,
// CD = CX0; derived from the model's force laws in the non-rolling frame,
// xi = (v + i w) / V there). The run holds the spin ratio p d / V constant by
// choosing Clp = -CX0 Ix / (m d^2), so the theory's coefficients are constant
// along s; gravity is off and the density constant, as the theory assumes.
// The tests fit the run's xi(s) with two complex exponentials (Prony).
#include "flow_test_util.hpp"

#include <flexflight/aero/coefficient_model.hpp>
#include <flexflight/rigidbody/dynamics.hpp>

#include <Eigen/Dense>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <numbers>

using namespace ff;
using Complex = std::complex<double>;

namespace {

// The ARL finned projectile's mass properties and caliber (examples/arl_finner).
constexpr double mass = 4.84e-2, Ixx = 7.40e-7, Iyy = 4.84e-5, d = 0.010641;
constexpr double S = 0.25 * std::numbers::pi * d * d, rho = 1.225, sound = 340.294;

struct Case {
  double CX0 = 0.33, CNa = 6.8, Cma = -8.7, Cmq = -110.0, CNpa = 0.0, Cmpa = 0.0;
  double p0 = 2500.0, V0 = 3.0 * sound;
};

aero::CoefficientModel model(const Case& c) {
  aero::AeroCoefficients k;
  k.CX0 = c.CX0, k.CNa = c.CNa, k.Cma = c.Cma, k.Cmq = c.Cmq, k.CNpa = c.CNpa, k.Cmpa = c.Cmpa;
  k.Clp = -c.CX0 * Ixx / (mass * d * d);  // keeps p d / V constant
  return aero::CoefficientModel(aero::CoefficientTable({k}), {d, S, 0.09, 0.09});
}

struct Modes {
  std::array<Complex, 2> root;  // l + i f per metre, fast (larger f) first
};

Modes mccoy(const Case& c) {
  const double rs = rho * S / (2 * mass);
  const double P = Ixx * c.p0 / (Iyy * c.V0);
  const double M = rho * S * d * c.Cma / (2 * Iyy);
  const double H = rs * (c.CNa - 2 * c.CX0 - mass * d * d / Iyy * c.Cmq);
  const double T = rs * (c.CNa - c.CX0 + mass * d * d / Ixx * c.Cmpa);
  const double D = std::sqrt(P * P - 4 * M);
  return {{Complex(-(H - P * (2 * T - H) / D) / 2, (P + D) / 2),
           Complex(-(H + P * (2 * T - H) / D) / 2, (P - D) / 2)}};
}

// Runs the 6-DOF in arc length with RK4 and returns xi at every `every`-th step.
std::vector<Complex> fly(const Case& c, double ds, int steps, int every, double* spin_ratio_drift) {
  const rb::RigidBodyDynamics dyn(rb::MassProperties(mass, rb::InertiaParameters{Ixx, Iyy, Iyy}),
                                  0.0);
  const aero::CoefficientModel aero = model(c);
  using Y = std::array<double, rb::State::size>;
  auto rhs = [&](const Y& y, Y& dy) {
    const rb::State s = rb::State::unpack(y);
    const Eigen::Vector3d v_B = rb::body_to_inertial(s.q).transpose() * s.v_I;
    const auto loads = aero.loads(aero::FlightCondition::make(v_B, s.omega_B, rho, sound));
    dyn.derivative(y, loads.F_B, loads.M_B, dy);
    const double V = s.v_I.norm();
    for (double& v : dy) v /= V;
  };
  rb::State s0;
  s0.v_I = c.V0 * Eigen::Vector3d(std::cos(0.003), 0.0, -std::sin(0.003));
  s0.omega_B = {c.p0, 4.0, -2.0};
  Y y{}, k1{}, k2{}, k3{}, k4{}, t{};
  s0.pack(y);
  std::vector<Complex> xi;
  auto record = [&]() {
    const rb::State s = rb::State::unpack(y);
    const Eigen::Vector3d e = rb::body_to_inertial(s.q).col(0), v = s.v_I.normalized();
    xi.emplace_back(v.y() - e.y(), v.z() - e.z());
  };
  record();
  for (int n = 1; n <= steps; ++n) {
    rhs(y, k1);
    for (std::size_t i = 0; i < y.size(); ++i) t[i] = y[i] + 0.5 * ds * k1[i];
    rhs(t, k2);
    for (std::size_t i = 0; i < y.size(); ++i) t[i] = y[i] + 0.5 * ds * k2[i];
    rhs(t, k3);
    for (std::size_t i = 0; i < y.size(); ++i) t[i] = y[i] + ds * k3[i];
    rhs(t, k4);
    for (std::size_t i = 0; i < y.size(); ++i)
      y[i] += ds / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    if (n % every == 0) record();
  }
  const rb::State s = rb::State::unpack(y);
  *spin_ratio_drift = (s.omega_B.x() / s.v_I.norm()) / (c.p0 / c.V0) - 1.0;
  return xi;
}

// Prony: xi[n+2] + a1 xi[n+1] + a0 xi[n] = 0 by least squares; roots -> l + i f.
Modes prony(const std::vector<Complex>& xi, double h) {
  const auto n = static_cast<Eigen::Index>(xi.size()) - 2;
  Eigen::MatrixXcd A(n, 2);
  Eigen::VectorXcd b(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(k);
    A(k, 0) = xi[i + 1];
    A(k, 1) = xi[i];
    b(k) = -xi[i + 2];
  }
  const Eigen::VectorXcd a = A.colPivHouseholderQr().solve(b);
  const Complex disc = std::sqrt(a(0) * a(0) - 4.0 * a(1));
  std::array<Complex, 2> r{std::log((-a(0) + disc) / 2.0) / h, std::log((-a(0) - disc) / 2.0) / h};
  if (r[0].imag() < r[1].imag()) std::swap(r[0], r[1]);
  return {r};
}

void expect_linear_theory(const Case& c) {
  const double ds = 2e-3, h = 0.1;  // RK4 step and sampling, metres
  double drift = 0.0;
  const auto xi = fly(c, ds, 60000, static_cast<int>(std::lround(h / ds)), &drift);  // 120 m
  EXPECT_LT(std::abs(drift), 1e-3) << "p d / V must stay constant";
  double max_yaw = 0.0;
  for (const Complex& x : xi) max_yaw = std::max(max_yaw, std::abs(x));
  EXPECT_LT(max_yaw, 0.02) << "small yaw";
  const Modes fit = prony(xi, h), ref = mccoy(c);
  const double V = c.V0;
  for (int k = 0; k < 2; ++k) {
    const auto i = static_cast<std::size_t>(k);
    SCOPED_TRACE(k == 0 ? "fast mode" : "slow mode");
    // Measured figures for the report: per metre and (at V0) per second.
    std::printf(
        "  %s: f = %+.6f rad/m (theory %+.6f, %+.3f%%), %.2f rad/s at V0;"
        " l = %+.6f 1/m (theory %+.6f, %+.2f%%)\n",
        k == 0 ? "fast" : "slow", fit.root[i].imag(), ref.root[i].imag(),
        100 * (fit.root[i].imag() / ref.root[i].imag() - 1), fit.root[i].imag() * V,
        fit.root[i].real(), ref.root[i].real(),
        100 * (fit.root[i].real() / ref.root[i].real() - 1));
    EXPECT_NEAR(fit.root[i].imag() / ref.root[i].imag(), 1.0, 0.01);  // frequencies: 1%
    EXPECT_NEAR(fit.root[i].real() / ref.root[i].real(), 1.0, 0.05);  // damping rates: 5%
  }
}

TEST(LinearTheory, FinStabilisedSpinningProjectile) {
  Case c;  // ARL-like: statically stable, spinning at 2500 rad/s
  expect_linear_theory(c);
}

TEST(LinearTheory, WithMagnusMomentAndFasterSpin) {
  // Magnus moment separates the damping of the two modes through T.
  Case c;
  c.p0 = 6000.0;
  c.Cmpa = 0.5;
  c.CNpa = 0.1;
  expect_linear_theory(c);
}

TEST(LinearTheory, PronyRecoversTwoKnownExponentials) {
  // The fit itself, on a synthetic signal.
  const std::array<Complex, 2> r{Complex(-0.01, 0.35), Complex(-0.02, -0.31)};
  std::vector<Complex> xi;
  for (int n = 0; n < 1000; ++n)
    xi.push_back(0.003 * std::exp(r[0] * (0.1 * n)) +
                 Complex(0.001, 0.002) * std::exp(r[1] * (0.1 * n)));
  const Modes m = prony(xi, 0.1);
  EXPECT_NEAR(std::abs(m.root[0] - r[0]), 0.0, 1e-9);
  EXPECT_NEAR(std::abs(m.root[1] - r[1]), 0.0, 1e-9);
}

}  // namespace
