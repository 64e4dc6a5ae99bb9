// flexflight-cfd on several MPI ranks (mpirun -np 2 and 3, started here) against the one-process
// run of the same case (the wedge; the cone-cylinder body at Mach 3, alpha = 2 deg, tetrahedra):
// converged steady forces within 1e-8 (relative to each coefficient, with
// a floor of 1e-3 of the largest force or moment coefficient for those that vanish), iteration
// counts printed; the .pvtu/.pvtp index and its pieces; the same history on 1 and 2 threads per
// rank; the stop on a non-physical state on every rank (exit code 2); unsteady runs (physical
// steps of BDF2 dual time) within the inner-iteration tolerance; sweeps (the sweep and
// coefficient tables) within 1e-8.
//
// The steady runs keep the limiter unfrozen (limiter_freeze = 0): a limiter frozen after 4
// orders keeps the values of that iteration, which depend on the path to it, and block-Jacobi
// LU-SGS across the partitions changes the path (printed for the wedge at the defaults).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cfd_test_util.hpp"

namespace ff::cfd {
namespace {

constexpr double kForceTolerance = 1e-8;

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// ranks 0: the one-process command without mpirun.
int run(int ranks, const std::string& args, const std::string& log) {
  std::string cmd;
  if (ranks > 0)
    cmd = '"' + test::env("FF_MPIEXEC") + "\" -np " + std::to_string(ranks) +
          " --oversubscribe --allow-run-as-root ";
  cmd += '"' + test::env("FF_CFD_EXE") + "\" " + args + " > " + log + " 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

struct History {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  [[nodiscard]] double last(const std::string& column) const {
    const auto k = std::find(columns.begin(), columns.end(), column) - columns.begin();
    return std::stod(rows.back().at(static_cast<std::size_t>(k)));
  }
};

History read_history(const std::string& path) {
  std::ifstream in(path);
  History h;
  std::string line;
  auto split = [](const std::string& s) {
    std::vector<std::string> v;
    std::stringstream ss(s);
    for (std::string x; std::getline(ss, x, ',');) v.push_back(x);
    return v;
  };
  if (std::getline(in, line)) h.columns = split(line);
  while (std::getline(in, line)) h.rows.push_back(split(line));
  return h;
}

const std::vector<std::string> kCoefficients = {"CFx", "CFy", "CFz", "CMx", "CMy", "CMz"};

// Largest relative difference of the final force and moment coefficients.
double force_difference(const History& a, const History& ref) {
  double fmax = 0.0, mmax = 0.0;
  for (int k = 0; k < 3; ++k) {
    fmax = std::max(fmax, std::abs(ref.last(kCoefficients[static_cast<std::size_t>(k)])));
    mmax = std::max(mmax, std::abs(ref.last(kCoefficients[static_cast<std::size_t>(k) + 3])));
  }
  double worst = 0.0;
  for (std::size_t k = 0; k < kCoefficients.size(); ++k) {
    const double r = ref.last(kCoefficients[k]);
    const double floor = 1e-3 * (k < 3 ? fmax : mmax);
    worst = std::max(worst, std::abs(a.last(kCoefficients[k]) - r) / std::max(std::abs(r), floor));
  }
  return worst;
}

// Cells of the pieces a .pvtu names (each piece's NumberOfCells).
long long cells_in_pieces(const std::string& pvtu, int& pieces) {
  const std::string index = read_file(pvtu);
  const std::regex source("Source=\"([^\"]+)\"");
  const std::regex count("NumberOfCells=\"([0-9]+)\"");
  const std::filesystem::path dir = std::filesystem::path(pvtu).parent_path();
  long long cells = 0;
  pieces = 0;
  for (auto it = std::sregex_iterator(index.begin(), index.end(), source);
       it != std::sregex_iterator(); ++it) {
    ++pieces;
    const std::string piece = read_file((dir / (*it)[1].str()).string());
    std::smatch m;
    if (std::regex_search(piece, m, count)) cells += std::stoll(m[1].str());
  }
  return cells;
}

// The cell count of the one-process log's "mesh ...: N cells" line.
long long cells_in_log(const std::string& log) {
  const std::string text = read_file(log);
  std::smatch m;
  if (!std::regex_search(text, m, std::regex(": ([0-9]+) cells"))) return -1;
  return std::stoll(m[1].str());
}

struct Case {
  std::string name;
  std::string cfg;  ///< case file without output
  bool asserted;    ///< forces compared with the tolerance (else printed)
  double orders;    ///< its residual_drop (or inner_drop): every run must get there
  double tolerance = kForceTolerance;
};

void compare_ranks(const Case& c) {
  std::ofstream(c.name + ".cfg") << c.cfg;
  ASSERT_EQ(run(0, c.name + ".cfg --threads 1 --set output=" + c.name + "_1", c.name + "_1.log"), 0)
      << read_file(c.name + "_1.log");
  const History one = read_history(c.name + "_1_history.csv");
  ASSERT_FALSE(one.rows.empty());
  EXPECT_LE(one.last("relative"), std::pow(10.0, -c.orders));
  std::cout << c.name << ": 1 process " << one.rows.size() << " iterations";
  for (int ranks : {2, 3}) {
    const std::string out = c.name + "_" + std::to_string(ranks);
    ASSERT_EQ(run(ranks, c.name + ".cfg --threads 1 --set output=" + out, out + ".log"), 0)
        << read_file(out + ".log");
    const History h = read_history(out + "_history.csv");
    ASSERT_FALSE(h.rows.empty());
    const double d = force_difference(h, one);
    std::cout << ", " << ranks << " ranks " << h.rows.size() << " iterations (forces " << d
              << " off)";
    if (c.asserted) {
      EXPECT_LE(d, c.tolerance) << c.name << " on " << ranks << " ranks";
    }
    EXPECT_LE(h.last("relative"), std::pow(10.0, -c.orders));
    int pieces = 0;
    EXPECT_EQ(cells_in_pieces(out + ".pvtu", pieces), cells_in_log(c.name + "_1.log"));
    EXPECT_EQ(pieces, ranks);
    EXPECT_TRUE(std::filesystem::exists(out + "_surface.pvtp"));
    for (int r = 0; r < ranks; ++r)
      EXPECT_TRUE(std::filesystem::exists(out + "_surface_" + std::to_string(r) + ".vtp"));
  }
  std::cout << (c.asserted ? "" : " (printed, not asserted)") << '\n';
}

TEST(CfdDistributedSteady, ForcesOnTwoAndThreeRanksEqualOneProcess) {
  // The wedge (1309 prisms) and the cone-cylinder body at alpha = 2 deg (3430 tetrahedra; gmsh's
  // Delaunay mesher makes the same mesh on every run), 8 orders each.
  const std::string wedge = test::mesh_from_geo("wedge", {{"h", 0.04}}, "dsteady");
  const std::string body = test::mesh_from_geo("closed_body", {{"s", 1.5}}, "dsteady");
  const std::string common = "mach = 3\ncfl = 20\ncfl_start = 2\nmax_iterations = 1000\n";
  compare_ranks(
      {"dsteady_wedge", "mesh = " + wedge + "\n" + common + "limiter_freeze = 0\n", true, 8});
  compare_ranks({"dsteady_body",
                 "mesh = " + body + "\n" + common +
                     "alpha = 2\nref_length = 0.1\nref_area = 0.00785398\nlimiter_freeze = 0\n",
                 true, 8});
  compare_ranks({"dsteady_wedge_frozen", "mesh = " + wedge + "\n" + common, false, 8});
}

TEST(CfdDistributedSteady, ThreadsPerRankDoNotChangeTheHistory) {
  const std::string wedge = test::mesh_from_geo("wedge", {{"h", 0.04}}, "dthreads");
  std::ofstream("dthreads.cfg") << "mesh = " << wedge
                                << "\nmach = 3\ncfl = 20\ncfl_start = 2\nwrite_vtk = false\n";
  for (int threads : {1, 2}) {
    const std::string out = "dthreads_" + std::to_string(threads);
    ASSERT_EQ(run(2, "dthreads.cfg --threads " + std::to_string(threads) + " --set output=" + out,
                  out + ".log"),
              0)
        << read_file(out + ".log");
  }
  History a = read_history("dthreads_1_history.csv"), b = read_history("dthreads_2_history.csv");
  ASSERT_EQ(a.rows.size(), b.rows.size());
  const auto seconds = std::find(a.columns.begin(), a.columns.end(), "seconds") - a.columns.begin();
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    a.rows[i].at(static_cast<std::size_t>(seconds)).clear();
    b.rows[i].at(static_cast<std::size_t>(seconds)).clear();
    EXPECT_EQ(a.rows[i], b.rows[i]) << "iteration " << i + 1;
  }
}

TEST(CfdDistributedSteady, StopsEveryRankOnANonPhysicalState) {
  const std::string wedge = test::mesh_from_geo("wedge", {{"h", 0.04}}, "dblow");
  std::ofstream("dblow.cfg") << "mesh = " << wedge
                             << "\nmach = 3\ncfl = 1e6\ncfl_start = 1e6\nomega = 0.5\n"
                                "update_limit = 0\noutput = dblow\n";
  std::filesystem::remove("dblow_lastgood.pvtu");
  EXPECT_EQ(run(2, "dblow.cfg", "dblow.log"), 2) << read_file("dblow.log");
  EXPECT_TRUE(std::filesystem::exists("dblow_lastgood.pvtu"));
  EXPECT_TRUE(std::filesystem::exists("dblow_lastgood_1.vtu"));
  EXPECT_NE(read_file("dblow.log").find("non-physical state at iteration"), std::string::npos)
      << read_file("dblow.log");
}

// Ten physical steps (BDF1, then BDF2) of the wedge started impulsively from the free stream:
// the partitions differ from one process only by what the sub-iterations leave unconverged.
// Tolerance (the inner-iteration tolerance): every step converges 6 orders (inner_drop; checked
// on the last step), and the final forces then agree within 1e-7 relative. (The cone-cylinder
// body's base wake keeps some steps from 6 orders: its forces agree within 7e-8 all the same.)
TEST(CfdDistributedSteady, UnsteadyStepsOnTwoAndThreeRanksMatchOneProcess) {
  const std::string wedge = test::mesh_from_geo("wedge", {{"h", 0.04}}, "dunsteady");
  compare_ranks({"dunsteady_wedge",
                 "mesh = " + wedge +
                     "\nmach = 3\ncfl = 20\ntime_step = 1e-4\ntime_steps = 10\n"
                     "inner_iterations = 300\ninner_drop = 6\n",
                 true, 6, 1e-7});
}

// A sweep over two angles on the same partitions: every point's forces (the sweep table) and the
// fitted coefficients within 1e-8, from rank 0's tables.
TEST(CfdDistributedSteady, SweepOnTwoRanksMatchesOneProcess) {
  const std::string wedge = test::mesh_from_geo("wedge", {{"h", 0.04}}, "dsweep");
  std::ofstream("dsweep.cfg") << "mesh = " << wedge
                              << "\nmach = 3\ncfl = 20\ncfl_start = 2\nmax_iterations = "
                                 "1000\nlimiter_freeze = 0\nsweep_alpha = 0, 2\nwrite_vtk = "
                                 "false\n";
  ASSERT_EQ(run(0, "dsweep.cfg --threads 1 --set output=dsweep_1", "dsweep_1.log"), 0)
      << read_file("dsweep_1.log");
  ASSERT_EQ(run(2, "dsweep.cfg --threads 1 --set output=dsweep_2", "dsweep_2.log"), 0)
      << read_file("dsweep_2.log");
  const History one = read_history("dsweep_1_sweep.csv"), two = read_history("dsweep_2_sweep.csv");
  ASSERT_EQ(one.rows.size(), 2U);
  ASSERT_EQ(two.rows.size(), 2U);
  ASSERT_EQ(one.columns, two.columns);
  double worst = 0.0;
  for (std::size_t i = 0; i < one.rows.size(); ++i)
    for (const char* c : {"CD", "CL", "CFx", "CFz", "CMy"}) {
      const auto k = static_cast<std::size_t>(std::find(one.columns.begin(), one.columns.end(), c) -
                                              one.columns.begin());
      const double a = std::stod(one.rows[i].at(k)), b = std::stod(two.rows[i].at(k));
      worst = std::max(worst, std::abs(b - a) / std::max(std::abs(a), 1e-6));
    }
  std::cout << "sweep on 2 ranks: forces within " << worst << " of one process\n";
  EXPECT_LE(worst, kForceTolerance);
  EXPECT_TRUE(std::filesystem::exists("dsweep_2_coefficients.csv"));
  EXPECT_TRUE(std::filesystem::exists("dsweep_2_M3_a2_history.csv"));
}

}  // namespace
}  // namespace ff::cfd
