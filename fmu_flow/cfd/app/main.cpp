// flexflight-cfd: runs a CFD case (or a sweep) from a config file.
#include <CLI/CLI.hpp>
#include <iostream>

#include <flexflight/cfd/case_runner.hpp>
#include <flexflight/cfd/sweep.hpp>

int main(int argc, char** argv) {
  CLI::App app{"flexflight-cfd: steady/unsteady Euler solver (AUSM+, LU-SGS)"};
  std::string config_path;
  std::vector<std::string> overrides;
  int threads = 0;
  app.add_option("config", config_path, "case file (key = value lines)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("-s,--set", overrides, "override a key: key=value (repeatable)");
  app.add_option("-t,--threads", threads, "threads (overrides the case file)");
  CLI11_PARSE(app, argc, argv);
  try {
    ff::cfd::Config config = ff::cfd::Config::from_file(config_path);
    for (const std::string& kv : overrides) {
      const auto eq = kv.find('=');
      if (eq == std::string::npos) throw std::runtime_error("--set needs key=value: " + kv);
      config.set(kv.substr(0, eq), kv.substr(eq + 1));
    }
    if (threads > 0) config.set("threads", std::to_string(threads));
    const ff::cfd::CaseSetup setup = ff::cfd::read_case_setup(config);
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
