// Mach 3 flow over a 10 degree ramp: shock angle and pressure ratio against the theta-beta-M
// relation, and the residual drop of the steady solution.
#include <gtest/gtest.h>

#include <iostream>

#include <flexflight/cfd/solver.hpp>
#include "cfd_test_util.hpp"

namespace ff::cfd {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct WedgeMeasurement {
  double shock_angle = 0.0;  ///< rad
  double pressure_ratio = 0.0;
  SteadyResult steady;
  int cells = 0;
};

WedgeMeasurement run_wedge(double h, double thickness, int order) {
  const std::string msh = test::mesh_from_geo("wedge", {{"h", h}}, "h" + std::to_string(h));
  const Mesh mesh = Mesh::read(msh);
  Gas gas;
  const Vec5 inf = freestream_primitive(gas, 3.0, 0.0, 0.0, 101325.0, 288.15);
  BoundaryConditions bc(mesh, gas, inf);
  SpatialOptions sp;
  sp.order = order;
  SolverOptions so;
  so.cfl = 20.0;
  so.cfl_start = 2.0;
  so.cfl_ramp_iterations = 50;
  so.max_iterations = 3000;
  so.residual_drop = 8.0;
  ThreadPool pool(2);
  Solver solver(mesh, gas, bc, sp, so, pool);
  solver.initialise(inf);
  WedgeMeasurement out;
  out.cells = mesh.num_cells();
  out.steady = solver.run_steady();
  StateField r;
  solver.spatial().evaluate(solver.state(), r);
  const StateField w = solver.primitive();
  const double theta = 10.0 * kDeg;
  const double r1 = 0.4, r2 = 0.9;  // annulus about the ramp corner, clear of the apex
  // Post-shock pressure: the mean wall pressure on the ramp within the annulus.
  const int wall = mesh.patch_index("wall");
  const Patch& pw = mesh.patches[static_cast<std::size_t>(wall)];
  double psum = 0.0, asum = 0.0;
  for (int f = pw.first_face; f < pw.first_face + pw.num_faces; ++f) {
    const double rr = mesh.face_centroid[f].head<2>().norm();
    if (rr < r1 || rr > r2) continue;
    psum += solver.spatial()
                .boundary_pressure()[static_cast<std::size_t>(f - mesh.num_interior_faces())] *
            mesh.face_area[f];
    asum += mesh.face_area[f];
  }
  const double p1 = inf[4], p2 = psum / asum;
  out.pressure_ratio = p2 / p1;
  // Shock angle: the sharp jump of equal pressure excess over the annulus sector,
  // integral (p - p1) dA = (p2 - p1) (beta - theta) (r2^2 - r1^2) / 2.
  double excess = 0.0;
  for (int c = 0; c < mesh.num_cells(); ++c) {
    const double rr = mesh.centroid[c].head<2>().norm();
    if (rr < r1 || rr > r2) continue;
    excess += (w[c][4] - p1) * mesh.volume[c] / thickness;
  }
  out.shock_angle = theta + 2.0 * excess / ((p2 - p1) * (r2 * r2 - r1 * r1));
  return out;
}

void check_wedge(double h, double tolerance) {
  const double g = 1.4, m = 3.0, theta = 10.0 * kDeg;
  const double beta_ref = test::weak_shock_angle(m, theta, g);
  const double ratio_ref = test::shock_pressure_ratio(m * std::sin(beta_ref), g);
  const WedgeMeasurement got = run_wedge(h, 0.02, 2);
  std::cout << "wedge h=" << h << " cells=" << got.cells << ": beta " << got.shock_angle / kDeg
            << " deg (theta-beta-M " << beta_ref / kDeg << ", error "
            << 100.0 * (got.shock_angle / beta_ref - 1.0) << " %), p2/p1 " << got.pressure_ratio
            << " (" << ratio_ref << ", error " << 100.0 * (got.pressure_ratio / ratio_ref - 1.0)
            << " %), residual drop " << got.steady.orders_dropped << " in " << got.steady.iterations
            << " iterations\n";
  EXPECT_NEAR(got.shock_angle / beta_ref, 1.0, tolerance);
  EXPECT_NEAR(got.pressure_ratio / ratio_ref, 1.0, tolerance);
  EXPECT_TRUE(got.steady.converged);
  EXPECT_GE(got.steady.orders_dropped, 8.0);
}

TEST(CfdWedge, ObliqueShockMach3Ramp10Degrees) { check_wedge(0.01, 0.01); }

}  // namespace
}  // namespace ff::cfd
