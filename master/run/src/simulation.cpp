#include <flexflight/master/discard_handler.hpp>
#include <flexflight/master/progress_bar.hpp>
#include <flexflight/master/simulation.hpp>

#include <chrono>
#include <cmath>
#include <iomanip>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace ff::master {

namespace {
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string time_text(double t) {
  std::ostringstream s;
  s << std::setprecision(10) << t;
  return s.str();
}
}  // namespace

long step_count(double start, double stop, double h) {
  if (!(h > 0) || !std::isfinite(h))
    throw std::invalid_argument("the communication step must be > 0, got " + time_text(h));
  if (!(stop > start))
    throw std::invalid_argument("the stop time " + time_text(stop) + " s is not after the start " +
                                time_text(start) + " s");
  const double n = (stop - start) / h;
  return static_cast<long>(std::ceil(n - 1e-9));
}

RunResult run_simulation(CoupledSystem& sys, CouplingAlgorithm& coupling, Recorder* recorder,
                         const RunOptions& options) {
  const double t0 = options.start_time, t1 = options.stop_time, h = options.step;
  const long n = step_count(t0, t1, h);
  const bool uneven = std::abs(t0 + static_cast<double>(n) * h - t1) > 1e-9 * h;
  if (uneven)
    for (std::size_t i = 0; i < sys.size(); ++i)
      if (!sys.component(i).capabilities().can_handle_variable_communication_step_size)
        throw std::invalid_argument(
            "the step " + time_text(h) + " s does not divide " + time_text(t1 - t0) +
            " s and component '" + sys.component(i).name() +
            "' cannot change its step (canHandleVariableCommunicationStepSize=false)");
  if (options.record_every < 1)
    throw std::invalid_argument("the recording interval must be >= 1 step");

  RunResult r;
  r.end_time = t0;
  const auto wall0 = Clock::now();
  ProgressBar progress(options.progress, t0, t1);
  auto fail = [&](RunOutcome outcome, const std::string& message) {
    r.outcome = outcome;
    r.message = message;
  };
  double t = t0, t_recorded = t0;
  std::unique_ptr<DiscardHandler> discards;
  try {
    InitOptions io;
    io.start_time = t0;
    io.stop_time = t1;
    io.tolerance = options.tolerance;
    io.max_iterations = options.max_init_iterations;
    r.init = initialize(sys, io);
    r.init_seconds = seconds_since(wall0);
    r.notes = coupling.prepare(sys);
    discards = std::make_unique<DiscardHandler>(sys);
    if (!discards->can_retry())
      r.notes.push_back("a discarded step cannot be retried: " + discards->no_retry_reason());
    if (recorder != nullptr) recorder->record(t0);
  } catch (const std::exception& e) {
    fail(RunOutcome::Failed, std::string("initialization failed: ") + e.what());
  }
  auto last_flush = Clock::now(), last_check = last_flush;
  long stride = 1, since_check = 0;
  for (long k = 0; k < n && r.outcome == RunOutcome::Completed; ++k) {
    if (options.interrupt != nullptr && options.interrupt->load(std::memory_order_relaxed)) {
      fail(RunOutcome::Interrupted, "interrupted at t = " + time_text(t) + " s");
      break;
    }
    const double t_next = k + 1 == n ? t1 : t0 + static_cast<double>(k + 1) * h;
    try {
      if (const auto end = discards->advance(coupling, t, t_next)) {
        fail(RunOutcome::Terminated, "component '" + end->component +
                                         "' ended the simulation at t = " + time_text(end->time) +
                                         " s (fmi2DoStep returned Discard, fmi2Terminated true)");
        r.terminated_by = end->component;
        r.end_time = end->time;
        if (recorder != nullptr && end->time > t_recorded) recorder->record(end->time, false);
        break;
      }
    } catch (const std::exception& e) {
      fail(RunOutcome::Failed, std::string(e.what()) + ", in the step from t = " + time_text(t) +
                                   " s to " + time_text(t_next) + " s");
      break;
    }
    const double t_step = t;
    t = t_next;
    r.steps = k + 1;
    r.end_time = t;
    try {
      if (recorder != nullptr && ((k + 1) % options.record_every == 0 || k + 1 == n)) {
        recorder->record(t);
        t_recorded = t;
      }
    } catch (const NonFiniteOutput& e) {  // a recorded-only output, read for the row
      fail(RunOutcome::Failed, std::string(e.what()) + ", in the step from t = " +
                                   time_text(t_step) + " s to " + time_text(t) + " s");
      break;
    } catch (const std::exception& e) {
      fail(RunOutcome::Failed, std::string("recording at t = ") + time_text(t) + " s: " + e.what());
      break;
    }
    // The clock is read every `stride` steps, the stride adapted so that
    // reads are ~10 ms apart: cheap for fast steps, prompt for slow ones.
    if (++since_check >= stride) {
      since_check = 0;
      const auto now = Clock::now();
      stride = now - last_check < std::chrono::milliseconds(10) ? std::min(stride * 2, 4096L)
                                                                : std::max(stride / 2, 1L);
      last_check = now;
      if (now - last_flush > std::chrono::milliseconds(200)) {
        last_flush = now;
        if (recorder != nullptr) recorder->flush();
        progress.update(t, now);
        if (options.on_progress) options.on_progress(t);
      }
    }
  }
  if (discards) {
    r.retries = discards->retries();
    r.smallest_step = discards->smallest_step();
  }
  try {
    if (recorder != nullptr) recorder->flush();
  } catch (const std::exception& e) {
    fail(RunOutcome::Failed, std::string("recording: ") + e.what());
  }
  progress.finish();
  if (r.outcome == RunOutcome::Completed || r.outcome == RunOutcome::Terminated) {
    try {
      for (std::size_t i = 0; i < sys.size(); ++i) sys.component(i).instance().terminate();
    } catch (const std::exception& e) {
      fail(RunOutcome::Failed, std::string("at the end: ") + e.what());
    }
  }
  r.wall_seconds = seconds_since(wall0);
  return r;
}

std::string format_summary(const RunResult& r, const CoupledSystem& sys,
                           const CsvRecorder* recorder) {
  std::ostringstream s;
  s << std::setprecision(4);
  const char* what = r.outcome == RunOutcome::Completed    ? "completed"
                     : r.outcome == RunOutcome::Terminated ? "terminated"
                     : r.outcome == RunOutcome::Failed     ? "FAILED"
                                                           : "interrupted";
  s << "system '" << sys.name << "' " << what << ": " << r.steps
    << " steps to t = " << std::setprecision(10) << r.end_time << std::setprecision(4) << " s in "
    << r.wall_seconds << " s wall";
  if (r.steps > 0)
    s << " (" << 1e6 * (r.wall_seconds - r.init_seconds) / static_cast<double>(r.steps)
      << " us/step)";
  s << "\n  initialization: " << r.init.iterations << " fixed-point iteration(s), residual "
    << r.init.residual << ", " << r.init_seconds << " s\n";
  double in_fmus = 0.0;
  for (const auto& c : sys.components) {
    in_fmus += c->step_seconds;
    s << "  " << c->name() << ": " << c->steps << " doStep, " << c->step_seconds << " s ("
      << (r.wall_seconds > 0 ? 100.0 * c->step_seconds / r.wall_seconds : 0.0) << "%)\n";
  }
  s << "  master (exchange, recording, other calls): " << r.wall_seconds - in_fmus << " s ("
    << (r.wall_seconds > 0 ? 100.0 * (r.wall_seconds - in_fmus) / r.wall_seconds : 0.0) << "%)\n";
  if (r.retries > 0)
    s << "  discarded steps retried: " << r.retries << " (smallest sub-step "
      << std::setprecision(6) << r.smallest_step << std::setprecision(4) << " s)\n";
  if (recorder != nullptr)
    s << "  results: " << recorder->rows() << " rows x " << recorder->columns().size()
      << " variables in " << recorder->file().string() << "\n";
  if (r.outcome != RunOutcome::Completed) s << "  " << what << ": " << r.message << "\n";
  return s.str();
}

}  // namespace ff::master
