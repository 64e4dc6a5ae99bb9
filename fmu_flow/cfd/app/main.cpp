// flexflight-cfd: runs a CFD case (or a sweep) from a config file; under mpirun with several
// ranks, a steady case on a partitioned mesh (distributed_case.hpp); with --serve <socket>, the
// CFD job of a Flow FMU with cfd_ranks > 1 (serve.hpp).
#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <ostream>

#include <flexflight/cfd/case_runner.hpp>
#include <flexflight/cfd/distributed_case.hpp>
#include <flexflight/cfd/mpi_session.hpp>
#include <flexflight/cfd/sweep.hpp>
#include "serve.hpp"

namespace {

ff::cfd::CaseSetup read_setup(const std::string& config_path,
                              const std::vector<std::string>& overrides, int threads) {
  ff::cfd::Config config = ff::cfd::Config::from_file(config_path);
  for (const std::string& kv : overrides) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos) throw std::runtime_error("--set needs key=value: " + kv);
    config.set(kv.substr(0, eq), kv.substr(eq + 1));
  }
  if (threads > 0) config.set("threads", std::to_string(threads));
  return ff::cfd::read_case_setup(config);
}

// Several ranks: non-physical states and divergence stop every rank together (exit codes 2 and
// 3, reported by rank 0); any other error may be one rank's alone, so it ends the job
// (MPI_Abort) rather than leave the other ranks waiting.
int run_distributed(int& argc, char**& argv, const std::string& config_path,
                    const std::vector<std::string>& overrides, int threads) {
  ff::cfd::MpiSession mpi(argc, argv);
  std::ostream discard(nullptr);
  std::ostream& log = mpi.rank() == 0 ? std::cout : discard;
  try {
    const ff::cfd::CaseSetup setup = read_setup(config_path, overrides, threads);
    ff::cfd::run_distributed_case(setup, MPI_COMM_WORLD, log);
  } catch (const ff::cfd::NonPhysicalStateError& e) {
    if (mpi.rank() == 0) std::cerr << "flexflight-cfd: " << e.what() << '\n';
    return 2;
  } catch (const ff::cfd::DivergedError& e) {
    if (mpi.rank() == 0) std::cerr << "flexflight-cfd: " << e.what() << '\n';
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "flexflight-cfd (rank " << mpi.rank() << " of " << mpi.size() << "): " << e.what()
              << std::endl;
    mpi.abort(1);
  }
  return 0;
}

// --refit: the coefficient table of a sweep fitted anew from its _sweep.csv.
void refit_sweep(const std::string& sweep_csv) {
  const std::string suffix = "_sweep.csv";
  if (sweep_csv.size() <= suffix.size() ||
      sweep_csv.compare(sweep_csv.size() - suffix.size(), suffix.size(), suffix) != 0)
    throw std::runtime_error(sweep_csv + ": expected a <prefix>_sweep.csv file");
  const std::string prefix = sweep_csv.substr(0, sweep_csv.size() - suffix.size());
  const std::vector<ff::cfd::SweepPoint> points = ff::cfd::read_sweep_table(sweep_csv);
  std::vector<std::string> comments;
  std::ifstream old(prefix + "_coefficients.csv");
  for (std::string line; std::getline(old, line);)
    if (line.rfind("# ", 0) == 0 && line.find("by flexflight-cfd --refit") == std::string::npos)
      comments.push_back(line.substr(2));
  comments.push_back("refitted from " + sweep_csv + " by flexflight-cfd --refit");
  if (!ff::cfd::write_sweep_tables(prefix, points, comments))
    throw std::runtime_error(sweep_csv + ": fewer than two angles of attack per Mach number");
  std::cout << "wrote " << prefix << "_coefficients.csv from " << points.size() << " points\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"flexflight-cfd: steady/unsteady Euler solver (AUSM+, LU-SGS)"};
  std::string config_path;
  std::vector<std::string> overrides;
  int threads = 0;
  std::string serve_socket;
  auto* config = app.add_option("config", config_path, "case file (key = value lines)")
                     ->check(CLI::ExistingFile);
  auto* serve = app.add_option("--serve", serve_socket,
                               "serve a Flow FMU over this Unix socket (under mpirun; "
                               "fmu_flow/README.md, cfd_ranks)");
  config->excludes(serve);
  std::string refit;
  auto* refit_option =
      app.add_option("--refit", refit,
                     "refit <prefix>_coefficients.csv from a sweep's <prefix>_sweep.csv (no "
                     "solving; the old table's comment lines are kept)")
          ->check(CLI::ExistingFile);
  refit_option->excludes(config);
  refit_option->excludes(serve);
  app.add_option("-s,--set", overrides, "override a key: key=value (repeatable)");
  app.add_option("-t,--threads", threads,
                 "threads (overrides the case file; per rank under mpirun)");
  CLI11_PARSE(app, argc, argv);
  if (!serve_socket.empty()) {
    try {
      return ff::cfd_serve::run_serve(argc, argv, serve_socket, threads);
    } catch (const std::exception& e) {  // before the job could start (MPI_Init)
      std::cerr << "flexflight-cfd --serve: " << e.what() << '\n';
      return 1;
    }
  }
  if (!refit.empty()) {
    try {
      refit_sweep(refit);
    } catch (const std::exception& e) {
      std::cerr << "flexflight-cfd --refit: " << e.what() << '\n';
      return 1;
    }
    return 0;
  }
  if (config_path.empty()) {
    std::cerr << "flexflight-cfd: a case file (config) or --serve <socket> is required\n";
    return 1;
  }
  // One process (no launcher, or mpirun -np 1): the serial solver, no MPI call at all.
  if (ff::cfd::launcher_ranks() > 1)
    return run_distributed(argc, argv, config_path, overrides, threads);
  try {
    const ff::cfd::CaseSetup setup = read_setup(config_path, overrides, threads);
    if (!setup.sweep_mach.empty() || !setup.sweep_alpha_deg.empty()) {
      ff::cfd::run_sweep(setup, std::cout);
      std::cout << "wrote " << setup.output << "_sweep.csv and " << setup.output
                << "_coefficients.csv\n";
    } else {
      ff::cfd::run_case(setup, std::cout);
    }
  } catch (const ff::cfd::NonPhysicalStateError& e) {
    std::cerr << "flexflight-cfd: " << e.what() << '\n';
    return 2;
  } catch (const ff::cfd::DivergedError& e) {
    std::cerr << "flexflight-cfd: " << e.what() << '\n';
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "flexflight-cfd: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
