// Mach 3 flow over 10 and 15 degree half-angle cones (axisymmetric wedge slice): surface
// pressure against the Taylor-Maccoll solution, integrated here; the 10 degree cone also on
// cone.geo's structured conical grid (structured = 1: hexahedra, prisms at the apex).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include <flexflight/cfd/solver.hpp>
#include "cfd_test_util.hpp"
#include "wall_pressure.hpp"

namespace ff::cfd {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

void check_cone(double cone_deg, double h, bool structured = false) {
  const double g = 1.4, m = 3.0;
  const test::ConeSolution ref = test::taylor_maccoll(m, cone_deg * kDeg, g);
  const std::string msh = test::mesh_from_geo(
      "cone",
      {{"h", h},
       {"cone", cone_deg},
       {"outer", ref.shock_angle / kDeg + 8.0},
       {"structured", structured ? 1.0 : 0.0}},
      "c" + std::to_string(static_cast<int>(cone_deg)) + (structured ? "s" : ""));
  const Mesh mesh = Mesh::read(msh);
  if (structured) {  // one layer of (L/h) x (rays) cells
    const double rays = std::round(
        (std::tan((ref.shock_angle / kDeg + 8.0) * kDeg) - std::tan(cone_deg * kDeg)) / h);
    EXPECT_EQ(mesh.num_cells(), static_cast<int>(std::round(1.0 / h) * rays));
  }
  Gas gas;
  gas.gamma = g;
  const Vec5 inf = freestream_primitive(gas, m, 0.0, 0.0, 101325.0, 288.15);
  BoundaryConditions bc(mesh, gas, inf);
  SpatialOptions sp;
  SolverOptions so;
  so.cfl = 20.0;
  so.cfl_start = 2.0;
  so.max_iterations = 3000;
  ThreadPool pool(2);
  Solver solver(mesh, gas, bc, sp, so, pool);
  solver.initialise(inf);
  const SteadyResult res = solver.run_steady();
  StateField r;
  solver.spatial().evaluate(solver.state(), r);
  // Mean surface pressure over the downstream half of the cone (the conical solution is
  // self-similar; the apex region is resolved by fewer cells per distance from the tip).
  const double pc = test::mean_wall_pressure(mesh, solver.spatial(), 0.5, 0.95) / inf[4];
  const double q = 0.5 * g * m * m;
  std::cout << "cone " << cone_deg << " deg, cells " << mesh.num_cells() << ": p_c/p_inf " << pc
            << " (Taylor-Maccoll " << ref.surface_pressure << ", error "
            << 100.0 * (pc / ref.surface_pressure - 1.0) << " %), Cp " << (pc - 1.0) / q << " ("
            << (ref.surface_pressure - 1.0) / q << ", error "
            << 100.0 * ((pc - 1.0) / (ref.surface_pressure - 1.0) - 1.0) << " %), TM shock angle "
            << ref.shock_angle / kDeg << " deg, residual drop " << res.orders_dropped << " in "
            << res.iterations << " iterations\n";
  EXPECT_NEAR(pc / ref.surface_pressure, 1.0, 0.01);
  EXPECT_TRUE(res.converged);
  EXPECT_GE(res.orders_dropped, 8.0);
}

TEST(CfdCone, TaylorMaccollMach3Cone10Degrees) { check_cone(10.0, 0.01); }
TEST(CfdCone, TaylorMaccollMach3Cone15Degrees) { check_cone(15.0, 0.01); }
TEST(CfdCone, TaylorMaccollMach3Cone10DegreesStructured) { check_cone(10.0, 0.01, true); }

}  // namespace
}  // namespace ff::cfd
