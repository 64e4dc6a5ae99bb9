// LoadConvergence: the error estimate of linearly converging loads against sequences whose
// limit is known.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <flexflight/cfd_flow/load_convergence.hpp>

namespace ff::flow {
namespace {

const Eigen::Vector3d kForce(-120.0, 3.0, 45.0);  // N
const Eigen::Vector3d kMoment(0.02, -1.5, 0.4);   // N m

// Loads approaching the limit geometrically, L_k = L + c rho^k: the estimate is the true
// relative error of the force, |F_k - F| / |F_k|, from the fifth sub-iteration on (four
// changes; the moment's and Q's relative changes are made smaller than the force's).
TEST(LoadConvergence, GeometricSequenceGivesTheTrueError) {
  for (const double rho : {0.3, 0.8, 0.97}) {
    LoadConvergence c(0.1, 0.01);
    const Eigen::Vector3d df(4.0, -2.0, 1.0), dm(0.001, 0.002, -0.001);
    Eigen::VectorXd q(2), dq(2);
    q << 7.0, -3.0;
    dq << 0.01, 0.02;
    for (int k = 0; k < 12; ++k) {
      const double r = std::pow(rho, k);
      const Eigen::Vector3d f = kForce + r * df;
      const double e = c.add(f, kMoment + r * dm, q + r * dq);
      if (k < 4) {
        EXPECT_TRUE(std::isinf(e)) << "k = " << k;
        continue;
      }
      const double truth = (r * df).norm() / f.norm();
      EXPECT_NEAR(e, truth, 1e-9 * truth) << "rho = " << rho << ", k = " << k;
    }
  }
}

// A limit cycle (period 2) or growth never counts as converged, nor does a contraction that
// grew once within the window; identical loads do; start() forgets the previous step.
TEST(LoadConvergence, CyclesAreNotConverged) {
  LoadConvergence c(0.1, 0.0);
  const Eigen::VectorXd none;
  for (int k = 0; k < 6; ++k)
    EXPECT_TRUE(std::isinf(c.add(kForce * (1.0 + 1e-5 * (k % 2)), kMoment, none)));
  c.start();
  for (int k = 0; k < 4; ++k) c.add(kForce * (1.0 + 1e-6 * std::pow(2.0, k)), kMoment, none);
  EXPECT_TRUE(std::isinf(c.error()));
  c.start();
  EXPECT_TRUE(std::isinf(c.error()));
  // Changes 1e-3, 1e-4, 2e-4 (grew), 2e-5, 2e-6: infinite while the growth is in the window.
  const double changes[] = {1e-3, 1e-4, 2e-4, 2e-5, 2e-6, 2e-7, 2e-8};
  double f = 1.0;
  c.add(kForce, kMoment, none);
  for (int j = 0; j < 7; ++j) {
    f += changes[j];
    const double e = c.add(kForce * f, kMoment, none);
    if (j < 5) {
      EXPECT_TRUE(std::isinf(e)) << "change " << j;
    } else {
      EXPECT_NEAR(e, changes[j] / f * 0.1 / 0.9, 1e-6 * e) << "change " << j;
    }
  }
  c.start();
  for (int k = 0; k < 5; ++k) c.add(kForce, kMoment, none);
  EXPECT_EQ(c.error(), 0.0);
}

// A vanishing moment (alpha = 0) whose round-off flips sign is measured against |F| times the
// moment arm, so it does not look like a change of order 1.
TEST(LoadConvergence, AVanishingMomentDoesNotDominate) {
  LoadConvergence c(0.1, 0.0);
  const Eigen::VectorXd none;
  for (int k = 0; k < 8; ++k) {
    const double r = std::pow(0.5, k);
    c.add(kForce * (1.0 + 1e-3 * r), Eigen::Vector3d(0.0, 1e-14 * (k % 2 ? 1 : -1), 0.0), none);
  }
  EXPECT_LT(c.error(), 1e-5);
  EXPECT_THROW(LoadConvergence(0.0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace ff::flow
