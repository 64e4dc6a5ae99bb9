// Grid-convergence studies of the 10 degree cone at Mach 3, alpha = 2 deg (issue 14):
//  - Structured (the study that checks the goals): levels 0..4 of cone3d_structured.geo, the
//    half cone meshed as a structured conical grid, every spacing h0 / 2^(n/2) (cells x 2.83 a
//    level; FF_CONE_LEVELS, e.g. "0 1 2 3", picks others);
//  - two tetrahedral families of cone3d.geo, run only with FF_CONE_TET_FAMILIES=1 (each mesh
//    is a new Delaunay mesh whose random error hides the trend, so they cannot give an order;
//    fmu_flow/cfd/README.md, Grid convergence): Regenerated, levels 0..3 meshed anew with the
//    cell size h0 / 1.26^n (FF_CONE_TET_LEVELS), and Nested, level -3 split 0, 1, 2 times
//    (every tet into 8, cell size / 2 a split; FF_CONE_SPLITS).
// FF_CONE_ALPHA sets another angle of attack (deg), FF_CONE_VENKAT_K the limiter's K (0: no
// limiter). For each: every mesh's measurements against
// Stone's first-order theory (cone_incidence.hpp), the study CSV <family>_study.csv (h from the
// cell count, h = cells^(-1/3)) and its table by scripts/grid_convergence.py (observed order,
// Richardson value, GCI) in <family>_gci.md, both printed. Asserts issue 14's goals on the finest
// mesh: wall pressure (Cp0 and the cos phi part Cp1) and CN/alpha within 1 % of the reference,
// the constant-ratio observed order of Cp1 and CN/alpha on the finest triplet within 1.6-2.4.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "cone_incidence.hpp"

namespace ff::cfd {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::vector<int> numbers(const char* variable, const char* fallback) {
  const char* v = std::getenv(variable);
  std::istringstream in(v != nullptr ? v : fallback);
  std::vector<int> out;
  for (int n = 0; in >> n;) out.push_back(n);
  return out;
}

double observed_order(double f1, double f2, double f3, double r) {
  return std::log(std::abs((f3 - f2) / (f2 - f1))) / std::log(r);
}

/// Runs the meshes (level, split), writes and prints the study and checks the goals.
void study(const std::string& family, const std::vector<std::pair<int, int>>& meshes,
           bool structured) {
  const test::StoneCone ref = test::stone_cone(3.0, 10.0 * kDeg, 1.4);
  test::ConeIncidenceCase setup;
  setup.structured = structured;
  if (const char* a = std::getenv("FF_CONE_ALPHA")) setup.alpha_deg = std::atof(a);
  if (const char* k = std::getenv("FF_CONE_VENKAT_K")) setup.venkat_k = std::atof(k);
  std::cout << family << " family, alpha " << setup.alpha_deg << " deg\n";
  std::vector<test::ConeIncidenceRun> runs;
  for (const auto& [level, split] : meshes) {
    setup.split = split;
    runs.push_back(test::run_cone_incidence(level, setup));
    test::print_cone_incidence(runs.back(), ref);
    EXPECT_TRUE(runs.back().converged) << "level " << level << " split " << split;
  }
  const std::string csv_name = family + "_study.csv", table_name = family + "_gci.md";
  {
    std::ofstream csv(csv_name);
    csv << "mesh,cells,Cp0,Cp1,CN_alpha,CN_alpha_band,x_cp\n";
    csv.precision(10);
    for (const auto& r : runs)
      csv << 'n' << r.level << 's' << r.split << ',' << r.cells << ',' << r.band.a0 << ',' << r.cp1
          << ',' << r.CN_alpha << ',' << r.CN_alpha_band << ',' << r.x_cp << '\n';
  }
  std::cout << "reference (Taylor-Maccoll, Stone): Cp0 " << ref.cp0 << ", Cp1 " << ref.cp1
            << ", CN_alpha " << ref.CN_alpha << ", x_cp " << ref.x_cp << '\n';
  ASSERT_GE(runs.size(), 3U) << "a study needs three meshes or more";
  const char* py = std::getenv("FF_GCI_PYTHON");
  if (py != nullptr && *py != '\0') {
    const std::string cmd = std::string("\"") + py + "\" \"" + test::env("FF_SOURCE_DIR") +
                            "/scripts/grid_convergence.py\" " + csv_name + " --output " +
                            table_name;
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    std::ifstream table(table_name);
    std::cout << "\n"
              << family << " family, grid convergence (scripts/grid_convergence.py, "
              << "h = cells^(-1/3)):\n"
              << table.rdbuf() << std::endl;
  } else {
    std::cout << "FF_GCI_PYTHON unset: no GCI table\n";
  }
  // Issue 14's goals on the finest mesh.
  const auto& f = runs.back();
  EXPECT_NEAR(f.band.a0 / ref.cp0, 1.0, 0.01) << "Cp0 on the finest mesh";
  EXPECT_NEAR(f.p0_ratio / ref.p0, 1.0, 0.01) << "p0/p_inf on the finest mesh";
  EXPECT_NEAR(f.cp1 / ref.cp1, 1.0, 0.01) << "Cp1 on the finest mesh";
  EXPECT_NEAR(f.CN_alpha / ref.CN_alpha, 1.0, 0.01) << "CN/alpha on the finest mesh";
  const std::size_t k = runs.size() - 1;
  const double r = std::cbrt(static_cast<double>(runs[k].cells) / runs[k - 1].cells);
  const double p_cp1 = observed_order(runs[k].cp1, runs[k - 1].cp1, runs[k - 2].cp1, r);
  const double p_cn =
      observed_order(runs[k].CN_alpha, runs[k - 1].CN_alpha, runs[k - 2].CN_alpha, r);
  std::cout << "finest triplet, constant-ratio order (r = " << r << "): Cp1 " << p_cp1
            << ", CN/alpha " << p_cn << '\n';
  EXPECT_GE(p_cp1, 1.6);
  EXPECT_LE(p_cp1, 2.4);
  EXPECT_GE(p_cn, 1.6);
  EXPECT_LE(p_cn, 2.4);
}

TEST(CfdConeIncidence, StructuredFamily) {
  std::vector<std::pair<int, int>> meshes;
  for (int n : numbers("FF_CONE_LEVELS", "0 1 2 3 4")) meshes.emplace_back(n, 0);
  study("cone_incidence_structured", meshes, true);
}

bool tet_families() {
  const char* v = std::getenv("FF_CONE_TET_FAMILIES");
  return v != nullptr && std::string(v) == "1";
}

TEST(CfdConeIncidence, RegeneratedFamily) {
  if (!tet_families()) GTEST_SKIP() << "tetrahedral families run with FF_CONE_TET_FAMILIES=1";
  std::vector<std::pair<int, int>> meshes;
  for (int n : numbers("FF_CONE_TET_LEVELS", "0 1 2 3")) meshes.emplace_back(n, 0);
  study("cone_incidence", meshes, false);
}

TEST(CfdConeIncidence, NestedFamily) {
  if (!tet_families()) GTEST_SKIP() << "tetrahedral families run with FF_CONE_TET_FAMILIES=1";
  std::vector<std::pair<int, int>> meshes;
  for (int s : numbers("FF_CONE_SPLITS", "0 1 2")) meshes.emplace_back(-3, s);
  study("cone_incidence_nested", meshes, false);
}

}  // namespace
}  // namespace ff::cfd
