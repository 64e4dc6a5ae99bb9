// Cost of one communication step of the rigid body in the physics library:
// h = 1e-5 s, roll rate 2500 rad/s with small pitch and yaw rates and
// aerodynamic-like constant loads, the FMU's default tolerances. The explicit
// Runge–Kutta starts every step with the internal step the previous one
// proposed, as the FMU does.
#include <flexflight/rigidbody/propagator.hpp>

#include <benchmark/benchmark.h>

namespace {

using namespace ff::rb;

State spinning_projectile() {
  State s;
  s.r_I = {0.0, 0.0, -100.0};
  s.v_I = {1000.0, 0.0, -10.0};
  s.q = quat_from_euler321({0.0, 0.01, 0.0});
  s.omega_B = {2500.0, 1.0, -0.5};
  return s;
}

void BM_LibraryDoStep(benchmark::State& bench, Method method) {
  const RigidBodyDynamics dyn(MassProperties(1.0, InertiaParameters{2e-4, 2e-3, 2e-3}), 9.80665);
  IntegratorSettings settings;  // rtol 1e-10, atol 1e-12
  settings.method = method;
  RigidBodyPropagator prop(dyn, settings);
  Loads loads;
  loads.F_B = {-300.0, 2.0, -4.0};
  loads.M_B = {-1e-3, 0.05, -0.02};
  State s = spinning_projectile();
  StepReport report;
  long steps = 0, rhs = 0;
  for (auto _ : bench) {
    s = prop.advance(s, 1e-5, loads, &report, report.stats.next_step);
    steps += report.stats.steps;
    rhs += report.stats.rhs_evaluations;
    benchmark::DoNotOptimize(s);
  }
  bench.counters["internal_steps"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kAvgIterations);
  bench.counters["rhs_evals"] =
      benchmark::Counter(static_cast<double>(rhs), benchmark::Counter::kAvgIterations);
}
BENCHMARK_CAPTURE(BM_LibraryDoStep, Dopri5, Method::Dopri5);
BENCHMARK_CAPTURE(BM_LibraryDoStep, Erk, Method::Erk);
BENCHMARK_CAPTURE(BM_LibraryDoStep, Adams, Method::Adams);
BENCHMARK_CAPTURE(BM_LibraryDoStep, Bdf, Method::Bdf);

}  // namespace

BENCHMARK_MAIN();
