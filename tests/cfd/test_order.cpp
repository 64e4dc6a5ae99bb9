// Grid convergence in smooth flow: the supersonic vortex (isentropic flow between two arcs,
// exact solution), L2 density error on three meshes; the measured order must be close to 2.
#include <gtest/gtest.h>

#include <iostream>

#include <flexflight/cfd/solver.hpp>
#include "cfd_test_util.hpp"

namespace ff::cfd {
namespace {

constexpr double kRi = 1.0, kMi = 2.25, kGamma = 1.4;

// Exact state at x: rho_i = 1, c_i = 1 at the inner radius; velocity ~ 1/r, isentropic.
Vec5 exact_vortex(const Vec3& x) {
  const double r = x.head<2>().norm();
  const double rho = std::pow(1.0 + 0.5 * (kGamma - 1.0) * kMi * kMi * (1.0 - kRi * kRi / (r * r)),
                              1.0 / (kGamma - 1.0));
  const double u = kMi * kRi / r;
  Vec5 w;
  w << rho, -u * x[1] / r, u * x[0] / r, 0.0, std::pow(rho, kGamma) / kGamma;
  return w;
}

struct OrderRun {
  double error = 0.0;
  SteadyResult steady;
  int cells = 0;
};

OrderRun run_vortex(int n, bool limiter) {
  const std::string msh = test::mesh_from_geo("vortex", {{"n", n}}, "n" + std::to_string(n));
  const Mesh mesh = Mesh::read(msh);
  Gas gas;
  gas.gamma = kGamma;
  gas.R = 1.0;
  BoundaryConditions bc(mesh, gas, exact_vortex(Vec3(kRi, 0.0, 0.0)));
  bc.set_patch_state(mesh.patch_index("inlet"), exact_vortex);
  SpatialOptions sp;
  sp.limiter = limiter;
  SolverOptions so;
  so.cfl = 20.0;
  so.cfl_start = 2.0;
  so.max_iterations = 4000;
  ThreadPool pool(2);
  Solver solver(mesh, gas, bc, sp, so, pool);
  // Start from a uniform inflow state so that the residual has far to fall.
  solver.initialise([](const Vec3& x) {
    Vec5 w = exact_vortex(Vec3(1.2, 0.0, 0.0));
    const double r = x.head<2>().norm();
    const double u = w[2];
    w[1] = -u * x[1] / r;
    w[2] = u * x[0] / r;
    return w;
  });
  OrderRun out;
  out.cells = mesh.num_cells();
  out.steady = solver.run_steady();
  const StateField w = solver.primitive();
  double e2 = 0.0, vol = 0.0;
  for (int c = 0; c < mesh.num_cells(); ++c) {
    const double d = w[c][0] - exact_vortex(mesh.centroid[c])[0];
    e2 += d * d * mesh.volume[c];
    vol += mesh.volume[c];
  }
  out.error = std::sqrt(e2 / vol);
  return out;
}

void check_order(std::vector<int> ns, bool limiter, double low, double high) {
  std::vector<OrderRun> runs;
  for (int n : ns) {
    runs.push_back(run_vortex(n, limiter));
    std::cout << "vortex n=" << n << " cells=" << runs.back().cells << " L2(rho error) "
              << runs.back().error << ", residual drop " << runs.back().steady.orders_dropped
              << " in " << runs.back().steady.iterations << " iterations\n";
    EXPECT_TRUE(runs.back().steady.converged);
  }
  for (std::size_t k = 1; k < runs.size(); ++k) {
    const double order = std::log(runs[k - 1].error / runs[k].error) /
                         std::log(static_cast<double>(ns[k]) / ns[k - 1]);
    std::cout << "observed order " << ns[k - 1] << " -> " << ns[k] << ": " << order
              << (limiter ? " (Venkatakrishnan limiter)" : " (no limiter)") << '\n';
    if (k + 1 == runs.size()) {
      EXPECT_GT(order, low);
      EXPECT_LT(order, high);
    }
  }
}

TEST(CfdOrder, SupersonicVortexSecondOrder) { check_order({8, 16, 32}, false, 1.8, 2.3); }

}  // namespace
}  // namespace ff::cfd
