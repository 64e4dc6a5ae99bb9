// The residual of a given non-uniform state on a METIS partition (mpirun with 1, 2, 3 ranks)
// against the same residual on the whole mesh in one process, cell by cell by global cell
// number: the wedge (prisms; wall, symmetry, inlet, outlet, far field), the cone-cylinder body
// (tetrahedra, curved wall, subsonic far field) and the hybrid box (all four cell types), at
// second order with each gradient, with and without the limiter, with cells held at first
// order, AUSM+-up, and first order. Two evaluations each: the second reconstructs the wall
// faces' states with the lagged (exchanged) gradients of the first.
//
// Tolerance: |R_N - R_1| <= 1e-13 max(|R_1|, 1e-6 max_cells |R_1|) for every own cell and
// component (the floor: cells whose residual nearly vanishes, where round-off of the flux sum
// would set the scale); the construction makes the difference 0 (printed).
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <iostream>
#include <string>

#include <flexflight/cfd/forces.hpp>
#include <flexflight/cfd/mpi_coupling.hpp>
#include <flexflight/cfd/spatial_operator.hpp>
#include "mpi_test_util.hpp"

namespace ff::cfd {
namespace {

constexpr double kTolerance = 1e-13;

struct Variant {
  const char* name;
  SpatialOptions options;
  bool holds = false;  ///< cells with global number % 7 == 3 held at first order
};

std::vector<Variant> variants() {
  std::vector<Variant> v;
  SpatialOptions base;
  v.push_back({"node Green-Gauss + limiter (defaults)", base});
  v.push_back({"defaults, first-order holds", base, true});
  SpatialOptions ls = base;
  ls.gradient = GradientMethod::LeastSquares;
  v.push_back({"least squares + limiter", ls});
  SpatialOptions gg = base;
  gg.gradient = GradientMethod::GreenGauss;
  gg.limiter = false;
  v.push_back({"face Green-Gauss, no limiter", gg});
  SpatialOptions up = base;
  up.flux = FluxScheme::AusmPlusUp;
  up.limiter_node_bounds = false;
  v.push_back({"AUSM+-up, limiter without node bounds", up});
  SpatialOptions first = base;
  first.order = 1;
  v.push_back({"first order", first});
  return v;
}

// A smooth, non-uniform state with a jump across an oblique plane (so that the limiter acts).
Vec5 state_at(const Vec3& x, const Vec5& inf) {
  Vec5 w = inf;
  const double s =
      std::sin(7.0 * x.x() + 0.3) * std::cos(5.0 * x.y() - 0.2) + 0.5 * std::sin(3.0 * x.z() + 1.1);
  w[0] *= 1.0 + 0.2 * s;
  w[1] *= 1.0 + 0.1 * std::cos(4.0 * x.y());
  w[2] += 0.1 * inf[1] * std::sin(6.0 * x.x() + 2.0 * x.z());
  w[3] += 0.05 * inf[1] * std::cos(3.0 * x.x() - x.y());
  w[4] *= 1.0 + 0.3 * s * s;
  if (x.x() + 0.4 * x.y() - 0.2 * x.z() > 0.35) {
    w[0] *= 1.6;
    w[4] *= 2.2;
    w[1] *= 0.8;
  }
  return w;
}

struct Difference {
  double largest = 0.0;  ///< relative, as in the tolerance
  double cells = 0, identical = 0, outside = 0;
};

Difference compare(const StateField& part, const Subdomain& sub, const StateField& whole) {
  Vec5 scale = Vec5::Zero();
  for (const Vec5& r : whole) scale = scale.cwiseMax(r.cwiseAbs());
  Difference d;
  for (int c = 0; c < sub.owned; ++c) {
    const Vec5& a = part[c];
    const Vec5& b = whole[static_cast<std::size_t>(sub.mesh.global_cell[c])];
    bool same = true;
    for (int k = 0; k < 5; ++k) {
      const double rel = std::abs(a[k] - b[k]) / std::max(std::abs(b[k]), 1e-6 * scale[k]);
      d.largest = std::max(d.largest, rel);
      d.outside += rel <= kTolerance ? 0 : 1;
      same = same && a[k] == b[k];
    }
    d.cells += 1;
    d.identical += same ? 1 : 0;
  }
  return d;
}

void check_mesh(const char* geo, const std::map<std::string, double>& numbers, double mach,
                double alpha) {
  const int rank = test::mpi_rank(), size = test::mpi_size();
  const Mesh whole =
      test::read_whole_mesh(geo, numbers, std::string("residual_np") + std::to_string(size));
  const Subdomain sub = test::my_partition(whole);
  MpiCoupling coupling(MPI_COMM_WORLD, sub);
  const Gas gas;
  const Vec5 inf = freestream_primitive(gas, mach, alpha, 0.0, 101325.0, 288.15);
  const double q_inf = 0.5 * inf[0] * inf.segment<3>(1).squaredNorm();
  auto initial = [&](const Mesh& m) {
    StateField u(static_cast<std::size_t>(m.num_cells()));
    for (int c = 0; c < m.num_cells(); ++c)
      u[c] = gas.to_conservative(state_at(m.centroid[c], inf));
    return u;
  };
  const StateField u_whole = initial(whole);
  StateField u_part = initial(sub.mesh);
  // The halo's state comes from its owners, as in the solver.
  const HaloField state[] = {halo_field(u_part)};
  coupling.exchange(state);
  ThreadPool pool(1);
  BoundaryConditions bc_whole(whole, gas, inf), bc_part(sub.mesh, gas, inf);
  for (const Variant& v : variants()) {
    SpatialOperator serial(whole, gas, bc_whole, v.options, pool);
    SpatialOperator parted(sub.mesh, gas, bc_part, v.options, pool);
    parted.set_coupling(&coupling);
    if (v.holds) {
      for (int c = 0; c < whole.num_cells(); ++c)
        if (c % 7 == 3) serial.hold_first_order(c, 1000);
      for (int c = 0; c < sub.mesh.num_cells(); ++c)
        if (sub.mesh.global_cell[c] % 7 == 3) parted.hold_first_order(c, 1000);
    }
    for (int evaluation = 1; evaluation <= 2; ++evaluation) {
      StateField r_whole, r_part;
      serial.evaluate(u_whole, r_whole);
      parted.evaluate(u_part, r_part);
      Difference d = compare(r_part, sub, r_whole);
      // The LU-SGS diagonal's spectral radii, and the wall loads.
      std::vector<double> lw(serial.cell_spectral_radius()), lp(parted.cell_spectral_radius());
      double lambda_diff = 0.0;
      for (int c = 0; c < sub.owned; ++c)
        lambda_diff = std::max(
            lambda_diff, std::abs(lp[c] - lw[static_cast<std::size_t>(sub.mesh.global_cell[c])]) /
                             lw[static_cast<std::size_t>(sub.mesh.global_cell[c])]);
      const ReferenceValues ref;
      const ForceCoefficients fw =
          integrate_forces(whole, serial.boundary_pressure(), inf[4], q_inf, alpha, 0.0, ref);
      const ForceCoefficients fp = integrate_forces(sub.mesh, parted.boundary_pressure(), inf[4],
                                                    q_inf, alpha, 0.0, ref, coupling);
      const double force_diff = (fp.force - fw.force).norm() / std::max(fw.force.norm(), 1e-300);
      double counts[4] = {d.cells, d.identical, d.outside, 0.0};
      coupling.sum(std::span<double>(counts, 3));
      double worst[2] = {d.largest, lambda_diff};
      MPI_Allreduce(MPI_IN_PLACE, worst, 2, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
      if (rank == 0)
        std::cout << geo << " (" << whole.num_cells() << " cells), " << size << " ranks, " << v.name
                  << ", evaluation " << evaluation << ": largest relative difference " << worst[0]
                  << ", " << counts[1] << " of " << counts[0]
                  << " cells bit-identical; spectral radius " << worst[1] << ", wall force "
                  << force_diff << '\n';
      EXPECT_EQ(counts[0], whole.num_cells());
      EXPECT_EQ(counts[2], 0.0) << geo << ", " << v.name << ", evaluation " << evaluation;
      EXPECT_LE(worst[0], kTolerance);
      EXPECT_LE(worst[1], kTolerance);
      EXPECT_LE(force_diff, 1e-12);  // the same faces, summed in another order
    }
  }
}

TEST(CfdDistributedResidual, WedgeEqualsTheWholeMesh) {
  check_mesh("wedge", {{"h", 0.04}}, 3.0, 0.0);
}

TEST(CfdDistributedResidual, ConeCylinderEqualsTheWholeMesh) {
  check_mesh("closed_body", {{"s", 2.0}}, 0.8, 0.05);
}

TEST(CfdDistributedResidual, HybridBoxEqualsTheWholeMesh) { check_mesh("hybrid", {}, 2.0, 0.1); }

}  // namespace
}  // namespace ff::cfd
