// The 10 degree cone at Mach 3, alpha = 2 deg (issue 14), on levels 0 and 1 of the tetrahedral
// family cone3d.geo (82k and 162k cells): the wall pressure's mean and cos phi part (Cp0, Cp1),
// CN/alpha and x_cp against Stone's first-order theory on Taylor-Maccoll (conical_flow.hpp,
// integrated here), the residual drop at second order, the symmetry of the fit (sin phi part)
// and conical similarity (the two halves of the band agree). cone_incidence.hpp says what is
// measured; cfd_cone_incidence_study runs the whole family.
//
// Bounds (fractions of the reference), each wider than issue 14's 1 % goal for the finest mesh
// of the study, from this pair's convergence. The second test does the same on levels 0 and 1
// of the structured family cone3d_structured.geo (the study's family; bounds below it). Tetrahedra,
// measured (Release, 2 threads): level 0 / level 1 errors Cp0 -0.29 / -0.41 %, Cp1 -0.03 / +0.17 %,
// CN/alpha -0.78 / +0.14 %, Cp1-based CN/alpha -0.03 / +0.17 %, x_cp -0.43 / -0.16 %. With r =
// (162k/82k)^(1/3) = 1.255 and the formal order 2, the GCI of level 1, 1.25 |f1 - f0| / (r^2 - 1),
// is 0.24 % (Cp0), 0.41 % (Cp1), 2.0 % (CN/alpha: the whole wall holds the outlet's cell row, whose
// pressure is low by 2-4 %, an error that shrinks with h), 0.41 % (Cp1-based) and 0.59 % (x_cp).
// Bounds: 1 % + that GCI, rounded up to the half per cent: 1.5 % for Cp0, Cp1, the Cp1-based
// CN/alpha and x_cp, 3 % for CN/alpha; on both levels. Conical similarity: each half of the band
// within 1.5 % of the reference (measured within 0.53 %; the faceted wall's face-to-face scatter is
// 1-3 % in 0.1 bins of x, cone_incidence.hpp prints them). Sin phi part below 1 % of the cos phi
// part (0.18 %).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cone_incidence.hpp"

namespace ff::cfd {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kPressureBound = 0.015;  // Cp0, Cp1, Cp1-based CN/alpha, x_cp
constexpr double kForceBound = 0.03;      // CN/alpha over the whole wall
constexpr double kMinOrders = 6.0;

/// The bounds of one level; force_bound for the whole wall's CN/alpha.
void check_level(const test::ConeIncidenceRun& r, const test::StoneCone& ref,
                 double force_bound = kForceBound) {
  SCOPED_TRACE((r.half_mesh ? "structured level " : "level ") + std::to_string(r.level));
  EXPECT_TRUE(r.converged);
  EXPECT_GE(r.orders, kMinOrders);
  EXPECT_NEAR(r.band.a0 / ref.cp0, 1.0, kPressureBound) << "Cp0";
  EXPECT_NEAR(r.cp1 / ref.cp1, 1.0, kPressureBound) << "Cp1";
  EXPECT_NEAR(r.CN_alpha_band / ref.CN_alpha, 1.0, kPressureBound) << "CN/alpha from Cp1";
  EXPECT_NEAR(r.CN_alpha / ref.CN_alpha, 1.0, force_bound) << "CN/alpha";
  EXPECT_NEAR(r.x_cp / ref.x_cp, 1.0, kPressureBound) << "x_cp";
  // On a half mesh the fit mirrors the faces, so its sin phi part is zero by construction.
  if (!r.half_mesh) {
    EXPECT_LT(std::abs(r.band.b1), 0.01 * std::abs(r.band.a1)) << "sin phi part";
  }
  for (const test::PressureFit& h : r.half) {
    EXPECT_NEAR(h.a0 / ref.cp0, 1.0, kPressureBound) << "Cp0 on x in " << h.x_lo << "-" << h.x_hi;
    EXPECT_NEAR(h.a1 / r.alpha / ref.cp1, 1.0, kPressureBound)
        << "Cp1 on x in " << h.x_lo << "-" << h.x_hi;
  }
}

TEST(CfdConeIncidence, StoneMach3Cone10Alpha2) {
  const test::StoneCone ref = test::stone_cone(3.0, 10.0 * kDeg, 1.4);
  std::printf(
      "reference (Taylor-Maccoll, Stone): shock %.4f deg, eps %.6f, p0/p_inf %.6f, Cp0 "
      "%.6f, Cp1 %.6f /rad, CN_alpha %.6f /rad, x_cp/L %.6f\n",
      ref.shock_angle / kDeg, ref.shock_displacement, ref.p0, ref.cp0, ref.cp1, ref.CN_alpha,
      ref.x_cp);
  const test::ConeIncidenceRun coarse = test::run_cone_incidence(0);
  test::print_cone_incidence(coarse, ref);
  const test::ConeIncidenceRun fine = test::run_cone_incidence(1);
  test::print_cone_incidence(fine, ref);
  const double r = std::cbrt(static_cast<double>(fine.cells) / coarse.cells);
  auto gci = [&](const char* name, double f0, double f1) {
    std::printf("  %-22s level 0 %.6f, level 1 %.6f, change %+.3f %%, GCI(p = 2) %.3f %%\n", name,
                f0, f1, 100.0 * (f1 / f0 - 1.0),
                100.0 * 1.25 * std::abs(f1 / f0 - 1.0) / (r * r - 1.0));
  };
  std::printf("pair, r = %.4f:\n", r);
  gci("Cp0", coarse.band.a0, fine.band.a0);
  gci("Cp1", coarse.cp1, fine.cp1);
  gci("CN/alpha", coarse.CN_alpha, fine.CN_alpha);
  gci("CN/alpha from Cp1", coarse.CN_alpha_band, fine.CN_alpha_band);
  gci("x_cp", coarse.x_cp, fine.x_cp);
  std::fflush(stdout);
  check_level(coarse, ref);
  check_level(fine, ref);
}

// Levels 0 and 1 of the structured conical grid (28,000 and 79,520 cells, the half cone),
// measured (Release, 2 threads): errors Cp0 -0.37 / -0.20 %, Cp1 -0.31 / -0.11 %, CN/alpha
// -0.34 / -0.13 %, x_cp -0.08 / -0.06 %. r = sqrt(2), so the pair's GCI with p = 2,
// 1.25 |f1 / f0 - 1| / (r^2 - 1), is at most 0.3 %: every bound 1.5 % (1 % + that, rounded up
// to the half per cent), CN/alpha over the whole wall included (no outlet-row error on this
// grid). The sin phi part is zero by construction on the half mesh (the fit mirrors it).
TEST(CfdConeIncidence, StoneMach3Cone10Alpha2Structured) {
  const test::StoneCone ref = test::stone_cone(3.0, 10.0 * kDeg, 1.4);
  test::ConeIncidenceCase setup;
  setup.structured = true;
  for (int level : {0, 1}) {
    const test::ConeIncidenceRun r = test::run_cone_incidence(level, setup);
    test::print_cone_incidence(r, ref);
    EXPECT_TRUE(r.half_mesh);
    check_level(r, ref, kPressureBound);
  }
}

}  // namespace
}  // namespace ff::cfd
