// Helpers for tests that use packed FMUs through the FMI C API only.
#pragma once

#include <flexflight/master/fmu_instance.hpp>

#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

namespace ff::testing {

// ${FF_FMU_DIR}/<name>.fmu; fails the test run (throws) when missing.
std::filesystem::path fmu_path(const std::string& name);
// Every .fmu in ${FF_FMU_DIR}.
std::vector<std::filesystem::path> all_fmus();
// ${FF_SHARED_DIR}/schemas/...
std::filesystem::path fmi2_schema();
std::filesystem::path ssp1_schema(const std::string& file);

// Runs `xmllint --noout --schema <schema> <file>`; returns "" when valid,
// otherwise xmllint's output. When the schema file is absent (a clone without
// ../shared) the running test is marked skipped with that reason and "" is
// returned, so its other checks still run.
std::string xmllint_errors(const std::filesystem::path& file, const std::filesystem::path& schema);

// setupExperiment(t0), enter and exit initialization mode.
void initialize(master::FmuInstance& inst, double start_time = 0.0);
// fmi2SetRealInputDerivatives for one input, by name.
void set_input_derivative(master::FmuInstance& inst, const std::string& name, double value,
                          int order = 1);
// Every Real output of the FMU, in ModelVariables order.
std::vector<double> real_outputs(master::FmuInstance& inst);
// "base[i]" (structured naming, 1-based).
std::string element(const std::string& base, int i);

// Collects every log message of the instances it is given to.
class LogCapture {
 public:
  struct Entry {
    std::string instance;
    fmi2Status status;
    std::string category;
    std::string message;
  };
  master::LogSink sink();
  std::vector<Entry> entries() const;
  bool contains(const std::string& text) const;
  void clear();

 private:
  mutable std::mutex mutex_;
  std::vector<Entry> entries_;
};

}  // namespace ff::testing
