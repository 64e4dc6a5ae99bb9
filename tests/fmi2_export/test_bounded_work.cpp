// Bounded work and finite outputs in the shipped FMUs (issue 19, item 4):
// counts without an upper bound are refused when set, a moment that would
// spin RigidBody through more than 1e4 rad in one step is refused at once
// (it took 4.8 s per 1e-4 s step at |M_B| = 1e20), and a strongly
// over-damped Modal mode stays finite (inf * 0 = NaN with fmi2OK before).
#include "fmu_testing.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>

using ff::master::FmuCallError;
using ff::master::FmuInstance;
using ff::master::ImportedFmu;

TEST(BoundedWork, UnboundedCountsAreRefusedWhenSet) {
  ff::testing::LogCapture log;
  const ImportedFmu flow(ff::testing::fmu_path("Flow")), rb(ff::testing::fmu_path("RigidBody"));
  FmuInstance f(flow, "flow", log.sink()), r(rb, "rb", log.sink());
  const int huge = std::numeric_limits<int>::max();
  EXPECT_THROW(f.set_integer(f.vr("body_strips"), huge), FmuCallError);
  EXPECT_TRUE(log.contains("'body_strips' = 2147483647 is out of its range"));
  EXPECT_THROW(f.set_integer(f.vr("fin_strips"), huge), FmuCallError);
  EXPECT_THROW(r.set_integer(r.vr("max_steps"), huge), FmuCallError);
  EXPECT_TRUE(log.contains("'max_steps' = 2147483647 is out of its range"));
}

TEST(BoundedWork, HugeMomentIsRefusedAtOnce) {
  ff::testing::LogCapture log;
  const ImportedFmu rb(ff::testing::fmu_path("RigidBody"));
  FmuInstance r(rb, "rb", log.sink());
  ff::testing::initialize(r);
  r.set_real("M_B[2]", 1e20);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_THROW(r.do_step(0.0, 1e-4), FmuCallError);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("[measured] RigidBody doStep with |M_B| = 1e20, h = 1e-4 s: refused in %.4f s\n", s);
  EXPECT_TRUE(log.contains("would turn the body by"));
  EXPECT_LT(s, 1.0);
}

TEST(BoundedWork, StronglyOverDampedModalModeStaysFinite) {
  const ImportedFmu modal(ff::testing::fmu_path("Modal"));
  FmuInstance m(modal, "modal");
  m.set_integer(m.vr("n_modes"), 1);
  m.set_boolean(m.vr("file_damping"), false);
  m.set_real("damping_ratio[1]", 50.0);  // mu h = omega sqrt(zeta^2 - 1) h >> 710 below
  m.set_real("q0[1]", 1e-3);
  ff::testing::initialize(m);
  m.set_real("modal.Q[1]", 10.0);
  EXPECT_EQ(m.do_step(0.0, 1.0), fmi2OK);
  const double q = m.get_real("modal.q[1]"), qdot = m.get_real("modal.qdot[1]");
  EXPECT_TRUE(std::isfinite(q) && std::isfinite(qdot)) << q << " " << qdot;
}
