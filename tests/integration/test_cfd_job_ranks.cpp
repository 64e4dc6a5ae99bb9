// The Flow FMU's CFD as a separate MPI job (cfd_ranks = 2: flexflight-cfd --serve under mpirun,
// started by the FMU) against the solver inside the FMU (cfd_ranks = 1): 5 coupled steps of the
// ARL system (examples/arl_finner/arl_finner.ssp, RigidBody + Flow loaded by the `flexflight`
// command through the FMI C API) with model = cfd, 1 thread per rank in both runs, the flight of
// integration_cfd_free_flight (Mach 3, 1 deg pitch, 2500 rad/s spin).
//
// Mesh: the Flow FMU's default body on a sting (tests/integration/geo/flow_body_sting.geo, made
// by gmsh here): with a base, the base wake keeps the residual from falling much below 2 orders,
// and the comparison would measure where two unconverged iterations stand. First order; the
// steady solution converges 8 orders, and every step sub-iterates until its loads' estimated
// error is below kLoadTolerance = 1e-7 (cfd_inner_load_tolerance; both asserted through
// cfd_inner_used). The partitions (block-Jacobi LU-SGS across ranks) then differ from one
// process by what the sub-iterations leave: the forces, moments and the rigid body's motion
// must agree within kInnerIterationTolerance = 1e-6 (ten times the load tolerance) relative to
// the load's (the variable's) magnitude over the run.
#include <gtest/gtest.h>

#include "csv_columns.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

// The inner-iteration tolerance: relative difference allowed between cfd_ranks = 2 and 1.
constexpr double kInnerIterationTolerance = 1e-6;
constexpr int kInnerIterations = 500;    // at most, a step
constexpr double kLoadTolerance = 1e-7;  // a step ends at this estimated load error

using ff::testing::Columns;

std::string env(const char* name) {
  const char* v = std::getenv(name);
  if (v == nullptr) throw std::runtime_error(std::string(name) + " is not set (run through ctest)");
  return v;
}

Columns read_csv(const std::string& file) { return ff::testing::read_csv_columns(file); }

std::string make_mesh() {
  const std::string out = "flow_body_sting.msh";
  const std::string cmd = "'" + env("FF_GMSH") + "' -3 '" + env("FF_SOURCE_DIR") +
                          "/tests/integration/geo/flow_body_sting.geo' -format msh41 -o " + out +
                          " > " + out + ".log 2>&1";
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error(cmd + " failed");
  return (std::filesystem::current_path() / out).string();
}

// The 5-step flight with cfd_ranks = ranks; returns the wall time.
double flight(int ranks, const std::string& mesh, const std::string& csv) {
  std::ostringstream cmd;
  cmd << "'" << env("FF_FLEXFLIGHT") << "' run '" << env("FF_ARL_SSP") << "' --no-progress"
      << " --step 5e-5 --stop 2.5e-4 -o " << csv << " --set flow.x_cg=0.04 --set flow.x_ref=0.04"
      << " --set 'body.euler0[1]=0' --set 'body.euler0[2]=0.017453' --set 'body.euler0[3]=0'"
      << " --set 'body.omega_B0[1]=2500' --set 'body.omega_B0[2]=0' --set 'body.omega_B0[3]=0'"
      << " --set 'body.v_I0[1]=1020.88' --set 'body.v_I0[2]=0' --set 'body.v_I0[3]=0'"
      << " --set 'body.r_I0[1]=0' --set 'body.r_I0[2]=0' --set 'body.r_I0[3]=0'"
      << " --set flow.model=cfd --set flow.mesh_file=" << mesh << " --set flow.cfd_order=1"
      << " --set flow.cfd_cfl=20 --set flow.cfd_inner_iterations=" << kInnerIterations
      << " --set flow.cfd_inner_drop=99 --set flow.cfd_inner_load_tolerance=" << kLoadTolerance
      << " --set flow.cfd_steady_iterations=3000 --set flow.cfd_steady_drop=8"
      << " --set flow.cfd_threads=1"
      << " --set flow.cfd_ranks=" << ranks << " > " << csv << ".log 2>&1";
  const auto t0 = std::chrono::steady_clock::now();
  if (std::system(cmd.str().c_str()) != 0)
    throw std::runtime_error(cmd.str() + " failed (see " + csv + ".log)");
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

TEST(CfdJobRanks, TwoRanksMatchOneOverFiveCoupledSteps) {
  const std::string mesh = make_mesh();
  const double wall1 = flight(1, mesh, "ranks1.csv");
  const double wall2 = flight(2, mesh, "ranks2.csv");
  const Columns one = read_csv("ranks1.csv"), two = read_csv("ranks2.csv");
  ASSERT_EQ(one.at("time").size(), 6u);
  ASSERT_EQ(two.at("time").size(), 6u);
  // The steady solution (the first row: its iterations) and every step converged.
  std::printf("iterations (steady, then the steps): cfd_ranks = 1");
  for (double v : one.at("flow.cfd_inner_used")) std::printf(" %g", v);
  std::printf("; cfd_ranks = 2");
  for (double v : two.at("flow.cfd_inner_used")) std::printf(" %g", v);
  std::printf("\n");
  for (const Columns* run : {&one, &two}) {
    EXPECT_LT(run->at("flow.cfd_inner_used")[0], 3000) << "the steady solution did not converge";
    for (std::size_t k = 1; k < 6; ++k)
      EXPECT_LT(run->at("flow.cfd_inner_used")[k], kInnerIterations) << "step " << k;
  }
  std::printf("wall: cfd_ranks = 1 %.2f s, cfd_ranks = 2 %.2f s (with the job's start)\n", wall1,
              wall2);
  // Per group of variables (a vector), the largest difference over the run relative to the
  // group's largest magnitude.
  auto check = [&](const std::string& base, int n) {
    double scale = 0, diff = 0;
    for (int i = 1; i <= n; ++i) {
      const std::string name = base + "[" + std::to_string(i) + "]";
      for (std::size_t k = 0; k < 6; ++k) {
        scale = std::max(scale, std::abs(one.at(name)[k]));
        diff = std::max(diff, std::abs(two.at(name)[k] - one.at(name)[k]));
      }
    }
    std::printf("  %-14s largest |value| %.6e, largest difference %.3e (relative %.3e)\n",
                base.c_str(), scale, diff, diff / scale);
    EXPECT_GT(scale, 0.0) << base;
    EXPECT_LE(diff, kInnerIterationTolerance * scale) << base;
  };
  check("flow.F_B", 3);
  check("flow.M_B", 3);
  check("body.omega_B", 3);
  check("body.quat", 4);
}

}  // namespace
