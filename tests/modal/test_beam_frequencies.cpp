// Beam natural frequencies against closed forms: free-free Euler-Bernoulli
// (cos βL cosh βL = 1), free-free bars in tension and torsion, a simply
// supported Timoshenko beam (its two-spectrum frequency equation), and the
// Timoshenko frequencies falling below Euler-Bernoulli as the beam thickens.
#include "beam_cases.hpp"
#include "references.hpp"

#include <flexflight/modal/beam_modes.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

using namespace ff::modal;
using ff::modal::test::SolidRod;
using ff::modal::test::uniform_beam;

namespace {

Section plain_section() {
  Section s;
  s.EA = 1e8;
  s.GJ = 2e4;
  s.EIy = s.EIz = 1e5;
  s.m = 10;
  s.ip = 0.05;
  return s;  // no rotary inertia, no shear stiffness: the classic beam
}

// Lowest root ω² of (ρAω² − κGA k²)(ρIω² − EI k² − κGA) = (κGA k)², k = nπ/L.
double simply_supported_timoshenko(const SolidRod& rod, double L, int n) {
  const double k = n * std::numbers::pi / L, k_ga = rod.kappa() * rod.G() * rod.A();
  const double rho_A = rod.rho * rod.A(), rho_I = rod.rho * rod.I(), EI = rod.E * rod.I();
  // a w⁴ + b w² + c = 0 in w² = ω².
  const double a = rho_A * rho_I, b = -(rho_A * (EI * k * k + k_ga) + rho_I * k_ga * k * k),
               c = k_ga * k * k * (EI * k * k + k_ga) - k_ga * k_ga * k * k;
  return std::sqrt((-b - std::sqrt(b * b - 4 * a * c)) / (2 * a));
}

}  // namespace

TEST(BeamFrequencies, FreeFreeEulerBernoulliMatchesBetaL) {
  const double L = 2.0;
  const Section s = plain_section();
  const BeamModel model(uniform_beam(L, s, 60, BeamTheory::EulerBernoulli));
  const auto modes = family_modes(model, ModeKind::BendingZ);
  const auto yaw = family_modes(model, ModeKind::BendingY);
  const double quoted[] = {4.7300, 7.8532, 10.9956};  // the and DESIGN.md's values
  for (int n = 1; n <= 3; ++n) {
    const double bl = ff::modal::test::free_free_beta_l(n);
    EXPECT_NEAR(bl, quoted[n - 1], 1e-4);
    const double ref = bl * bl * std::sqrt(s.EIy / (s.m * std::pow(L, 4)));
    const double err = modes[static_cast<std::size_t>(n - 1)].omega / ref - 1;
    std::printf(
        "[measured] free-free EB mode %d: beta L %.6f, FE/exact - 1 = %.2e (tolerance 1e-3)\n", n,
        bl, err);
    EXPECT_LT(std::abs(err), 1e-3);
    EXPECT_NEAR(yaw[static_cast<std::size_t>(n - 1)].omega,
                modes[static_cast<std::size_t>(n - 1)].omega, 1e-9 * ref);
  }
  // All six rigid-body modes are gone: the lowest of all is the first bending pair.
  const auto all = beam_modes(model, 6);
  EXPECT_EQ(all[0].kind, ModeKind::BendingZ);
  EXPECT_EQ(all[1].kind, ModeKind::BendingY);
  EXPECT_NEAR(all[0].omega, modes[0].omega, 1e-9 * modes[0].omega);
  // Mass-normalised and M-orthogonal shapes.
  const Eigen::MatrixXd M(model.mass());
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = 0; j < 4; ++j)
      EXPECT_NEAR(all[i].shape.dot(M * all[j].shape), i == j ? 1.0 : 0.0, 1e-9);
}

TEST(BeamFrequencies, FreeFreeBarsInTensionAndTorsion) {
  const double L = 2.0;
  const Section s = plain_section();
  const BeamModel model(uniform_beam(L, s, 100, BeamTheory::EulerBernoulli));
  const auto axial = family_modes(model, ModeKind::Axial);
  const auto torsion = family_modes(model, ModeKind::Torsion);
  for (int n = 1; n <= 3; ++n) {
    const double wa = n * std::numbers::pi / L * std::sqrt(s.EA / s.m);
    const double wt = n * std::numbers::pi / L * std::sqrt(s.GJ / s.ip);
    const double ea = axial[static_cast<std::size_t>(n - 1)].omega / wa - 1;
    const double et = torsion[static_cast<std::size_t>(n - 1)].omega / wt - 1;
    std::printf("[measured] free-free bar mode %d: axial %.2e, torsion %.2e (tolerance 1e-3)\n", n,
                ea, et);
    EXPECT_LT(std::abs(ea), 1e-3);
    EXPECT_LT(std::abs(et), 1e-3);
  }
}

TEST(BeamFrequencies, SimplySupportedTimoshenkoMatchesItsFrequencyEquation) {
  const double L = 1.0;
  const SolidRod rod{L / 10};  // thick: L/r = 10
  const BeamModel model(uniform_beam(L, rod.section(true), 80, BeamTheory::Timoshenko));
  const std::vector<Eigen::Index> pins = {BeamModel::dof(0, Uz),
                                          BeamModel::dof(model.nodes() - 1, Uz)};
  const auto modes = family_modes(model, ModeKind::BendingZ, pins);
  for (int n = 1; n <= 3; ++n) {
    const double ref = simply_supported_timoshenko(rod, L, n);
    const double eb =
        std::pow(n * std::numbers::pi / L, 2) * std::sqrt(rod.E * rod.I() / (rod.rho * rod.A()));
    const double err = modes[static_cast<std::size_t>(n - 1)].omega / ref - 1;
    std::printf(
        "[measured] simply supported Timoshenko L/r 10 mode %d: FE/exact - 1 = %.2e "
        "(tolerance 1e-3); exact/EB = %.4f\n",
        n, err, ref / eb);
    EXPECT_LT(std::abs(err), 1e-3);
  }
}

TEST(BeamFrequencies, TimoshenkoFallsBelowEulerBernoulliAsTheBeamThickens) {
  const double L = 1.0;
  double previous[3] = {1.0, 1.0, 1.0};
  for (double slenderness : {200.0, 50.0, 20.0, 10.0, 5.0}) {
    const SolidRod rod{L / slenderness};
    const BeamModel eb(uniform_beam(L, rod.section(false), 60, BeamTheory::EulerBernoulli));
    const BeamModel ti(uniform_beam(L, rod.section(true), 60, BeamTheory::Timoshenko));
    const auto me = family_modes(eb, ModeKind::BendingZ), mt = family_modes(ti, ModeKind::BendingZ);
    std::printf("[measured] free-free L/r %5.0f: Timoshenko/EB frequency", slenderness);
    for (std::size_t n = 0; n < 3; ++n) {
      const double ratio = mt[n].omega / me[n].omega;
      std::printf(" %.5f", ratio);
      EXPECT_LT(ratio, 1.0) << "L/r " << slenderness << " mode " << n + 1;
      EXPECT_LT(ratio, previous[n]) << "L/r " << slenderness << " mode " << n + 1;
      if (n > 0) {
        EXPECT_LT(ratio, mt[n - 1].omega / me[n - 1].omega);  // higher modes drop more
      }
      previous[n] = ratio;
    }
    std::printf("\n");
    if (slenderness == 200.0) {
      EXPECT_GT(previous[0], 0.999);  // slender: the theories agree
    }
  }
}
