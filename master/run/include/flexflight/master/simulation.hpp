// The run of a coupled system: initialization, fixed communication steps by a
// coupling algorithm, recording, and what happened (completed, ended by an
// FMU's termination request, failed with the instance, call and time, or
// interrupted), with timings. Discarded steps: discard_handler.hpp.
#pragma once

#include <flexflight/master/coupling.hpp>
#include <flexflight/master/csv_recorder.hpp>
#include <flexflight/master/initialization.hpp>

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace ff::master {

struct RunOptions {
  double start_time = 0.0;
  double stop_time = 1.0;
  double step = 1e-2;
  std::optional<double> tolerance;
  int record_every = 1;  // record every k-th communication point (and the last)
  int max_init_iterations = 100;
  const std::atomic<bool>* interrupt = nullptr;  // checked every step (Ctrl-C)
  bool progress = false;                         // draw a progress bar on stderr
  // Called with the time reached about every 0.2 s of wall time (scripted runs).
  std::function<void(double t)> on_progress;
};

// Terminated: an FMU returned fmi2Discard with fmi2Terminated true; the run
// ended normally at its fmi2LastSuccessfulTime (end_time).
enum class RunOutcome { Completed, Failed, Interrupted, Terminated };

struct RunResult {
  RunOutcome outcome = RunOutcome::Completed;
  std::string message;  // what failed, or why it stopped
  long steps = 0;
  double end_time = 0.0;      // the last communication point reached
  double wall_seconds = 0.0;  // whole run, initialization included
  double init_seconds = 0.0;
  InitReport init;
  std::vector<std::string> notes;  // from the coupling algorithm's prepare()
  std::string terminated_by;       // Terminated: the component
  long retries = 0;                // discarded (sub-)steps taken again
  double smallest_step = 0.0;      // smallest sub-step of a retry (0: none)
};

// Throws std::invalid_argument for bad times/steps (before anything runs);
// every failure after that is returned in the result, rows kept.
RunResult run_simulation(CoupledSystem& system, CouplingAlgorithm& coupling, Recorder* recorder,
                         const RunOptions& options);

// Steps, wall time, time per step, per-FMU share of the wall time in
// fmi2DoStep, initialization iterations, rows written; the failure if any.
std::string format_summary(const RunResult& result, const CoupledSystem& system,
                           const CsvRecorder* recorder);

// The number of communication steps from start to stop with step h; the
// last one is shorter when h does not divide the interval.
long step_count(double start, double stop, double h);

}  // namespace ff::master
