// Time accuracy of the unsteady path (BDF2 dual time stepping): a density pulse carried by a
// uniform Mach 2 stream along a channel of hexahedra. The exact solution is the initial pulse
// shifted by u t (pressure and velocity stay uniform); on a mesh fine enough for the spatial error
// to be small, the error at a fixed time must fall by about 4 when the time step halves. And
// with sub-iterations stopped early, at a drop relative to their first residual: started from the
// previous step's solution they leave an error of O(dt) a step, O(1) over the steps; started from
// the linear extrapolation in time (SolverOptions::predictor = 1), O(dt^2) a step, O(dt) over
// the steps.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include <flexflight/cfd/solver.hpp>
#include "cfd_test_util.hpp"

namespace ff::cfd {
namespace {

constexpr double kGamma = 1.4, kSpeed = 2.0, kX0 = 0.6, kSigma = 0.1, kAmplitude = 0.3;

Vec5 exact_pulse(const Vec3& x, double t) {
  const double s = (x[0] - kX0 - kSpeed * t) / kSigma;
  Vec5 w;
  w << 1.0 + kAmplitude * std::exp(-s * s), kSpeed, 0.0, 0.0, 1.0 / kGamma;  // c = 1 outside
  return w;
}

/// L2 (cell average) density error at t_end after steps of end / steps, each sub-iterated until
/// the residual fell inner_drop orders.
double pulse_error(const Mesh& mesh, int steps, double end, double inner_drop = 9.0,
                   int predictor = 0) {
  Gas gas;
  gas.gamma = kGamma;
  gas.R = 1.0;
  BoundaryConditions bc(mesh, gas, exact_pulse(Vec3(-10.0, 0.0, 0.0), 0.0));
  SpatialOptions sp;
  sp.limiter = false;  // smooth flow
  SolverOptions so;
  so.cfl = 50.0;
  so.inner_iterations = 400;
  so.inner_drop = inner_drop;
  so.predictor = predictor;
  ThreadPool pool(2);
  Solver solver(mesh, gas, bc, sp, so, pool);
  solver.initialise([](const Vec3& x) { return exact_pulse(x, 0.0); });
  const double dt = end / steps;
  int inner = 0;
  for (int n = 0; n < steps; ++n) inner += solver.advance(dt);
  const StateField w = solver.primitive();
  double e2 = 0.0, v = 0.0;
  for (int c = 0; c < mesh.num_cells(); ++c) {
    const double d = w[c][0] - exact_pulse(mesh.centroid[c], solver.time())[0];
    e2 += d * d * mesh.volume[c];
    v += mesh.volume[c];
  }
  const double error = std::sqrt(e2 / v);
  std::cout << steps << " steps of " << dt << ", " << inner_drop << " orders, predictor "
            << predictor << " (convective CFL " << kSpeed * dt * mesh.num_cells() / 2.0
            << "): " << inner << " inner iterations, L2 density error " << error << '\n';
  return error;
}

TEST(CfdBdf2, PulseAdvectionIsSecondOrderInTime) {
  const Mesh mesh = Mesh::read(test::mesh_from_geo("channel", {{"n", 1000}, {"L", 2.0}}, "bdf2"));
  const double end = 0.25;  // the pulse moves 0.5, five widths, well clear of the ends
  // 80 and 160 steps: the pulse moves 1/16 and 1/32 of its width a step, in the asymptotic
  // range (20 and 40 steps give a ratio of 2.7, 40 and 80 of 3.6; the spatial error is far
  // below: 2000 cells change the errors by < 2 %).
  const double coarse = pulse_error(mesh, 80, end);
  const double fine = pulse_error(mesh, 160, end);
  const double order = std::log2(coarse / fine);
  std::cout << "BDF2: error ratio " << coarse / fine << ", observed order in time " << order
            << '\n';
  EXPECT_GT(order, 1.8);
  EXPECT_LT(order, 2.3);
  EXPECT_LT(fine, 0.02 * kAmplitude);  // and the solution is the right one
}

TEST(CfdBdf2, LinearPredictorCutsTheErrorOfLooselyConvergedSteps) {
  const Mesh mesh = Mesh::read(test::mesh_from_geo("channel", {{"n", 1000}, {"L", 2.0}}, "bdf2"));
  const double end = 0.25, drop = 1.0;  // one order a step
  const double coarse_previous = pulse_error(mesh, 80, end, drop, 0);
  const double fine_previous = pulse_error(mesh, 160, end, drop, 0);
  const double coarse = pulse_error(mesh, 80, end, drop, 1);
  const double fine = pulse_error(mesh, 160, end, drop, 1);
  const double previous = std::log2(coarse_previous / fine_previous);
  const double predicted = std::log2(coarse / fine);
  std::cout << drop << " order a step: error ratio " << coarse / coarse_previous << " and "
            << fine / fine_previous << " of the previous step's start; observed order in time "
            << previous << " from the previous step's solution, " << predicted
            << " from the linear extrapolation\n";
  // Measured: ratios 0.12 and 0.056, orders 0.40 and 1.48 (converged steps: 2).
  EXPECT_LT(coarse, 0.2 * coarse_previous);
  EXPECT_LT(fine, 0.2 * fine_previous);
  EXPECT_LT(previous, 1.0);
  EXPECT_GT(predicted, 1.2);
  // Converged steps do not depend on where their sub-iterations start.
  EXPECT_NEAR(pulse_error(mesh, 20, end, 9.0, 1), pulse_error(mesh, 20, end, 9.0, 0), 1e-9);
}

}  // namespace
}  // namespace ff::cfd
