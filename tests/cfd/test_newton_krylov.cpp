// The Newton–Krylov pseudo-time iteration (SolverOptions::krylov_vectors): the GMRES wrapper
// against a direct solve, the linearised residual, and the steady Mach 3 cone slice (cone.geo,
// structured) against Taylor–Maccoll.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <iostream>
#include <random>

#include <flexflight/cfd/krylov_solver.hpp>
#include <flexflight/cfd/solver.hpp>
#include "cfd_test_util.hpp"
#include "wall_pressure.hpp"

namespace ff::cfd {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(KrylovSolver, SolvesANonsymmetricSystemAsADirectSolveDoes) {
  // A block-banded, nonsymmetric, diagonally dominant system of 40 cells x 5 equations with
  // entries of very different sizes per equation (as density and energy), and a weight that
  // scales them alike; Jacobi preconditioner.
  const int cells = 40, n = 5 * cells;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::VectorXd size = Eigen::VectorXd::NullaryExpr(
      n, [](Eigen::Index i) { return std::pow(10.0, static_cast<double>(i % 5)); });
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = std::max(0, i - 7); j < std::min(n, i + 8); ++j)
      a(i, j) = (i == j ? 6.0 : u(rng)) * size[i] / size[j];
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) b[i] = u(rng) * size[i];
  const Eigen::VectorXd exact = a.partialPivLu().solve(b);
  auto to_field = [&](const Eigen::VectorXd& v) {
    StateField f(cells);
    for (int c = 0; c < cells; ++c) f[c] = v.segment<5>(5 * c);
    return f;
  };
  auto to_vector = [&](const StateField& f) {
    Eigen::VectorXd v(n);
    for (int c = 0; c < cells; ++c) v.segment<5>(5 * c) = f[c];
    return v;
  };
  const KrylovSolver::Product apply = [&](const StateField& v, StateField& out) {
    out = to_field(a * to_vector(v));
  };
  const KrylovSolver::Product jacobi = [&](const StateField& v, StateField& out) {
    out = to_field(to_vector(v).cwiseQuotient(a.diagonal()));
  };
  StateField weight = to_field(size.cwiseInverse());
  KrylovSolver gmres(cells, 30, 5);
  StateField x;
  const KrylovSolver::Result r = gmres.solve(apply, jacobi, to_field(b), weight, 1e-12, x);
  const double error = (to_vector(x) - exact).cwiseQuotient(size).cwiseAbs().maxCoeff() /
                       exact.cwiseQuotient(size).cwiseAbs().maxCoeff();
  std::cout << "GMRES: " << r.iterations << " iterations, residual " << r.initial_norm << " -> "
            << r.residual_norm << ", largest scaled error against the LU solve " << error << '\n';
  EXPECT_TRUE(r.converged);
  EXPECT_LE(r.residual_norm, 1e-12 * r.initial_norm * 1.0001);
  EXPECT_LT(error, 1e-9);
  // One vector, no restart: not converged, but reduced, and said so.
  KrylovSolver short_gmres(cells, 1, 0);
  const KrylovSolver::Result s = short_gmres.solve(apply, jacobi, to_field(b), weight, 1e-12, x);
  EXPECT_FALSE(s.converged);
  EXPECT_TRUE(s.reduced);
  EXPECT_LT(s.residual_norm, s.initial_norm);
}

Mesh cone_slice() {
  const test::ConeSolution ref = test::taylor_maccoll(3.0, 10.0 * kDeg, 1.4);
  return Mesh::read(test::mesh_from_geo(
      "cone",
      {{"h", 0.02}, {"cone", 10.0}, {"outer", ref.shock_angle / kDeg + 8.0}, {"structured", 1.0}},
      "nk"));
}

// The finite-difference Jacobian-vector products need the residual of a perturbed state with the
// limiter values and lagged wall gradients of the linearisation state, without disturbing what
// the solver reads from the operator afterwards.
TEST(NewtonKrylov, LinearisedResidualLeavesTheOperatorAsItWas) {
  const Mesh mesh = cone_slice();
  Gas gas;
  const Vec5 inf = freestream_primitive(gas, 3.0, 0.0, 0.0, 101325.0, 288.15);
  BoundaryConditions bc(mesh, gas, inf);
  ThreadPool pool(2);
  SpatialOperator op(mesh, gas, bc, SpatialOptions{}, pool);
  op.keep_lagged_gradients(true);
  StateField u(static_cast<std::size_t>(mesh.num_cells()));
  for (int c = 0; c < mesh.num_cells(); ++c)
    u[c] = gas.to_conservative(inf) * (1.0 + 0.05 * std::sin(30.0 * mesh.centroid[c][0]));
  StateField r0, r1, r2;
  op.evaluate(u, r0);
  op.evaluate(u, r0);  // (the wall states lag one evaluation)
  const auto pb = op.boundary_pressure();
  const auto lambda = op.face_spectral_radius();
  const auto grad = op.gradients();
  const int evaluations = op.evaluations();
  StateField up = u;
  for (auto& x : up) x *= 1.0 + 1e-3;
  op.linearised_residual(up, r1);
  EXPECT_EQ(op.evaluations(), evaluations);
  EXPECT_EQ(op.boundary_pressure(), pb);
  EXPECT_EQ(op.face_spectral_radius(), lambda);
  ASSERT_EQ(op.gradients().size(), grad.size());
  for (std::size_t c = 0; c < grad.size(); ++c) ASSERT_EQ(op.gradients()[c], grad[c]);
  EXPECT_FALSE(op.limiter_frozen());
  // At the linearisation state itself it is the residual evaluate() gave, bit for bit.
  op.linearised_residual(u, r2);
  for (std::size_t c = 0; c < r0.size(); ++c) ASSERT_EQ(r2[c], r0[c]) << "cell " << c;
}

// The steady cone slice by Newton–Krylov from the free stream (krylov_start_drop 0): it
// converges 8 orders in far fewer iterations than LU-SGS needs and meets Taylor–Maccoll within
// 1 %. (The limiter freezes at the first iteration's state, so its answer is not LU-SGS's, which
// freezes after 4 orders: +0.26 % against -0.05 %; fmu_flow/cfd/README.md.)
TEST(NewtonKrylov, SteadyConeMeetsTaylorMaccoll) {
  const Mesh mesh = cone_slice();
  const test::ConeSolution ref = test::taylor_maccoll(3.0, 10.0 * kDeg, 1.4);
  Gas gas;
  const Vec5 inf = freestream_primitive(gas, 3.0, 0.0, 0.0, 101325.0, 288.15);
  BoundaryConditions bc(mesh, gas, inf);
  SolverOptions so;
  so.cfl = 20.0;
  so.cfl_start = 2.0;
  so.max_iterations = 300;
  so.residual_drop = 8.0;
  so.krylov_vectors = 10;
  so.krylov_start_drop = 0.0;
  ThreadPool pool(2);
  Solver solver(mesh, gas, bc, SpatialOptions{}, so, pool);
  solver.initialise(inf);
  const SteadyResult res = solver.run_steady();
  StateField r;
  solver.spatial().evaluate(solver.state(), r);
  const double pc = test::mean_wall_pressure(mesh, solver.spatial(), 0.5, 0.95) / inf[4];
  std::cout << "Newton-Krylov: " << res.iterations << " iterations (" << res.krylov_iterations
            << " GMRES), " << res.orders_dropped << " orders, p_c/p_inf " << pc
            << " (Taylor-Maccoll " << ref.surface_pressure << ", error "
            << 100.0 * (pc / ref.surface_pressure - 1.0) << " %), cells held at first order "
            << solver.spatial().first_order_cells() << " of " << mesh.num_cells() << '\n';
  EXPECT_TRUE(res.converged);
  EXPECT_LE(res.iterations, 200);
  EXPECT_NEAR(pc / ref.surface_pressure, 1.0, 0.01);
}

// One BDF1 physical step of the cone slice (no limiter) from its steady solution with a 2 %
// density perturbation, converged by LU-SGS sub-iterations and by Newton–Krylov sub-iterations:
// the same discrete equations, so the same state to the iteration error.
TEST(NewtonKrylov, DualTimeStepConvergesToTheLuSgsSolution) {
  const Mesh mesh = cone_slice();
  Gas gas;
  const double m = 3.0;
  const Vec5 inf = freestream_primitive(gas, m, 0.0, 0.0, 101325.0, 288.15);
  BoundaryConditions bc(mesh, gas, inf);
  SpatialOptions sp;
  sp.limiter = false;
  SolverOptions so;
  so.cfl = 20.0;
  so.cfl_start = 2.0;
  so.max_iterations = 4000;
  so.residual_drop = 11.0;
  ThreadPool pool(2);
  Solver steady(mesh, gas, bc, sp, so, pool);
  steady.initialise(inf);
  ASSERT_TRUE(steady.run_steady().converged);
  StateField start = steady.state();
  for (int c = 0; c < mesh.num_cells(); ++c)
    start[c] *= 1.0 + 0.02 * std::sin(20.0 * mesh.centroid[c][0]);
  const double dt = 5.0 * 0.02 / (m * 340.0 + 340.0);  // about 5 cell transits of u + c
  auto step = [&](int krylov_vectors, int inner) {
    SolverOptions o = so;
    o.krylov_vectors = krylov_vectors;
    o.inner_iterations = inner;
    o.inner_drop = 10.0;
    Solver s(mesh, gas, bc, sp, o, pool);
    s.state() = start;
    s.advance(dt);
    const StepReport report = s.last_step();
    std::cout << (krylov_vectors > 0 ? "Newton-Krylov" : "LU-SGS") << ": " << report.iterations
              << " sub-iterations (" << report.krylov_iterations << " GMRES), "
              << report.orders_dropped << " orders, " << report.iteration_seconds
              << " s, cells held at first order " << s.spatial().first_order_cells() << '\n';
    return std::pair{report, s.state()};
  };
  const auto [lusgs, lusgs_state] = step(0, 3000);
  const auto [newton, newton_state] = step(10, 60);
  ASSERT_TRUE(lusgs.converged);
  ASSERT_TRUE(newton.converged);
  double diff = 0.0;
  for (std::size_t c = 0; c < lusgs_state.size(); ++c)
    diff = std::max(diff, ((newton_state[c] - lusgs_state[c]).array() /
                           lusgs_state[c].array().abs().max(1e-3 * lusgs_state[c].norm()))
                              .abs()
                              .maxCoeff());
  std::cout << "largest relative difference of a cell's state: " << diff << '\n';
  EXPECT_LT(diff, 1e-8);
}

}  // namespace
}  // namespace ff::cfd
