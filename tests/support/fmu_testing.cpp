#include "fmu_testing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace ff::testing {

namespace {
std::string env(const char* name) {
  const char* v = std::getenv(name);
  if (v == nullptr || *v == '\0')
    throw std::runtime_error(std::string("environment variable ") + name +
                             " is not set (run the tests through ctest)");
  return v;
}
}  // namespace

std::filesystem::path fmu_path(const std::string& name) {
  const auto p = std::filesystem::path(env("FF_FMU_DIR")) / (name + ".fmu");
  if (!std::filesystem::exists(p)) throw std::runtime_error(p.string() + " has not been built");
  return p;
}

std::vector<std::filesystem::path> all_fmus() {
  std::vector<std::filesystem::path> out;
  const std::filesystem::path dir(env("FF_FMU_DIR"));
  if (!std::filesystem::exists(dir)) return out;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".fmu") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::filesystem::path fmi2_schema() {
  return std::filesystem::path(env("FF_SHARED_DIR")) / "schemas/fmi2/fmi2ModelDescription.xsd";
}

std::filesystem::path ssp1_schema(const std::string& file) {
  return std::filesystem::path(env("FF_SHARED_DIR")) / "schemas/ssp1" / file;
}

namespace {
// Marks the running test as skipped (it goes on with its other checks).
void skip_without_schema(const std::filesystem::path& schema) {
  GTEST_SKIP() << "XML schema validation skipped: " << schema.string()
               << " is absent (the shared schemas, ../shared/schemas, are not part of a clone of "
                  "the project alone; set FF_SHARED_DIR at configure time)";
}
}  // namespace

std::string xmllint_errors(const std::filesystem::path& file, const std::filesystem::path& schema) {
  if (!std::filesystem::exists(schema)) {
    skip_without_schema(schema);
    return {};
  }
  const std::string cmd = "'" + env("FF_XMLLINT") + "' --noout --schema '" + schema.string() +
                          "' '" + file.string() + "' 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return "cannot run " + cmd;
  std::string out;
  std::array<char, 512> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe) != nullptr) out += buf.data();
  const int rc = pclose(pipe);
  return rc == 0 ? std::string() : (out.empty() ? "xmllint failed" : out);
}

void initialize(master::FmuInstance& inst, double start_time) {
  inst.setup_experiment(start_time);
  inst.enter_initialization_mode();
  inst.exit_initialization_mode();
}

void set_input_derivative(master::FmuInstance& inst, const std::string& name, double value,
                          int order) {
  const fmi2ValueReference vr = inst.vr(name);
  const fmi2Integer k = order;
  inst.check(inst.api().fmi2SetRealInputDerivatives(inst.component(), &vr, 1, &k, &value),
             "fmi2SetRealInputDerivatives");
}

std::vector<double> real_outputs(master::FmuInstance& inst) {
  std::vector<double> out;
  for (const auto& v : inst.fmu().description().variables)
    if (v.causality == md::Causality::Output && v.type == md::VarType::Real)
      out.push_back(inst.get_real(v.value_reference));
  return out;
}

std::string element(const std::string& base, int i) { return base + "[" + std::to_string(i) + "]"; }

master::LogSink LogCapture::sink() {
  return [this](const std::string& instance, fmi2Status status, const std::string& category,
                const std::string& message) {
    std::lock_guard lock(mutex_);
    entries_.push_back({instance, status, category, message});
  };
}

std::vector<LogCapture::Entry> LogCapture::entries() const {
  std::lock_guard lock(mutex_);
  return entries_;
}

bool LogCapture::contains(const std::string& text) const {
  std::lock_guard lock(mutex_);
  for (const auto& e : entries_)
    if (e.message.find(text) != std::string::npos) return true;
  return false;
}

void LogCapture::clear() {
  std::lock_guard lock(mutex_);
  entries_.clear();
}

}  // namespace ff::testing
