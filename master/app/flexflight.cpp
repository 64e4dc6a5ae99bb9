// flexflight: the co-simulation master's command line.
//   flexflight run SYSTEM.ssd|SYSTEM.ssp|MODEL.fmu [options]
//   flexflight info MODEL.fmu
#include "exit_codes.hpp"
#include "info_command.hpp"
#include "trim_command.hpp"

#include <flexflight/master/iterative_coupling.hpp>
#include <flexflight/master/run_settings.hpp>
#include <flexflight/master/simulation.hpp>
#include <flexflight/master/step_control.hpp>

#include <CLI/CLI.hpp>

#include <unistd.h>
#include <csignal>
#include <cstdlib>
#include <iostream>

using namespace ff;

namespace {

// Set by SIGINT and SIGTERM; the run loop polls it, flushes and stops.
std::atomic<bool> g_interrupted{false};
extern "C" void on_sigint(int) { g_interrupted.store(true); }

struct RunArgs {
  std::string system;
  std::optional<double> start, stop, step;
  std::string algorithm;
  std::optional<int> extrapolation;
  std::string output = "results.csv";
  std::vector<std::string> record, settings;
  int every = 1;
  int max_init_iterations = 100;
  std::string log_level = "warning";
  bool no_progress = false;
  std::vector<std::string> parameters;  // extra .ssv files, system level
  master::IterativeOptions iterative;
  bool step_control = false;
  master::StepControlOptions control;
};

// The coupling the options ask for; *iterative / *control point into it
// (nullptr when not used) for the summary.
std::unique_ptr<master::CouplingAlgorithm> make_run_coupling(
    const RunArgs& a, const std::string& algorithm, master::CouplingOptions co,
    const master::IterativeCoupling*& iterative, const master::StepDoublingControl*& control) {
  std::unique_ptr<master::CouplingAlgorithm> c;
  iterative = nullptr;
  control = nullptr;
  if (algorithm == "iterative") {
    auto it = std::make_unique<master::IterativeCoupling>(a.iterative);
    iterative = it.get();
    c = std::move(it);
  } else {
    c = master::make_coupling(algorithm, co);
  }
  if (!a.step_control) return c;
  auto sc = std::make_unique<master::StepDoublingControl>(std::move(c), a.control);
  control = sc.get();
  return sc;
}

int run_command(const RunArgs& a) {
  fmi2Status min_status = fmi2Warning;
  if (a.log_level == "error") min_status = fmi2Error;
  if (a.log_level == "info" || a.log_level == "debug") min_status = fmi2OK;
  const bool info = min_status == fmi2OK;
  auto say = [&](const std::string& text) { std::cerr << "flexflight: " << text << "\n"; };
  ssp::SystemStructure structure;
  try {
    structure = a.system.ends_with(".fmu") ? master::single_fmu_structure(a.system)
                                           : ssp::read_system(a.system);
    for (const auto& file : a.parameters) {  // trimmed values and other sets, applied last
      ssp::ParameterBinding b;
      b.values = ssp::read_ssv(file);
      b.where = {file, 0};
      structure.bindings.push_back(std::move(b));
    }
  } catch (const ssp::SspError& e) {
    say(e.what());
    return app::kBadSystem;
  } catch (const master::ImportError& e) {
    say(e.what());
    return app::kBadFmu;
  }
  std::vector<std::string> notes;
  master::BuildOptions bo;
  bo.sink = master::stderr_log_sink(min_status);
  bo.fmu_debug_logging = a.log_level == "debug";
  bo.fmu_info_logging = a.log_level == "info";
  bo.settings = a.settings;
  bo.notes = &notes;
  try {
    master::CoupledSystem system = master::build_system(structure, bo);
    for (const auto& n : notes) say("warning: " + n);
    const master::RunSettings rs = master::resolve_run_settings(
        {a.start, a.stop, a.step, a.algorithm, a.extrapolation}, structure.experiment, system);
    if (rs.stop_defaulted) say("no stop time given: running 1 s (use --stop)");
    master::RunOptions ro;
    ro.start_time = rs.start_time;
    ro.stop_time = rs.stop_time;
    ro.step = rs.step;
    ro.record_every = a.every;
    ro.max_init_iterations = a.max_init_iterations;
    ro.interrupt = &g_interrupted;
    ro.progress = !a.no_progress && isatty(STDERR_FILENO) != 0;
    master::CouplingOptions co;
    co.extrapolation_order = rs.extrapolation_order;
    const std::string& algorithm = rs.algorithm;
    const master::IterativeCoupling* iterative = nullptr;
    const master::StepDoublingControl* control = nullptr;
    auto coupling = make_run_coupling(a, algorithm, co, iterative, control);
    master::CsvRecorder recorder(a.output, system, a.record);
    if (info)
      say("running '" + system.name + "' (" + std::to_string(system.size()) + " components, " +
          coupling->name() + ", extrapolation order " + std::to_string(co.extrapolation_order) +
          ") from " + std::to_string(ro.start_time) + " to " + std::to_string(ro.stop_time) +
          " s, step " + std::to_string(ro.step) + " s");
    std::signal(SIGINT, on_sigint);
    std::signal(SIGTERM, on_sigint);  // the same orderly stop: temporary folders go too
    const master::RunResult r = master::run_simulation(system, *coupling, &recorder, ro);
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    if (info)
      for (const auto& n : r.notes) say(n);
    std::cerr << master::format_summary(r, system, &recorder);
    if (iterative != nullptr) say("coupling iterations: " + iterative->report());
    if (control != nullptr) say("step control: " + control->report());
    switch (r.outcome) {
      case master::RunOutcome::Completed:
      case master::RunOutcome::Terminated:  // an FMU ended the simulation (FMI 2.0)
        return app::kOk;
      case master::RunOutcome::Interrupted:
        return app::kInterrupted;
      case master::RunOutcome::Failed:
        return app::kRunFailed;
    }
  } catch (const ssp::SspError& e) {
    say(e.what());
    return app::kBadSystem;
  } catch (const master::ImportError& e) {
    say(e.what());
    return app::kBadFmu;
  } catch (const master::FmuCallError& e) {  // a refused parameter, instantiation
    say(e.what());
    return app::kBadFmu;
  } catch (const std::invalid_argument& e) {
    say(e.what());
    return app::kBadUsage;
  } catch (const std::exception& e) {
    say(e.what());
    return app::kInternalError;
  }
  return app::kInternalError;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"flexflight: FMI 2.0 co-simulation of SSP systems"};
  app.require_subcommand(1);
  RunArgs ra;
  CLI::App* run = app.add_subcommand("run", "run an SSP system (.ssd, .ssp) or a single .fmu");
  run->add_option("system", ra.system, "SystemStructure .ssd, .ssp archive or one .fmu")
      ->required();
  run->add_option("--start", ra.start, "start time [s] (default: DefaultExperiment, else 0)");
  run->add_option("--stop", ra.stop, "stop time [s] (default: DefaultExperiment)");
  run->add_option("--step", ra.step,
                  "communication step [s] (default: the .ssd's annotation, else the smallest "
                  "FMU default step)");
  run->add_option("--algorithm", ra.algorithm,
                  "coupling: jacobi, gauss-seidel (default) or iterative (strong coupling)")
      ->check(CLI::IsMember({"jacobi", "gauss-seidel", "gs", "iterative"}));
  run->add_option("--parameters", ra.parameters,
                  "extra .ssv parameter set (system-level names, e.g. from flexflight trim), "
                  "applied after the .ssd's bindings; repeatable");
  run->add_option("--acceleration", ra.iterative.acceleration,
                  "iterative coupling: relaxation, aitken or iqn-ils (default)")
      ->check(CLI::IsMember({"relaxation", "aitken", "iqn-ils"}));
  run->add_option("--omega", ra.iterative.omega,
                  "iterative coupling: constant or first relaxation factor (default 0.5)");
  run->add_option("--reuse", ra.iterative.reuse_steps,
                  "IQN-ILS: steps whose columns are reused (default 0)");
  run->add_option("--coupling-tolerance", ra.iterative.rel_tolerance,
                  "iterative coupling: relative tolerance on the interface residual (1e-8)");
  run->add_option("--max-coupling-iterations", ra.iterative.max_iterations,
                  "iterative coupling: passes per step before the run fails (default 50)")
      ->check(CLI::PositiveNumber);
  run->add_flag("--step-control", ra.step_control,
                "step doubling between the communication points (--step is then the "
                "recording interval)");
  run->add_option("--rtol", ra.control.rel_tolerance, "step control: relative tolerance (1e-4)");
  run->add_option("--atol", ra.control.abs_tolerance, "step control: absolute tolerance (1e-6)");
  run->add_option("--min-step", ra.control.min_step, "step control: smallest step (1e-6 s)");
  run->add_option("--max-step", ra.control.max_step, "step control: largest step (1 s)");
  run->add_option("--order", ra.control.order,
                  "step control: global order of the coupled scheme (default 1)")
      ->check(CLI::PositiveNumber);
  run->add_option("--error-on", ra.control.error_on,
                  "step control: INSTANCE.VARIABLE globs of the outputs the error is measured "
                  "on (default every connected output; recorded ones may be named)");
  run->add_option("--extrapolation", ra.extrapolation,
                  "input extrapolation order 0 or 1 (default 0)")
      ->check(CLI::Range(0, 1));
  run->add_option("-o,--output", ra.output, "CSV result file (default results.csv)");
  run->add_option("--record", ra.record,
                  "record variables matching INSTANCE.VARIABLE (globs * ?; repeatable; default "
                  "every output)");
  run->add_option("--every", ra.every, "record every k-th communication point (default 1)")
      ->check(CLI::PositiveNumber);
  run->add_option("--set", ra.settings,
                  "INSTANCE.VARIABLE=VALUE before initialization (repeatable; after .ssv values)");
  run->add_option("--max-init-iterations", ra.max_init_iterations,
                  "bound on initialization fixed-point iterations (default 100)")
      ->check(CLI::PositiveNumber);
  run->add_option("--log-level", ra.log_level, "error, warning (default), info or debug")
      ->check(CLI::IsMember({"error", "warning", "info", "debug"}));
  run->add_flag("--no-progress", ra.no_progress, "no progress bar even on a terminal");
  bool allow_output_anywhere = false;
  run->add_flag("--allow-output-anywhere", allow_output_anywhere,
                "let output paths from FMU parameters (e.g. Flow's vtk_prefix) leave the "
                "working folder");

  app::TrimArgs ta;
  CLI::App* trim = app.add_subcommand("trim", "trim initial conditions with Ipopt, write a .ssv");
  trim->add_option("system", ta.system, "SystemStructure .ssd, .ssp archive or one .fmu")
      ->required();
  trim->add_option("--spec", ta.spec, "trim specification (free, residual, minimize lines)")
      ->required();
  trim->add_option("-o,--output", ta.output, "parameter set to write (default trim.ssv)");
  trim->add_option("--set", ta.settings, "INSTANCE.VARIABLE=VALUE (repeatable)");
  trim->add_option("--log-level", ta.log_level, "error, warning (default), info or debug")
      ->check(CLI::IsMember({"error", "warning", "info", "debug"}));
  trim->add_option("--ipopt-print-level", ta.print_level, "Ipopt's print_level (default 0)")
      ->check(CLI::Range(0, 12));

  std::string info_fmu;
  CLI::App* info = app.add_subcommand("info", "what an FMU declares: variables, capabilities");
  info->add_option("fmu", info_fmu, "the .fmu file or unpacked folder")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? app::kOk : app::kBadUsage;
  }
  if (*run && allow_output_anywhere) setenv("FF_ALLOW_OUTPUT_ANYWHERE", "1", 1);  // FMUs read it
  if (*run) return run_command(ra);
  if (*trim) return app::trim_command(ta);
  try {
    const master::ImportedFmu fmu(info_fmu);
    app::print_fmu_info(fmu, std::cout);
  } catch (const master::ImportError& e) {
    std::cerr << "flexflight: " << e.what() << "\n";
    return app::kBadFmu;
  }
  return app::kOk;
}
