// The sweep's coefficient table in the Flow coefficient-model format: the aerodynamics library's
// reader (ff::aero::CoefficientTable::read_csv) loads a table written by a sweep, both from known
// coefficients and from a flexflight-cfd sweep run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <flexflight/aero/coefficient_table.hpp>
#include <fstream>
#include <iterator>
#include <numbers>
#include <sstream>

#include <flexflight/cfd/sweep.hpp>
#include "cfd_test_util.hpp"

namespace ff::cfd {
namespace {

TEST(CfdSweepTable, CoefficientModelReaderLoadsTheFittedTable) {
  // Points in the model's own form, Mach numbers written out of order.
  std::vector<SweepPoint> pts;
  for (double mach : {3.0, 2.0})
    for (double a : {0.0, 2.0, 5.0}) {
      SweepPoint p;
      p.mach = mach;
      p.alpha_deg = a;
      const double s = std::sin(a * std::numbers::pi / 180.0);
      p.result.forces.cf =
          Vec3(0.3 / mach + 2.5 * s * s, 0.0, 3.0 * mach * s + 8.0 * s * std::abs(s));
      p.result.forces.cm = Vec3(0.0, -7.0 * mach * s + 4.0 * s * std::abs(s), 0.0);
      pts.push_back(p);
    }
  ASSERT_TRUE(write_sweep_tables("table_known", pts, {"a comment line"}));
  const auto table = aero::CoefficientTable::read_csv("table_known_coefficients.csv");
  ASSERT_EQ(table.rows().size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const aero::AeroCoefficients& r = table.rows()[i];
    const double mach = 2.0 + static_cast<double>(i);
    EXPECT_DOUBLE_EQ(r.mach, mach);
    EXPECT_NEAR(r.CX0, 0.3 / mach, 1e-9);
    EXPECT_NEAR(r.CX2, 2.5, 1e-8);
    EXPECT_NEAR(r.CNa, 3.0 * mach, 1e-9);
    EXPECT_NEAR(r.Cma, -7.0 * mach, 1e-9);
    EXPECT_NEAR(r.CN2, 8.0, 1e-8);
    EXPECT_NEAR(r.Cm2, 4.0, 1e-8);
    EXPECT_EQ(r.Cmq, 0.0);
  }
  // The sweep table reads back (as flexflight-cfd --refit does), and a bad row names its line.
  const std::vector<SweepPoint> back = read_sweep_table("table_known_sweep.csv");
  ASSERT_EQ(back.size(), pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_EQ(back[i].mach, pts[i].mach);
    EXPECT_EQ(back[i].alpha_deg, pts[i].alpha_deg);
    EXPECT_NEAR(back[i].result.forces.cf[2], pts[i].result.forces.cf[2], 1e-9);
    EXPECT_NEAR(back[i].result.forces.cm[1], pts[i].result.forces.cm[1], 1e-9);
  }
  std::ofstream("table_bad_sweep.csv")
      << "mach,alpha_deg,iterations,orders,converged,CD,CL,CFx,CFy,CFz,CMx,CMy,CMz\n"
         "3,0,10,6,1,0.3,0,0.3,0,0,0,0,0\n3,2,10,6,1,0.3,0.1,0.3,0,x,0,0,0\n";
  try {
    (void)read_sweep_table("table_bad_sweep.csv");
    FAIL() << "a malformed row must throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("table_bad_sweep.csv:3: CFz 'x'"), std::string::npos)
        << e.what();
  }
  // One angle per Mach number: no model table.
  std::vector<SweepPoint> one{pts[0], pts[3]};
  EXPECT_FALSE(write_sweep_tables("table_one", one));
}

TEST(CfdSweepTable, DivergedPointsRerunAtHalfTheCflAndFailuresKeepTheOthers) {
  // Points in the model's form from a stand-in solver: Mach 3, alpha 5 diverges at CFL 20 and
  // converges at 10; Mach 2, alpha 5 always diverges. The sweep reruns the first, leaves the
  // second out, writes the tables from the other five and then throws naming the failure.
  CaseSetup setup;
  setup.output = "table_retry";
  setup.solver.cfl = 20.0;
  setup.sweep_mach = {2.0, 3.0};
  setup.sweep_alpha_deg = {0.0, 2.0, 5.0};
  std::vector<double> cfl_of_runs;
  auto run_point = [&](const CaseSetup& s) {
    cfl_of_runs.push_back(s.solver.cfl);
    if (s.alpha_deg == 5.0 && (s.mach == 2.0 || s.solver.cfl > 10.0))
      throw DivergedError("the residual rose", 7);
    CaseResult r;
    const double sa = std::sin(s.alpha_deg * std::numbers::pi / 180.0);
    r.forces.cf = Vec3(0.3, 0.0, 3.0 * s.mach * sa);
    r.forces.cm = Vec3(0.0, -7.0 * sa, 0.0);
    return r;
  };
  std::ostringstream log;
  try {
    (void)run_sweep(setup, log, run_point, true);
    FAIL() << "a failed point must be reported";
  } catch (const DivergedError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("1 of 6 points failed"), std::string::npos) << what;
    EXPECT_NE(what.find("Mach 2, alpha 5 deg"), std::string::npos) << what;
  }
  // Mach 2, alpha 5: CFL 20, 10, 5 (two reruns); Mach 3, alpha 5: 20, then 10.
  EXPECT_EQ(std::count(cfl_of_runs.begin(), cfl_of_runs.end(), 5.0), 1);
  EXPECT_EQ(cfl_of_runs.size(), 6u + 3u);
  const auto table = aero::CoefficientTable::read_csv("table_retry_coefficients.csv");
  ASSERT_EQ(table.rows().size(), 2u);
  EXPECT_NEAR(table.rows()[0].CNa, 6.0, 1e-9);  // Mach 2 from alpha 0 and 2
  EXPECT_NEAR(table.rows()[1].CNa, 9.0, 1e-9);
  std::ifstream in("table_retry_coefficients.csv");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("# rerun after a divergence: Mach 3, alpha 5 deg at CFL 10"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("# FAILED, not in the table: Mach 2, alpha 5 deg"), std::string::npos)
      << text;
}

TEST(CfdSweepTable, CoefficientModelReaderLoadsATableFromTheCommand) {
  const std::string msh = test::mesh_from_geo("cone", {{"h", 0.05}}, "sweeptable");
  std::ofstream("sweep_table.cfg")
      << "mesh = " << msh
      << "\ncfl = 20\ncfl_start = 2\nwrite_vtk = false\nresidual_drop = 4\n"
         "sweep_mach = 3 2.5\nsweep_alpha = 0 1\noutput = sweep_table\n";
  const std::string cmd =
      '"' + test::env("FF_CFD_EXE") + "\" sweep_table.cfg > sweep_table.log 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const auto table = aero::CoefficientTable::read_csv("sweep_table_coefficients.csv");
  ASSERT_EQ(table.rows().size(), 2u);
  EXPECT_DOUBLE_EQ(table.rows()[0].mach, 2.5);
  EXPECT_DOUBLE_EQ(table.rows()[1].mach, 3.0);
  for (const auto& r : table.rows()) {
    EXPECT_GT(r.CX0, 0.0) << "drag along +x of the mesh is the model's positive CX";
    EXPECT_TRUE(std::isfinite(r.CNa) && std::isfinite(r.Cma));
  }
  // --refit fits the same table again from the sweep's points alone.
  const std::string refit =
      '"' + test::env("FF_CFD_EXE") + "\" --refit sweep_table_sweep.csv > sweep_refit.log 2>&1";
  ASSERT_EQ(std::system(refit.c_str()), 0);
  const auto again = aero::CoefficientTable::read_csv("sweep_table_coefficients.csv");
  ASSERT_EQ(again.rows().size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    // (the 2-degree slice gives CN ~ 1e-6: its 10 printed digits round at 1e-16)
    EXPECT_NEAR(again.rows()[i].CNa, table.rows()[i].CNa,
                1e-12 + 1e-6 * std::abs(table.rows()[i].CNa));
    EXPECT_NEAR(again.rows()[i].Cma, table.rows()[i].Cma,
                1e-12 + 1e-6 * std::abs(table.rows()[i].Cma));
    EXPECT_NEAR(again.rows()[i].CX0, table.rows()[i].CX0, 1e-9 * std::abs(table.rows()[i].CX0));
  }
}

}  // namespace
}  // namespace ff::cfd
