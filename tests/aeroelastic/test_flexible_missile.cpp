// The flexible-missile case (examples/flexible_missile) end to end through
// `flexflight run`: rigid, flexible and rigid_bw. The paper's findings:
//   1. the flexible model's pitch oscillation period exceeds the rigid one's,
//   2. rigid_bw's period lies closer to the flexible one than the rigid one does,
//   3. the steady states agree.
// Periods are measured from the upward zero crossings of the angle of attack
// about its steady value (mean over the last 0.45 s), linearly interpolated,
// over the first 2 s (amplitude >= 20x the steady alpha): the mean of the
// successive intervals. Not the pitch rate's: q oscillates about the
// gravity-turn rate -g cos(theta)/V (~ -0.01 rad/s), so its zero crossings
// drift as the oscillation decays (by ~1e-3 of the period, more than the
// elastic effect). The steady state is the mean angle of attack and the speed
// over the last two periods.
#include "aeroelastic_test_util.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <flexflight/aero/coefficient_table.hpp>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using ff::aeroelastic_test::Columns;
using ff::aeroelastic_test::env;
using ff::aeroelastic_test::read_csv;

struct Flight {
  Columns c;
  double wall = 0.0;
  std::vector<double> crossings;  // upward zero crossings of alpha - alpha_steady [s]
  double period() const {
    if (crossings.size() < 3) throw std::runtime_error("fewer than 3 angle-of-attack crossings");
    return (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  }
  // Mean of a column over [t0, end].
  double mean_after(const std::string& name, double t0) const {
    const auto& t = c.at("time");
    const auto& v = c.at(name);
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i] >= t0) sum += v[i], ++n;
    return sum / static_cast<double>(n);
  }
};

Flight run_case(const std::string& name, const std::string& ssp, const std::string& settings = "") {
  Flight r;
  const std::string csv = "flexible_missile_" + name + ".csv";
  const std::string cmd = "'" + env("FF_FLEXFLIGHT") + "' run '" + ssp +
                          "' --no-progress --every 5 " + settings + " -o " + csv + " > " + csv +
                          ".log 2>&1";
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = std::system(cmd.c_str());
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (rc != 0) throw std::runtime_error(cmd + " failed (see " + csv + ".log)");
  r.c = read_csv(csv);
  const auto& t = r.c.at("time");
  const double steady = r.mean_after("body.alpha", t.back() - 0.45);
  std::vector<double> a = r.c.at("body.alpha");
  for (double& v : a) v -= steady;
  for (std::size_t i = 1; i < t.size() && t[i] <= 2.0; ++i)
    if (a[i - 1] < 0 && a[i] >= 0)
      r.crossings.push_back(t[i - 1] + (t[i] - t[i - 1]) * (-a[i - 1]) / (a[i] - a[i - 1]));
  return r;
}

struct Cases {
  Flight rigid, flexible, bw;
};

const Cases& cases() {
  static const Cases c{run_case("rigid", env("FF_SSP_RIGID")),
                       run_case("flexible", env("FF_SSP_FLEXIBLE")),
                       run_case("rigid_bw", env("FF_SSP_RIGID_BW"))};
  return c;
}

TEST(FlexibleMissile, RunsAndReports) {
  const Cases& c = cases();
  for (const auto* r : {&c.rigid, &c.flexible, &c.bw}) ASSERT_GE(r->crossings.size(), 5u);
  std::printf("periods: rigid %.6f s, flexible %.6f s, rigid_bw %.6f s\n", c.rigid.period(),
              c.flexible.period(), c.bw.period());
  std::printf("run times: rigid %.2f s, flexible %.2f s, rigid_bw %.2f s\n", c.rigid.wall,
              c.flexible.wall, c.bw.wall);
  const double tail = c.rigid.c.at("time").back() - 2.0 * c.rigid.period();
  for (const auto& [n, r] :
       {std::pair{"rigid", &c.rigid}, {"flexible", &c.flexible}, {"rigid_bw", &c.bw}})
    std::printf("%s steady state: alpha %.4e rad, u %.3f m/s, q %.4e rad/s\n", n,
                r->mean_after("body.alpha", tail), r->mean_after("body.v_B[1]", tail),
                r->mean_after("body.omega_B[2]", tail));
}

TEST(FlexibleMissile, ElasticityLengthensThePitchPeriod) {
  const Cases& c = cases();
  EXPECT_GT(c.flexible.period(), c.rigid.period());
}

TEST(FlexibleMissile, RigidBwPeriodLiesCloserToTheFlexibleOne) {
  const Cases& c = cases();
  const double to_flexible = std::abs(c.bw.period() - c.flexible.period());
  const double rigid_to_flexible = std::abs(c.rigid.period() - c.flexible.period());
  std::printf("|T_bw - T_flex| = %.6f s, |T_rigid - T_flex| = %.6f s\n", to_flexible,
              rigid_to_flexible);
  EXPECT_LT(to_flexible, rigid_to_flexible);
}

TEST(FlexibleMissile, SteadyStatesAgree) {
  const Cases& c = cases();
  const double tail = c.rigid.c.at("time").back() - 2.0 * c.rigid.period();
  const double alpha0 = std::abs(c.rigid.c.at("body.alpha").front());
  // Mean angle of attack within 2% of the initial one; speed within 0.1%.
  EXPECT_NEAR(c.flexible.mean_after("body.alpha", tail), c.rigid.mean_after("body.alpha", tail),
              0.02 * alpha0);
  const double u = c.rigid.mean_after("body.v_B[1]", tail);
  EXPECT_NEAR(c.flexible.mean_after("body.v_B[1]", tail), u, 1e-3 * u);
  EXPECT_NEAR(c.bw.mean_after("body.v_B[1]", tail), u, 1e-3 * u);
}

// The rigid system flown with the CFD sweep's shipped table (examples/flexible_missile/README.md,
// "Coefficient table from the CFD"): its pitch period against the table's own pitch stiffness,
// 2 pi sqrt(Iyy / -M_alpha), M_alpha = qbar S d (Cma + Cm2 |sin alpha_t|) at the flight's mean
// dynamic pressure, Mach and total angle of attack over the first 2 s.
TEST(FlexibleMissile, RigidPeriodWithTheCfdTableFollowsItsPitchStiffness) {
  const Flight r = run_case("rigid_cfd_table", env("FF_SSP_RIGID"),
                            "--set flow.model=coefficients "
                            "--set flow.coefficients_file=aim7_cfd_coefficients.csv");
  ASSERT_GE(r.crossings.size(), 4u);
  const auto& t = r.c.at("time");
  double qbar = 0.0, mach = 0.0, sin_alpha = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < t.size() && t[i] <= 2.0; ++i, ++n) {
    qbar += r.c.at("flow.qbar")[i];
    mach += r.c.at("flow.mach")[i];
    sin_alpha += std::abs(std::sin(r.c.at("flow.alpha_total")[i]));
  }
  qbar /= static_cast<double>(n), mach /= static_cast<double>(n);
  sin_alpha /= static_cast<double>(n);
  const auto c = ff::aero::CoefficientTable::read_csv(env("FF_AIM7_CFD_TABLE")).at(mach);
  const double d = 0.203, S = 0.25 * std::numbers::pi * d * d, Iyy = 351.0;
  const double m_alpha = qbar * S * d * (c.Cma + c.Cm2 * sin_alpha);
  const double theory = 2.0 * std::numbers::pi * std::sqrt(Iyy / -m_alpha);
  std::printf(
      "rigid with the CFD table: period %.6f s, pitch stiffness %.6f s (%+.2f %%); mean "
      "Mach %.3f, qbar %.0f Pa, Cma %.3f, Cm2 %.2f\n",
      r.period(), theory, 100.0 * (r.period() / theory - 1.0), mach, qbar, c.Cma, c.Cm2);
  EXPECT_NEAR(r.period() / theory, 1.0, 0.03);
}

}  // namespace
