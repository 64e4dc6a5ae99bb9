// Step-size control by step doubling on two coupled first-order lags, a fast
// one (tau = 0.01 s) and a slow one (tau = 1 s), in a loop:
//   x_a' = (g_a x_b - x_a) / tau_a,   x_b' = (g_b x_a - x_b) / tau_b.
// The Lag FMUs integrate exactly, so the error is the coupling error of
// loose Gauss–Seidel with linear input extrapolation (second order in h). Closed form: the 2 x 2
// linear system's eigen-solution, computed here. The fast transient needs
// small steps only at the start: the controlled run meets a global
// tolerance with far fewer steps than the fixed step that meets it.
#include "master_test_support.hpp"

#include <flexflight/master/simulation.hpp>
#include <flexflight/master/step_control.hpp>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

namespace fs = std::filesystem;
namespace tst = ff::testing;
namespace master = ff::master;
namespace ssp = ff::ssp;

namespace {

constexpr double kTauA = 0.01, k_ga = -0.5, kTauB = 1.0, kGB = 1.0, kStop = 5.0, kGrid = 0.05;
constexpr double kTarget = 1e-4;  // the global tolerance to meet on the grid
// Input extrapolation order 1: linear inputs over a step, second order in h.
constexpr int kOrder = 1;

// x(t) = exp(A t) x0 for A = [[-1/ta, ga/ta], [gb/tb, -1/tb]], x0 = (1, 1).
void reference(double t, double& xa, double& xb) {
  const double a = -1 / kTauA, b = k_ga / kTauA, c = kGB / kTauB, d = -1 / kTauB;
  const double tr = a + d, det = a * d - b * c, disc = std::sqrt(tr * tr / 4 - det);
  const double l1 = tr / 2 + disc, l2 = tr / 2 - disc;
  // exp(A t) = (e1 (A - l2 I) - e2 (A - l1 I)) / (l1 - l2)  (Sylvester, distinct real roots)
  const double e1 = std::exp(l1 * t), e2 = std::exp(l2 * t), k = 1 / (l1 - l2);
  const double m11 = k * (e1 * (a - l2) - e2 * (a - l1)), m12 = k * (e1 - e2) * b;
  const double m21 = k * (e1 - e2) * c, m22 = k * (e1 * (d - l2) - e2 * (d - l1));
  xa = m11 + m12;
  xb = m21 + m22;
}

struct Loop {
  master::TemporaryDirectory dir{"ff-test-stepctl"};
  fs::path ssd = dir.path() / "lags.ssd";
  Loop() {
    fs::create_symlink(tst::fmu_path("Lag"), dir.path() / "Lag.fmu");
    tst::write_file(
        ssd,
        tst::ssd_text("lags", "    <ssd:Elements>\n" + tst::component_xml("a", "Lag.fmu", {}) +
                                  tst::component_xml("b", "Lag.fmu", {}) +
                                  "    </ssd:Elements>\n    <ssd:Connections>\n" +
                                  tst::connection_xml("b.x", "a.u") +
                                  tst::connection_xml("a.x", "b.u") + "    </ssd:Connections>\n"));
  }
};

struct Outcome {
  double error = 0.0;  // max over the 0.05 s grid
  long steps = 0;      // accepted steps (fixed: communication steps)
  long fmu_steps = 0;  // coupled steps taken, rejected and doubled ones included
  std::string report;
  double seconds = 0.0;
};

Outcome run(double h, const master::StepControlOptions* control) {
  Loop files;
  master::BuildOptions bo;
  bo.settings = {"a.tau=" + std::to_string(kTauA), "a.g=" + std::to_string(k_ga), "a.x0=1",
                 "b.tau=" + std::to_string(kTauB), "b.g=" + std::to_string(kGB),  "b.x0=1"};
  master::CoupledSystem sys = master::build_system(ssp::read_ssd(files.ssd), bo);
  std::unique_ptr<master::CouplingAlgorithm> coupling =
      std::make_unique<master::GaussSeidelCoupling>(master::CouplingOptions{kOrder});
  master::StepDoublingControl* sc = nullptr;
  if (control != nullptr) {
    auto wrapped = std::make_unique<master::StepDoublingControl>(std::move(coupling), *control);
    sc = wrapped.get();
    coupling = std::move(wrapped);
  }
  const fs::path csv = files.dir.path() / "out.csv";
  master::RunResult r;
  const auto t0 = std::chrono::steady_clock::now();
  {
    master::CsvRecorder rec(csv, sys, {"a.x", "b.x"});
    master::RunOptions ro;
    ro.stop_time = kStop;
    ro.step = h;
    r = master::run_simulation(sys, *coupling, &rec, ro);
  }
  Outcome o;
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.outcome, master::RunOutcome::Completed) << r.message;
  const tst::Csv table = tst::read_csv(csv);
  for (const auto& row : table.rows) {
    const double k = row[0] / kGrid;
    if (std::abs(k - std::round(k)) > 1e-6) continue;
    double xa = 0, xb = 0;
    reference(row[0], xa, xb);
    o.error = std::max({o.error, std::abs(row[table.column("a.x")] - xa),
                        std::abs(row[table.column("b.x")] - xb)});
  }
  o.steps = sc != nullptr ? sc->stats().accepted : r.steps;
  o.fmu_steps = sc != nullptr ? sc->stats().fmu_steps : r.steps;
  if (sc != nullptr) o.report = sc->report();
  return o;
}

}  // namespace

TEST(StepControl, MeetsTheToleranceWithFewerStepsThanFixedStepping) {
  master::StepControlOptions opt;
  opt.rel_tolerance = 0.0;
  opt.abs_tolerance = 1e-5;
  opt.min_step = 1e-6;
  opt.max_step = kGrid;
  opt.order = 2;
  const Outcome adaptive = run(kGrid, &opt);
  std::printf("step doubling: %s, max error %.3e, %.3f s\n", adaptive.report.c_str(),
              adaptive.error, adaptive.seconds);
  EXPECT_LE(adaptive.error, kTarget);
  // The largest fixed step h = 0.05 / 2^k that meets the same tolerance.
  Outcome fixed;
  double h = kGrid;
  for (int k = 0; k <= 10; ++k, h /= 2) {
    fixed = run(h, nullptr);
    std::printf("fixed h = %.6g s: %ld steps, max error %.3e, %.3f s\n", h, fixed.steps,
                fixed.error, fixed.seconds);
    if (fixed.error <= kTarget) break;
  }
  ASSERT_LE(fixed.error, kTarget);
  EXPECT_LT(adaptive.steps, fixed.steps);
  EXPECT_LT(adaptive.fmu_steps, fixed.steps);  // even counting the doubled and rejected ones
}

TEST(StepControl, FailsAtTheMinimumStepWithAReport) {
  master::StepControlOptions opt;
  opt.rel_tolerance = 0.0;
  opt.abs_tolerance = 1e-12;
  opt.min_step = 1e-3;
  opt.max_step = kGrid;
  Loop files;
  master::BuildOptions bo;
  bo.settings = {"a.tau=0.01", "a.g=-0.5", "a.x0=1", "b.x0=1"};
  master::CoupledSystem sys = master::build_system(ssp::read_ssd(files.ssd), bo);
  master::StepDoublingControl sc(std::make_unique<master::GaussSeidelCoupling>(), opt);
  master::RunOptions ro;
  ro.stop_time = 1.0;
  ro.step = kGrid;
  const master::RunResult r = master::run_simulation(sys, sc, nullptr, ro);
  ASSERT_EQ(r.outcome, master::RunOutcome::Failed);
  EXPECT_NE(r.message.find("at the minimum step 0.001 s"), std::string::npos) << r.message;
}
