// Moving-mesh (ALE) solver: swept volumes close every cell's volume change, free stream kept to
// round-off under rigid motion (ff_mesh_motion's RigidMotion) plus a smooth interior deformation
// over BDF2 steps, and lost when the grid speeds come from node velocities instead (GCL broken).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include <flexflight/cfd/solver.hpp>
#include <flexflight/motion/rigid_motion.hpp>
#include "cfd_test_util.hpp"

namespace ff::cfd {
namespace {

constexpr double kPeriod = 0.004;  // s, of the motion
constexpr double kDt = 2e-4;       // s, physical step

// Reference nodes deformed smoothly (box [0,2]x[0,1]x[0,2]) and placed by a rigid pose at t.
std::vector<Vec3> nodes_at(const std::vector<Vec3>& ref, double t) {
  const double pi = std::numbers::pi;
  const double s = 2.0 * pi * t / kPeriod;
  std::vector<Vec3> deformed(ref.size());
  for (std::size_t i = 0; i < ref.size(); ++i) {
    const Vec3& x = ref[i];
    const double bump = std::sin(0.5 * pi * x[0]) * std::sin(pi * x[1]) * std::sin(0.5 * pi * x[2]);
    deformed[i] =
        x + 0.06 * bump * Vec3(std::sin(s), 0.5 * std::sin(2.0 * s), 0.7 * std::cos(s) - 0.7);
  }
  motion::BodyPlacement placement;
  placement.cg_mesh = Vec3(1.0, 0.5, 1.0);
  const motion::RigidMotion rigid(placement);
  motion::RigidPose pose;
  pose.r_I = Vec3(1.0 + 0.3 * std::sin(s), 0.5 - 0.2 * (1.0 - std::cos(s)), 1.0 + 0.1 * s);
  const double angle = 0.25 * std::sin(s);
  const Vec3 axis = Vec3(1.0, 2.0, 3.0).normalized();
  pose.quat << std::cos(0.5 * angle), std::sin(0.5 * angle) * axis;
  std::vector<Vec3> positions, velocities;
  rigid.place(pose, deformed, nullptr, positions, velocities);
  return positions;
}

double max_deviation(const Solver& s, const Gas& gas, const Vec5& inf) {
  double worst = 0.0;
  const Vec5 u = gas.to_conservative(inf);
  for (const Vec5& x : s.state())
    worst =
        std::max(worst, ((x - u).cwiseQuotient(u.cwiseAbs().cwiseMax(u[0]))).cwiseAbs().maxCoeff());
  return worst;
}

// Largest deviation from the free stream over `steps` BDF2 steps of the moving hybrid mesh.
double moving_free_stream(double mach, int order, GridFlux mode, int steps,
                          double& smallest_volume_ratio) {
  Mesh mesh = Mesh::read(test::mesh_from_geo("hybrid", {{"h", 0.25}}, "ale"));
  const std::vector<Vec3> ref = mesh.nodes;
  const std::vector<double> v0 = mesh.volume;
  Gas gas;
  const Vec5 inf = freestream_primitive(gas, mach, 0.2, 0.1, 101325.0, 288.15);
  BoundaryConditions bc(mesh, gas, inf);
  ThreadPool pool(2);
  SolverOptions so;
  so.inner_iterations = 15;
  so.inner_drop = 100.0;  // every inner iteration
  so.grid_flux = mode;
  SpatialOptions sp;
  sp.order = order;
  Solver solver(mesh, gas, bc, sp, so, pool);
  solver.initialise(inf);
  double worst = 0.0;
  smallest_volume_ratio = 1e300;
  for (int n = 1; n <= steps; ++n) {
    solver.set_node_positions(nodes_at(ref, n * kDt));
    solver.advance(kDt);
    worst = std::max(worst, max_deviation(solver, gas, inf));
    for (int c = 0; c < mesh.num_cells(); ++c)
      smallest_volume_ratio = std::min(smallest_volume_ratio, mesh.volume[c] / v0[c]);
  }
  return worst;
}

TEST(CfdAle, SweptVolumesCloseEveryCell) {
  Mesh mesh = Mesh::read(test::mesh_from_geo("hybrid", {{"h", 0.25}}, "swept"));
  const std::vector<Vec3> x0 = nodes_at(mesh.nodes, 0.0), x1 = nodes_at(mesh.nodes, 3e-3);
  update_mesh_geometry(mesh, x0);
  const std::vector<double> v0 = mesh.volume;
  std::vector<double> sum(v0.size(), 0.0);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const double dv = face_swept_volume(mesh, f, x0, x1);
    sum[static_cast<std::size_t>(mesh.face_owner[f])] += dv;
    if (mesh.face_neighbour[f] >= 0) sum[static_cast<std::size_t>(mesh.face_neighbour[f])] -= dv;
  }
  update_mesh_geometry(mesh, x1);
  double worst = 0.0, change = 0.0;
  for (int c = 0; c < mesh.num_cells(); ++c) {
    worst = std::max(worst, std::abs(mesh.volume[c] - v0[c] - sum[c]) / v0[c]);
    change = std::max(change, std::abs(mesh.volume[c] / v0[c] - 1.0));
  }
  std::cout << mesh.num_cells() << " cells: largest volume change " << change
            << ", largest |dV - sum of swept volumes| / V " << worst << '\n';
  EXPECT_GT(change, 1e-3);
  EXPECT_LT(worst, 1e-13);
}

// First order: round-off (1e-12). Second order: 1e-10, because the second-order BDF2 scheme
// amplifies round-off by itself, on the fixed mesh too (measured on this mesh and step, fixed:
// 8e-13 after 12 steps, 2e-12 with 60 inner iterations; larger physical steps grow faster).
TEST(CfdAle, FreeStreamIsPreservedUnderRigidMotionAndDeformation) {
  for (int order : {1, 2})
    for (double mach : {0.6, 2.0}) {
      double vmin = 0.0;
      const double d = moving_free_stream(mach, order, GridFlux::SweptVolume, 12, vmin);
      std::cout << "order " << order << ", Mach " << mach
                << ", swept-volume grid fluxes: largest relative deviation from the free stream "
                << "over 12 BDF2 steps " << d << " (smallest V/V0 " << vmin << ")\n";
      EXPECT_LT(vmin, 0.97);  // the cells really deform
      EXPECT_LT(d, order == 1 ? 1e-12 : 1e-10);
    }
}

TEST(CfdAle, FreeStreamIsLostWithoutTheGeometricConservationLaw) {
  double vmin = 0.0;
  const double d = moving_free_stream(0.6, 1, GridFlux::NodeVelocity, 12, vmin);
  std::cout << "Mach 0.6, node-velocity grid speeds (GCL not satisfied): largest relative "
            << "deviation from the free stream over 12 BDF2 steps " << d << '\n';
  EXPECT_GT(d, 1e-6);
}

}  // namespace
}  // namespace ff::cfd
