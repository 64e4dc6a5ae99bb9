// The flexflight-cfd command: a steady case, a sweep, and the exit on a non-physical state.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include "cfd_test_util.hpp"

namespace ff::cfd {
namespace {

int run(const std::string& args) {
  const std::string cmd = '"' + test::env("FF_CFD_EXE") + "\" " + args + " > command.log 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string first_line(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

TEST(CfdCommand, RunsASteadyCaseAndWritesItsFiles) {
  const std::string msh = test::mesh_from_geo("wedge", {{"h", 0.04}}, "cmd");
  std::ofstream("cmd_wedge.cfg") << "mesh = " << msh
                                 << "\nmach = 3\ncfl = 20\ncfl_start = 2\noutput = cmd_wedge\n";
  ASSERT_EQ(run("cmd_wedge.cfg --threads 2"), 0);
  EXPECT_EQ(
      first_line("cmd_wedge_history.csv").rfind("iteration,time_step,time,seconds,res_rho", 0), 0u);
  EXPECT_EQ(first_line("cmd_wedge.vtu"), "<?xml version=\"1.0\"?>");
  EXPECT_EQ(first_line("cmd_wedge_surface.vtp"), "<?xml version=\"1.0\"?>");
}

TEST(CfdCommand, SweepWritesTheCoefficientTable) {
  const std::string msh = test::mesh_from_geo("cone", {{"h", 0.04}}, "cmd");
  std::ofstream("cmd_sweep.cfg")
      << "mesh = " << msh
      << "\ncfl = 20\ncfl_start = 2\nwrite_vtk = false\nresidual_drop = 5\n"
         "sweep_mach = 3 2.5\nsweep_alpha = 0 1\noutput = cmd_sweep\n";
  ASSERT_EQ(run("cmd_sweep.cfg"), 0);
  std::ifstream in("cmd_sweep_coefficients.csv");
  std::string header, row1, row2;
  while (std::getline(in, header) && header.rfind('#', 0) == 0) {
  }
  std::getline(in, row1);
  std::getline(in, row2);
  EXPECT_EQ(header, "mach,CX0,CX2,CNa,Cma,CN2,Cm2,Cmq,Clp,Cld,CNpa,Cmpa,xcp");
  EXPECT_EQ(row1.rfind("2.5,", 0), 0u);
  EXPECT_EQ(row2.rfind("3,", 0), 0u);
  EXPECT_EQ(first_line("cmd_sweep_sweep.csv").rfind("mach,alpha_deg", 0), 0u);
}

TEST(CfdCommand, StopsOnANonPhysicalStateWithExitCode2) {
  const std::string msh = test::mesh_from_geo("wedge", {{"h", 0.04}}, "cmdblow");
  std::ofstream("cmd_blow.cfg") << "mesh = " << msh
                                << "\nmach = 3\ncfl = 1e6\ncfl_start = 1e6\nomega = "
                                   "0.5\nupdate_limit = 0\noutput = cmd_blow\n";
  std::filesystem::remove("cmd_blow_lastgood.vtu");
  EXPECT_EQ(run("cmd_blow.cfg"), 2);
  EXPECT_TRUE(std::filesystem::exists("cmd_blow_lastgood.vtu"));
  std::ifstream log("command.log");
  std::stringstream ss;
  ss << log.rdbuf();
  EXPECT_NE(ss.str().find("non-physical state at iteration"), std::string::npos) << ss.str();
}

std::string command_log() {
  std::ifstream log("command.log");
  std::stringstream ss;
  ss << log.rdbuf();
  return ss.str();
}

TEST(CfdCommand, WarnsOfLeastSquaresAtSecondOrderOnTetrahedra) {
  // Tetrahedral mesh: a warning with least squares at second order, none with the default
  // (node-based Green-Gauss), Green-Gauss or at first order; the prism wedge mesh of the first
  // test gets none with least squares.
  const std::string tets = test::mesh_from_geo("closed_body", {{"s", 2.0}}, "cmdwarn");
  const std::string warning = "warning: second order with least-squares gradients";
  for (const auto& [extra, warned] : std::vector<std::pair<std::string, bool>>{
           {"gradient = least_squares\n", true},
           {"", false},
           {"gradient = green_gauss\n", false},
           {"gradient = least_squares\norder = 1\n", false}}) {
    std::ofstream("cmd_warn.cfg") << "mesh = " << tets << "\n"
                                  << extra
                                  << "mach = 3\nmax_iterations = 2\nwrite_vtk = false\n"
                                     "bc.wall = farfield\noutput = cmd_warn\n";
    ASSERT_EQ(run("cmd_warn.cfg"), 0) << command_log();
    EXPECT_EQ(command_log().find(warning) != std::string::npos, warned) << extra << command_log();
  }
  const std::string prisms = test::mesh_from_geo("wedge", {{"h", 0.04}}, "cmdwarn");
  std::ofstream("cmd_warn.cfg")
      << "mesh = " << prisms
      << "\ngradient = least_squares\nmach = 3\nmax_iterations = 2\nwrite_vtk = false\n"
         "output = cmd_warn\n";
  ASSERT_EQ(run("cmd_warn.cfg"), 0) << command_log();
  EXPECT_EQ(command_log().find(warning), std::string::npos) << command_log();
}

TEST(CfdCommand, RefusesUnknownKeys) {
  std::ofstream("cmd_typo.cfg") << "mesh = none.msh\nmahc = 3\n";
  EXPECT_EQ(run("cmd_typo.cfg"), 1);
}

TEST(CfdCommand, NamesTheWordsOfAKeyThatTakesTwo) {
  std::ofstream("cmd_predictor.cfg") << "mesh = none.msh\nmach = 3\npredictor = quadratic\n";
  EXPECT_EQ(run("cmd_predictor.cfg"), 1);
  EXPECT_NE(command_log().find("predictor must be previous or linear"), std::string::npos)
      << command_log();
}

}  // namespace
}  // namespace ff::cfd
