// The coefficient model against its defining formulas (aeroballistic
// formulation), reference-point transfer, roll-angle invariance and the CSV
// reader's errors; its yaw-squared terms (CN2, Cm2) against the strip model's
// viscous crossflow and Allen & Perkins' closed form for a cone-cylinder.
#include "flow_test_util.hpp"

#include <flexflight/aero/coefficient_model.hpp>
#include <flexflight/aero/csv_table.hpp>
#include <flexflight/aero/strip_model.hpp>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace ff::aero;
using ff::flow::test::condition;
using ff::flow::test::write_file;

namespace {

constexpr double d = 0.02, S = 0.25 * std::numbers::pi * d * d;

CoefficientTable two_rows() {
  AeroCoefficients a, b;
  a.mach = 1.0;
  a.CX0 = 0.4, a.CX2 = 2.0, a.CNa = 5.0, a.Cma = -10.0, a.Cmq = -100.0, a.Clp = -0.1;
  a.Cld = 2.0, a.CNpa = 0.3, a.Cmpa = 0.05;
  b = a;
  b.mach = 3.0;
  b.CX0 = 0.2, b.CNa = 3.0, b.Cma = -6.0;
  return CoefficientTable({a, b});
}

ReferenceGeometry ref(double x_cg, double x_ref) { return {d, S, x_cg, x_ref}; }

TEST(CoefficientTable, InterpolatesLinearlyAndHoldsTheEnds) {
  const CoefficientTable t = two_rows();
  EXPECT_DOUBLE_EQ(t.at(2.0).CNa, 4.0);
  EXPECT_DOUBLE_EQ(t.at(1.5).CX0, 0.35);
  EXPECT_DOUBLE_EQ(t.at(0.2).Cma, -10.0);
  EXPECT_DOUBLE_EQ(t.at(9.0).Cma, -6.0);
}

TEST(CoefficientModel, PitchPlaneLoadsFollowTheDefinitions) {
  const CoefficientModel m(two_rows(), ref(0.1, 0.1));
  const double alpha = 0.05, V = 2.0 * 340.294;
  const auto fc = condition(V, alpha);
  const auto c = m.coefficients(2.0);
  const auto L = m.loads(fc);
  const double qs = fc.qbar * S;
  EXPECT_NEAR(L.F_B.x(), -qs * (c.CX0 + c.CX2 * std::sin(alpha) * std::sin(alpha)), 1e-9 * qs);
  EXPECT_NEAR(L.F_B.y(), 0.0, 1e-12 * qs);
  EXPECT_NEAR(L.F_B.z(), -qs * c.CNa * std::sin(alpha), 1e-9 * qs);
  EXPECT_NEAR(L.M_B.y(), qs * d * c.Cma * std::sin(alpha), 1e-9 * qs * d);  // restoring (< 0)
  EXPECT_LT(L.M_B.y(), 0.0);
}

TEST(CoefficientModel, SideslipGivesTheYawPlaneMirror) {
  const CoefficientModel m(two_rows(), ref(0.1, 0.1));
  const double beta = 0.03;
  const auto fc = condition(700.0, 0.0, beta);
  const auto L = m.loads(fc);
  const auto c = m.coefficients(fc.mach);
  const double qs = fc.qbar * S;
  EXPECT_NEAR(L.F_B.y(), -qs * c.CNa * std::sin(beta), 1e-9 * qs);
  EXPECT_NEAR(L.M_B.z(), -qs * d * c.Cma * std::sin(beta), 1e-9 * qs * d);  // weathercock: > 0
  EXPECT_GT(L.M_B.z(), 0.0);
}

TEST(CoefficientModel, LoadsTurnWithTheCrossFlowPlane) {
  // Same total angle, cross-flow turned by phi about the axis: loads turn by phi.
  const CoefficientModel m(two_rows(), ref(0.12, 0.1));
  const Eigen::Vector3d omega(50.0, 3.0, -2.0);
  const auto fc0 = ff::aero::FlightCondition::make({800.0, 0.0, 40.0}, omega, 1.0, 330.0);
  const auto L0 = m.loads(fc0, 0.01);
  for (double phi : {0.3, 1.7, -2.5}) {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX()).toRotationMatrix();
    const auto fc = ff::aero::FlightCondition::make(R * fc0.v_B, R * omega, 1.0, 330.0);
    const auto L = m.loads(fc, 0.01);
    EXPECT_LT((L.F_B - R * L0.F_B).norm(), 1e-10 * L0.F_B.norm()) << phi;
    EXPECT_LT((L.M_B - R * L0.M_B).norm(), 1e-10 * L0.M_B.norm()) << phi;
  }
}

TEST(CoefficientModel, MomentReferenceTransfersToTheCentroid) {
  // Coefficients given about a point 2 calibers ahead of the centroid: the
  // normal force there adds (x_cg - x_ref) * F_z to the pitching moment.
  const double x_ref = 0.06, x_cg = 0.10;
  const CoefficientModel at_ref(two_rows(), ref(x_ref, x_ref));
  const CoefficientModel at_cg(two_rows(), ref(x_cg, x_ref));
  const auto fc = condition(900.0, 0.04);
  const auto a = at_ref.loads(fc), b = at_cg.loads(fc);
  EXPECT_NEAR(b.M_B.y(), a.M_B.y() - (x_cg - x_ref) * a.F_B.z(), 1e-12);
  // Centre of pressure from the centroid's moment matches x_ref - Cma d / CNa.
  const auto c = at_cg.coefficients(fc.mach);
  const double xcp = x_cg + b.M_B.y() / b.F_B.z();
  EXPECT_NEAR(xcp, x_ref - c.Cma * d / c.CNa, 1e-9);
}

TEST(CoefficientModel, RateTermsRollDrivingAndMagnus) {
  const CoefficientModel m(two_rows(), ref(0.1, 0.1));
  const double V = 680.0, p = 400.0, q = 5.0, r = -3.0, delta = 0.02, alpha = 0.02;
  const auto fc = condition(V, alpha, 0.0, {p, q, r});
  const auto c = m.coefficients(fc.mach);
  const auto L = m.loads(fc, delta);
  const double qsd = fc.qbar * S * d, P = p * d / V;
  EXPECT_NEAR(L.M_B.x(), qsd * (c.Cld * delta + c.Clp * P), 1e-9 * qsd);
  // Magnus moment (0, v, w) / V and force (w, -v) / V; static and damping terms as defined.
  EXPECT_NEAR(L.M_B.y(), qsd * (c.Cma * std::sin(alpha) + c.Cmq * q * d / V), 1e-9 * qsd);
  EXPECT_NEAR(L.M_B.z(), qsd * (P * c.Cmpa * std::sin(alpha) + c.Cmq * r * d / V), 1e-9 * qsd);
  EXPECT_NEAR(L.F_B.y(), fc.qbar * S * P * c.CNpa * std::sin(alpha), 1e-9 * fc.qbar * S);
}

TEST(CoefficientModel, YawSquaredTermsFollowTheDefinitions) {
  CoefficientTable base = two_rows();
  std::vector<AeroCoefficients> rows = base.rows();
  for (auto& r : rows) r.CN2 = 4.0, r.Cm2 = 1.5;
  const CoefficientModel m(CoefficientTable(rows), ref(0.1, 0.1));
  for (double alpha : {0.02, 0.15, -0.3}) {
    const auto fc = condition(680.0, alpha);
    const auto c = m.coefficients(fc.mach);
    const auto L = m.loads(fc);
    const double qs = fc.qbar * S, sa = std::sin(alpha), s2 = sa * std::abs(sa);
    // Odd in alpha: the sin^2 term keeps the sign of the cross-flow.
    EXPECT_NEAR(L.F_B.z(), -qs * (c.CNa * sa + c.CN2 * s2), 1e-9 * qs) << alpha;
    EXPECT_NEAR(L.M_B.y(), qs * d * (c.Cma * sa + c.Cm2 * s2), 1e-9 * qs * d) << alpha;
  }
}

// A cone-cylinder (nose cone 3 d, cylinder 7 d) with viscous crossflow.
StripModel cone_cylinder(double CDc) {
  const double r = 0.5 * d, Ln = 3 * d, L = 10 * d;
  BodyProfile body({0.0, Ln, L}, {0.0, r, r});
  AeroCoefficients drag;
  drag.mach = 2.0, drag.CX0 = 0.3, drag.CDc = CDc;
  return StripModel(std::move(body), {}, CoefficientTable({drag}), ref(0.6 * L, 0.6 * L));
}

TEST(StripCrossflow, NormalForceIsAllenAndPerkins) {
  // CN = 2 sin(a) (slender body, base area = S) + CDc (A_p / S) sin^2(a),
  // A_p = r Ln + 2 r (L - Ln) the planform area; the crossflow acts at the
  // planform's centroid: (r Ln * 2 Ln / 3 + 2 r Lc (Ln + Lc / 2)) / A_p.
  const double CDc = 1.1, r = 0.5 * d, Ln = 3 * d, Lc = 7 * d, x_cg = 6 * d;
  const StripModel m = cone_cylinder(CDc);
  const double Ap = r * Ln + 2 * r * Lc;
  const double x_p = (r * Ln * 2 * Ln / 3 + 2 * r * Lc * (Ln + Lc / 2)) / Ap;
  for (double alpha : {0.1, 0.3}) {
    const auto fc = condition(680.0, alpha);
    const auto L = m.loads(fc);
    const double qs = fc.qbar * S, sa = std::sin(alpha);
    const double CN_cross = CDc * Ap / S * sa * sa;
    EXPECT_NEAR(-L.F_B.z() / qs, 2 * sa + CN_cross, 1e-9) << alpha;
    // Moment about the centroid: slender-body load at the cone's centroid of
    // dS/dx (2 Ln / 3 from the nose), crossflow at x_p.
    const double Cm = (2 * sa * (x_cg - 2 * Ln / 3) + CN_cross * (x_cg - x_p)) / d;
    EXPECT_NEAR(L.M_B.y() / (qs * d), Cm, 1e-9) << alpha;
  }
}

TEST(StripCrossflow, ExportedTableReproducesTheLargeYawLoads) {
  // CN2, Cm2 fitted at one angle reproduce the strip loads at any other.
  const StripModel m = cone_cylinder(0.9);
  const CoefficientModel table(m.coefficient_table({2.0}), m.reference());
  EXPECT_GT(table.coefficients(2.0).CN2, 0.0);
  for (double alpha : {0.01, 0.12, 0.35}) {
    for (double phi : {0.0, 1.1}) {
      const double V = 680.0;
      const Eigen::Vector3d v(V * std::cos(alpha), V * std::sin(alpha) * std::sin(phi),
                              V * std::sin(alpha) * std::cos(phi));
      const auto fc = FlightCondition::make(v, Eigen::Vector3d::Zero(), 1.225, 340.294);
      const AeroLoads a = m.loads(fc), b = table.loads(fc);
      const double qs = fc.qbar * S;
      EXPECT_LT((a.F_B - b.F_B).norm(), 1e-8 * qs) << alpha << " " << phi;
      EXPECT_LT((a.M_B - b.M_B).norm(), 1e-8 * qs * d) << alpha << " " << phi;
    }
  }
}

TEST(StripCrossflow, NoCrossflowColumnNoCrossflowStrips) {
  const StripModel with = cone_cylinder(0.5), without = cone_cylinder(0.0);
  EXPECT_GT(with.strips().size(), without.strips().size());
  for (const auto& s : without.strips()) EXPECT_NE(s.kind, Strip::Kind::Crossflow);
  EXPECT_THROW(cone_cylinder(-1.0), std::invalid_argument);
}

TEST(CoefficientModel, NoLoadsAtRest) {
  const CoefficientModel m(two_rows(), ref(0.1, 0.1));
  const auto L = m.loads(ff::aero::FlightCondition::make({0, 0, 0}, {10, 0, 0}, 1.2, 340));
  EXPECT_EQ(L.F_B.norm() + L.M_B.norm(), 0.0);
}

std::string error_of(const std::string& text) {
  try {
    CoefficientTable::read_csv(write_file("c.csv", text));
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

TEST(CoefficientTableCsv, ReadsCommentsAndOptionalColumns) {
  const auto t = CoefficientTable::read_csv(
      write_file("ok.csv",
                 "# table\nmach, CX0, CNa, Cma  # required only\n0.5,0.3,2,-1\n"
                 "\n1.5,0.4,3,-2 # row\n"));
  ASSERT_EQ(t.rows().size(), 2u);
  EXPECT_DOUBLE_EQ(t.at(1.0).CNa, 2.5);
  EXPECT_DOUBLE_EQ(t.at(1.0).Cmq, 0.0);
}

TEST(CoefficientTableCsv, ErrorsNameFileAndLine) {
  std::string e = error_of("mach,CX0,CNa,Cma\n0.5,0.3,2,-1\n1.5,0.4,x3,-2\n");
  EXPECT_NE(e.find("c.csv:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("'CNa'"), std::string::npos) << e;
  e = error_of("mach,CX0,CNa\n0.5,0.3,2\n");
  EXPECT_NE(e.find("c.csv:1:"), std::string::npos) << e;
  EXPECT_NE(e.find("'Cma'"), std::string::npos) << e;
  e = error_of("# c\nmach,CX0,CNa,Cma\n1.0,0.3,2,-1\n0.9,0.3,2,-1\n");
  EXPECT_NE(e.find("c.csv:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("increase"), std::string::npos) << e;
  e = error_of("mach,CX0,CNa,Cma,Cmx\n");
  EXPECT_NE(e.find("unknown column 'Cmx'"), std::string::npos) << e;
  e = error_of("mach,CX0,CNa,Cma\n1.0,0.3,2\n");
  EXPECT_NE(e.find("c.csv:2: expected 4 values, found 3"), std::string::npos) << e;
  e = error_of("mach,CX0,CNa,Cma\n");
  EXPECT_NE(e.find("no data rows"), std::string::npos) << e;
  EXPECT_THROW(CoefficientTable::read_csv("/nonexistent/c.csv"), std::runtime_error);
}

}  // namespace
