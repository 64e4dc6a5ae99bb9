// A uniformly translating mesh: the Mach 3 wedge moving at constant velocity V_g through air at
// V_inf + V_g (the same relative free stream) gives the fixed mesh's solution. Both start from
// the fixed mesh's steady solution and take the same BDF2 steps; the translating one must stay
// on the fixed one (Galilean invariance of the ALE scheme and the geometric conservation law),
// and both near the steady solution.
#include <gtest/gtest.h>

#include <iostream>

#include <flexflight/cfd/solver.hpp>
#include "cfd_test_util.hpp"

namespace ff::cfd {
namespace {

std::vector<double> wall_pressure(const Mesh& mesh, const SpatialOperator& sp) {
  const Patch& p = mesh.patches[static_cast<std::size_t>(mesh.patch_index("wall"))];
  std::vector<double> out;
  for (int f = p.first_face; f < p.first_face + p.num_faces; ++f)
    out.push_back(sp.boundary_pressure()[static_cast<std::size_t>(f - mesh.num_interior_faces())]);
  return out;
}

TEST(CfdAle, TranslatingMeshKeepsTheFixedMeshSteadySolution) {
  const std::string msh = test::mesh_from_geo("wedge", {{"h", 0.04}}, "translation");
  Gas gas;
  const Vec5 inf = freestream_primitive(gas, 3.0, 0.0, 0.0, 101325.0, 288.15);
  SolverOptions so;
  so.cfl = 20.0;
  so.cfl_start = 2.0;
  so.max_iterations = 3000;
  so.residual_drop = 10.0;
  so.inner_iterations = 30;
  so.inner_drop = 6.0;
  ThreadPool pool(2);
  // Fixed mesh, steady.
  const Mesh fixed_mesh = Mesh::read(msh);
  BoundaryConditions bc_fixed(fixed_mesh, gas, inf);
  Solver fixed(fixed_mesh, gas, bc_fixed, SpatialOptions{}, so, pool);
  fixed.initialise(inf);
  const SteadyResult steady = fixed.run_steady();
  ASSERT_TRUE(steady.converged);
  StateField r;
  fixed.spatial().evaluate(fixed.state(), r);
  const std::vector<double> p_fixed = wall_pressure(fixed_mesh, fixed.spatial());
  // Moving mesh at V_g (upstream and sideways), air at V_inf + V_g.
  const Vec3 vg(-0.5 * inf[1], 0.1 * inf[1], 0.0);
  Vec5 air = inf;
  air.segment<3>(1) += vg;
  Mesh mesh = Mesh::read(msh);
  const std::vector<Vec3> x0 = mesh.nodes;
  // The limiter's reference speed from the relative free stream (as on the fixed mesh).
  BoundaryConditions bc(mesh, gas, inf);
  Solver moving(mesh, gas, bc, SpatialOptions{}, so, pool);
  bc.set_freestream(air);
  const StateField w0 = fixed.primitive();
  moving.initialise([&](const Vec3&) { return Vec5::Zero().eval(); });
  for (int c = 0; c < mesh.num_cells(); ++c) {
    Vec5 w = w0[static_cast<std::size_t>(c)];
    w.segment<3>(1) += vg;
    moving.state()[static_cast<std::size_t>(c)] = gas.to_conservative(w);
  }
  // The same steps on the fixed mesh, from the same state.
  Solver still(fixed_mesh, gas, bc_fixed, SpatialOptions{}, so, pool);
  still.initialise([&](const Vec3&) { return Vec5::Zero().eval(); });
  still.state() = fixed.state();
  const double dt = 2e-4;
  const int steps = 10;
  for (int n = 1; n <= steps; ++n) {
    std::vector<Vec3> x = x0;
    for (Vec3& p : x) p += vg * (n * dt);
    moving.set_node_positions(std::move(x));
    moving.advance(dt);
    still.advance(dt);
  }
  moving.spatial().evaluate(moving.state(), r);
  const std::vector<double> p_moving = wall_pressure(mesh, moving.spatial());
  still.spatial().evaluate(still.state(), r);
  const std::vector<double> p_still = wall_pressure(fixed_mesh, still.spatial());
  double worst = 0.0, drift = 0.0;
  for (std::size_t k = 0; k < p_fixed.size(); ++k) {
    worst = std::max(worst, std::abs(p_moving[k] / p_still[k] - 1.0));
    drift = std::max(drift, std::abs(p_still[k] / p_fixed[k] - 1.0));
  }
  std::cout << mesh.num_cells() << " cells, mesh moved " << (vg * steps * dt).norm() << " m in "
            << steps << " BDF2 steps: largest relative difference of the wall pressure from "
            << "the same steps on the fixed mesh " << worst << ", of those from the steady "
            << "solution " << drift << '\n';
  // Measured 4.3e-15 (round-off) and 7.8e-6. The drift from the steady solution is the
  // limiter's: the steady run froze it after 4 orders, the time steps recompute it on the same
  // state; it is bounded at a few times its measured size.
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(drift, 5e-5);
}

}  // namespace
}  // namespace ff::cfd
