// The strip model against independent references: slender-body theory
// (CNa = 2 on the base area, centre of pressure L - V / S_base), linearised
// supersonic fin theory (4 / sqrt(M^2 - 1)), Barrowman's subsonic method,
// the strip-integral roll damping of rectangular fins; and its own
// consistency: elastic rotation = change of alpha, elastic velocity = pitch
// rate, Q of a translation mode = total normal force, the exported table.
#include "flow_test_util.hpp"

#include <flexflight/aero/coefficient_model.hpp>
#include <flexflight/aero/fin_theory.hpp>
#include <flexflight/aero/strip_model.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace ff::aero;
using ff::flow::test::condition;

namespace {

constexpr double pi = std::numbers::pi;
constexpr double R = 0.01, d = 2 * R, S = pi * R * R;

CoefficientTable drag() {
  AeroCoefficients a;
  a.CX0 = 0.3;
  a.CX2 = 2.0;
  return CoefficientTable({a});
}

ReferenceGeometry ref(double x_cg) { return {d, S, x_cg, x_cg}; }

// Cone of length Lc and radius R, then a cylinder to length L.
BodyProfile cone_cylinder(double Lc, double L) { return BodyProfile({0.0, Lc, L}, {0.0, R, R}); }

// A tangent ogive of length Ln and base radius R, n stations.
BodyProfile tangent_ogive(double Ln, int n) {
  const double rho = (R * R + Ln * Ln) / (2 * R);
  std::vector<double> x, r;
  for (int i = 0; i <= n; ++i) {
    const double xi = Ln * static_cast<double>(i) / n;
    x.push_back(xi);
    r.push_back(std::sqrt(std::max(rho * rho - (Ln - xi) * (Ln - xi), 0.0)) + R - rho);
  }
  return BodyProfile(x, r);
}

// CNa and centre of pressure (station from the nose) from two strip evaluations.
struct Linear {
  double CNa, xcp;
};
Linear linear(const StripModel& m, double mach) {
  const double a = 1e-6;
  const auto fc =
      ff::aero::FlightCondition::make(mach * 340.0 * Eigen::Vector3d(std::cos(a), 0.0, std::sin(a)),
                                      Eigen::Vector3d::Zero(), 1.2, 340.0);
  const auto L = m.loads(fc);
  const double CN = -L.F_B.z() / (fc.qbar * m.reference().area);
  return {CN / std::sin(a), m.reference().x_cg + L.M_B.y() / L.F_B.z()};
}

TEST(StripModel, ConeCylinderHasSlenderBodyNormalForceSlope) {
  // Slender-body theory: CNa = 2 per radian on the base area, whatever the
  // Mach number; the cone's load acts at 2/3 of its length.
  const double Lc = 3 * d;
  const StripModel m(cone_cylinder(Lc, 10 * d), {}, drag(), ref(0.1));
  for (double mach : {0.5, 2.0, 3.0}) {
    const Linear l = linear(m, mach);
    EXPECT_NEAR(l.CNa, 2.0, 1e-6) << mach;
    EXPECT_NEAR(l.xcp, 2.0 * Lc / 3.0, 1e-9) << mach;
  }
}

TEST(StripModel, TangentOgiveCentreOfPressureIsLengthMinusVolumeOverBase) {
  // Slender-body theory: x_cp = L - V / S_base, with the tangent ogive's
  // closed-form volume V = pi (rho^2 L - L^3 / 3 - (rho - R) rho^2 asin(L / rho)).
  const double Ln = 5 * d, rho = (R * R + Ln * Ln) / (2 * R);
  const double V =
      pi * (rho * rho * Ln - Ln * Ln * Ln / 3 - (rho - R) * rho * rho * std::asin(Ln / rho));
  const StripModel m(tangent_ogive(Ln, 400), {}, drag(), ref(0.1));
  const Linear l = linear(m, 2.5);
  EXPECT_NEAR(l.CNa, 2.0, 1e-6);
  EXPECT_NEAR(l.xcp, Ln - V / S, 1e-5 * Ln);  // 400 linear segments
}

FinSet rectangular_fins(double x_le, double chord, double span, int count) {
  FinSet f;
  f.x_le = x_le;
  f.root_chord = f.tip_chord = chord;
  f.span = span;
  f.count = count;
  return f;
}

TEST(StripModel, SupersonicFinsFollowLinearTheory) {
  // Four fins: CNa = 2 (4 / sqrt(M^2 - 1)) A_fin K / S_ref on top of the body's 2.
  const FinSet fins = rectangular_fins(0.16, 0.02, 0.02, 4);
  const StripModel m(cone_cylinder(3 * d, 0.2), {fins}, drag(), ref(0.1));
  const double K = 1 + R / (fins.span + R);
  for (double mach : {1.5, 2.0, 3.0}) {
    const double fin_slope = 2 * (4 / std::sqrt(mach * mach - 1)) * fins.area() * K / S;
    const Linear l = linear(m, mach);
    EXPECT_NEAR(l.CNa, 2.0 + fin_slope, 1e-6 * l.CNa) << mach;
    // Fin load at mid-chord, body load at 2/3 of the cone.
    EXPECT_NEAR(l.xcp, (2.0 * 2 * d + fin_slope * (0.16 + 0.01)) / (2.0 + fin_slope), 1e-9) << mach;
  }
}

TEST(StripModel, SubsonicFinsFollowBarrowman) {
  // Barrowman (1967): one fin (CNa)_1 = 2 pi A (A_fin / S_ref) / (2 + sqrt(4 + (beta A / cos
  // G)^2)), A = 2 s^2 / A_fin, four fins (CNa)_4 = 2 K (CNa)_1, K = 1 + R / (s + R); fin cp at X_le
  // + X_t (Cr + 2 Ct) / (3 (Cr + Ct)) + ((Cr + Ct) - Cr Ct / (Cr + Ct)) / 6; nose cone 2 at 2/3 L.
  FinSet f;
  f.x_le = 0.15, f.root_chord = 0.04, f.tip_chord = 0.02, f.span = 0.03, f.sweep = pi / 6,
  f.count = 4;
  const StripSettings fine{200, 400};
  const double Lc = 3 * d, mach = 0.3, beta = std::sqrt(1 - mach * mach);
  const StripModel m(cone_cylinder(Lc, 0.19), {f}, drag(), ref(0.1), fine);
  const double Afin = 0.5 * (f.root_chord + f.tip_chord) * f.span, A = 2 * f.span * f.span / Afin;
  const double Xt = f.span * std::tan(f.sweep);
  const double cos_mid = std::cos(std::atan((Xt + 0.5 * (f.tip_chord - f.root_chord)) / f.span));
  const double one = 2 * pi * A * (Afin / S) / (2 + std::sqrt(4 + std::pow(beta * A / cos_mid, 2)));
  const double fins = 2 * (1 + R / (f.span + R)) * one;
  const double Cr = f.root_chord, Ct = f.tip_chord;
  const double x_fin =
      f.x_le + Xt * (Cr + 2 * Ct) / (3 * (Cr + Ct)) + ((Cr + Ct) - Cr * Ct / (Cr + Ct)) / 6;
  const Linear l = linear(m, mach);
  EXPECT_NEAR(l.CNa, 2 + fins, 1e-6 * l.CNa);
  EXPECT_NEAR(l.xcp, (2 * (2 * Lc / 3) + fins * x_fin) / (2 + fins), 1e-6);
}

TEST(StripModel, RollDampingAndDrivingOfRectangularFins) {
  // Strip integrals for N fins of chord c from r0 to r0 + s, slope a = K 4 / beta:
  //   Clp = -N a c ((r0 + s)^3 - r0^3) / 3 / (S d^2),   Cld = N a c s (r0 + s / 2) / (S d).
  const FinSet fins = rectangular_fins(0.16, 0.02, 0.02, 4);
  const StripModel m(cone_cylinder(3 * d, 0.2), {fins}, drag(), ref(0.1), {200, 200});
  const double mach = 2.0, a = (1 + R / (fins.span + R)) * 4 / std::sqrt(mach * mach - 1);
  const double r1 = R + fins.span;
  const auto row = m.coefficient_table({mach}).at(mach);
  EXPECT_NEAR(row.Clp, -4 * a * 0.02 * (r1 * r1 * r1 - R * R * R) / 3 / (S * d * d),
              1e-5 * std::abs(row.Clp));
  EXPECT_NEAR(row.Cld, 4 * a * 0.02 * fins.span * (R + fins.span / 2) / (S * d), 1e-6 * row.Cld);
}

StripModel finned_body() {
  FinSet f;
  f.x_le = 0.15, f.root_chord = 0.04, f.tip_chord = 0.02, f.span = 0.03, f.sweep = 0.5, f.count = 4;
  f.roll0 = 0.3;
  return StripModel(cone_cylinder(3 * d, 0.19), {f}, drag(), ref(0.1));
}

void expect_same(const AeroLoads& a, const AeroLoads& b, double rel) {
  const double F = std::max(a.F_B.tail<2>().norm(), 1e-30), M = std::max(a.M_B.norm(), 1e-30);
  EXPECT_LT((a.F_B.tail<2>() - b.F_B.tail<2>()).norm(), rel * F);
  EXPECT_LT((a.M_B - b.M_B).norm(), rel * M);
}

TEST(StripModel, ElasticRotationActsAsTheSameChangeOfIncidence) {
  // Rotating every section nose-up by delta (theta_y) gives the loads of alpha = delta;
  // nose-left (theta_z = -delta) those of beta = delta.
  const StripModel m = finned_body();
  const double delta = 1e-4;
  const std::size_t n = m.strips().size();
  StripElastic pitch{std::vector<Eigen::Vector2d>(n, {delta, 0.0}), {}};
  StripElastic yaw{std::vector<Eigen::Vector2d>(n, {0.0, -delta}), {}};
  for (double mach : {0.6, 2.5}) {
    const auto rigid = condition(mach * 340.294, 0.0);
    expect_same(m.loads(rigid, &pitch), m.loads(condition(mach * 340.294, delta)), 1e-7);
    expect_same(m.loads(rigid, &yaw), m.loads(condition(mach * 340.294, 0.0, delta)), 1e-7);
  }
}

TEST(StripModel, ElasticVelocityOfARigidPitchEqualsThePitchRate) {
  // Section velocities of a pitch about the centroid: z_dot = -q x_B (x_B = x_cg - station).
  const StripModel m = finned_body();
  const double q = 20.0;
  StripElastic e;
  for (const Strip& s : m.strips()) e.velocity.emplace_back(0.0, -q * s.position.x());
  const auto moving = condition(800.0, 0.01, 0.0, {0.0, q, 0.0});
  const auto still = condition(800.0, 0.01);
  // Fin strips' chordwise point moves with Mach; use the supersonic one where positions match.
  expect_same(m.loads(still, &e), m.loads(moving), 1e-12);
}

TEST(StripModel, GeneralisedForceOfRigidModesIsTheTotalLoad) {
  const StripModel m = finned_body();
  const auto L = m.loads(condition(900.0, 0.02, -0.01, {300.0, 2.0, -1.0}));
  const std::size_t n = m.strips().size();
  std::vector<Eigen::Vector3d> heave(n, Eigen::Vector3d::UnitZ()),
      sway(n, Eigen::Vector3d::UnitY());
  EXPECT_NEAR(generalised_force(L, heave), L.F_B.z(), 1e-12 * L.F_B.norm());
  EXPECT_NEAR(generalised_force(L, sway), L.F_B.y(), 1e-12 * L.F_B.norm());
  // A pitch mode (translation -x_B e_z) gives the pitching moment (normal strip forces only).
  std::vector<Eigen::Vector3d> pitch;
  for (const Strip& s : m.strips()) pitch.emplace_back(0.0, 0.0, -s.position.x());
  EXPECT_NEAR(generalised_force(L, pitch), L.M_B.y(), 1e-12 * L.M_B.norm());
  EXPECT_THROW(generalised_force(L, std::vector<Eigen::Vector3d>(3)), std::invalid_argument);
}

TEST(StripModel, ExportedTableReproducesTheStripLoads) {
  // The coefficient model fed with the strip model's table gives the strip
  // loads at small incidence, and its pitching and rolling moments from rates
  // (the table has no normal force due to pitch rate, CNq, so forces from
  // rates are not compared).
  const StripModel m = finned_body();
  const std::vector<double> machs{0.5, 1.5, 2.5, 3.5};
  const CoefficientModel c(m.coefficient_table(machs), m.reference());
  for (double mach : machs) {
    SCOPED_TRACE(mach);
    const auto fc = condition(mach * 340.294, 0.002, 0.001);
    expect_same(c.loads(fc), m.loads(fc), 1e-5);
    EXPECT_NEAR(c.loads(fc).F_B.x(), m.loads(fc).F_B.x(), 1e-12 * std::abs(m.loads(fc).F_B.x()));
    const auto rates = condition(mach * 340.294, 0.0, 0.0, {50.0, 3.0, -2.0});
    EXPECT_LT((c.loads(rates).M_B - m.loads(rates).M_B).norm(), 1e-5 * m.loads(rates).M_B.norm());
  }
}

TEST(StripModel, RefusesBadInput) {
  const StripModel m = finned_body();
  StripElastic wrong{std::vector<Eigen::Vector2d>(3), {}};
  EXPECT_THROW(m.loads(condition(800, 0.01), &wrong), std::invalid_argument);
  FinSet bad = rectangular_fins(0.1, 0.02, -0.01, 4);
  EXPECT_THROW(StripModel(cone_cylinder(0.06, 0.2), {bad}, drag(), ref(0.1)),
               std::invalid_argument);
  EXPECT_THROW(BodyProfile({0.0, 0.1, 0.05}, {0.0, R, R}), std::invalid_argument);
}

}  // namespace
