// The load tolerance of CfdFlow's sub-iterations (CfdSettings::inner_load_tolerance) on the
// pitching, bending half cone-cylinder (pitching_body.hpp), 21 physical steps from the free
// stream: the loads of a run that stops each step at an estimated load error of 1e-4 against a
// run converged 5 orders every step (at most 200 sub-iterations), the sub-iterations both use,
// the statistics of the steps that missed the tolerance, and the per-step cost breakdown.
//
// Bound: every step's loads within 1e-3 relative of the tight run's (the tolerance is per step;
// the BDF2 levels carry each step's remaining error into the next), and fewer sub-iterations.
#include <gtest/gtest.h>

#include <cstdio>
#include <numeric>

#include "pitching_body.hpp"

namespace ff::flow {
namespace {

using namespace test;

constexpr int kSteps = 21;

struct Flight {
  std::vector<Record> loads;
  int iterations = 0;
  CfdInnerStatistics statistics;
  CfdStepCost cost;
};

Flight fly(const std::string& mesh, const CfdSettings& settings) {
  const modal::ModalData modes = bending_mode();
  CfdFlow flow(mesh, kCentroid, settings, &modes, 1);
  flow.steady(pitching_inputs(0.0));
  Flight run;
  for (int k = 1; k <= kSteps; ++k) {
    run.loads.push_back(record(flow.step(pitching_inputs(k * kDt), kDt)));
    run.iterations += flow.loads().inner_iterations;
  }
  run.statistics = flow.inner_statistics();
  run.cost = flow.cost();
  return run;
}

TEST(CfdFlowInnerConvergence, LoadToleranceEndsTheSubIterations) {
  const std::string mesh = make_half_cone_cylinder("cone_cylinder_half_inner");
  const Flight tight = fly(mesh, pitching_settings(2, 5.0));
  CfdSettings loose = pitching_settings(2, 99.0);  // the residual drop never ends a step
  loose.inner_load_tolerance = 1e-4;
  const Flight by_loads = fly(mesh, loose);
  double largest = 0.0;
  for (std::size_t k = 0; k < tight.loads.size(); ++k)
    largest = std::max(largest, load_difference(by_loads.loads[k], tight.loads[k]));
  const CfdStepCost& c = by_loads.cost;
  const double total = c.motion + c.geometry + c.iterations + c.loads;
  std::printf(
      "5 orders: %d sub-iterations, %d of %d steps missed; load tolerance 1e-4: %d "
      "sub-iterations, %d missed (smallest drop %.2f, largest load error %.2g); loads differ by "
      "up to %.3g\nper step (load tolerance run): motion %.2f ms, geometry %.2f ms, "
      "sub-iterations %.2f ms, loads %.2f ms\n",
      tight.iterations, tight.statistics.unconverged, tight.statistics.steps, by_loads.iterations,
      by_loads.statistics.unconverged, by_loads.statistics.worst_drop,
      by_loads.statistics.worst_load_error, largest, 1e3 * c.motion / kSteps,
      1e3 * c.geometry / kSteps, 1e3 * c.iterations / kSteps, 1e3 * c.loads / kSteps);
  EXPECT_LE(largest, 1e-3);
  EXPECT_LT(by_loads.iterations, tight.iterations);
  EXPECT_EQ(tight.statistics.steps, kSteps);
  EXPECT_GT(c.motion, 0.0);
  EXPECT_GT(c.geometry, 0.0);
  EXPECT_GT(c.loads, 0.0);
  EXPECT_GT(c.iterations, 0.5 * total);  // the sub-iterations are most of the cost
}

}  // namespace
}  // namespace ff::flow
