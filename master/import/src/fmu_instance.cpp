#include <flexflight/master/fmu_instance.hpp>

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <iostream>

namespace ff::master {

const char* to_string(fmi2Status status) {
  switch (status) {
    case fmi2OK:
      return "OK";
    case fmi2Warning:
      return "Warning";
    case fmi2Discard:
      return "Discard";
    case fmi2Error:
      return "Error";
    case fmi2Fatal:
      return "Fatal";
    case fmi2Pending:
      return "Pending";
  }
  return "?";
}

LogSink stderr_log_sink(fmi2Status min_status) {
  return [min_status](const std::string& instance, fmi2Status status, const std::string& category,
                      const std::string& message) {
    if (status < min_status) return;
    std::cerr << "[" << instance << "] " << to_string(status) << " " << category << ": " << message
              << "\n";
  };
}

namespace {
// The fmi2CallbackLogger: formats the printf-style message, remembers the
// last error-level message (for exception texts) and forwards it.
void c_logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
              fmi2String category, fmi2String message, ...) {
  if (env == nullptr || message == nullptr) return;
  auto* context = static_cast<FmuLogContext*>(env);
  va_list args;
  va_start(args, message);
  va_list copy;
  va_copy(copy, args);
  const int n = std::vsnprintf(nullptr, 0, message, copy);
  va_end(copy);
  std::string text(n > 0 ? static_cast<std::size_t>(n) : 0, '\0');
  if (n > 0) std::vsnprintf(text.data(), text.size() + 1, message, args);
  va_end(args);
  if (status >= fmi2Error) context->last_error = text;
  if (context->sink)
    context->sink(instance ? instance : "", status, category ? category : "", text);
}
}  // namespace

FmuInstance::FmuInstance(const ImportedFmu& fmu, const std::string& instance_name, LogSink sink,
                         bool logging_on)
    : fmu_(fmu),
      name_(instance_name),
      log_(std::make_unique<FmuLogContext>(FmuLogContext{std::move(sink), {}})) {
  callbacks_.logger = c_logger;
  callbacks_.allocateMemory = [](std::size_t n, std::size_t size) { return std::calloc(n, size); };
  callbacks_.freeMemory = std::free;
  callbacks_.stepFinished = nullptr;
  callbacks_.componentEnvironment = log_.get();
  if (fmu.capabilities().can_be_instantiated_only_once_per_process && fmu.live_instances() > 0)
    throw ImportError("cannot instantiate '" + name_ + "': FMU '" + fmu.description().model_name +
                      "' (" + fmu.source().string() +
                      ") declares canBeInstantiatedOnlyOncePerProcess and already has an instance");
  const std::string uri = fmu.resource_uri();
  component_ =
      api().fmi2Instantiate(name_.c_str(), fmi2CoSimulation, fmu.description().guid.c_str(),
                            uri.c_str(), &callbacks_, fmi2False, logging_on ? fmi2True : fmi2False);
  if (component_ == nullptr)
    throw FmuCallError("fmi2Instantiate of '" + name_ + "' (" + fmu.description().model_name +
                           ", " + fmu.source().string() + ") failed" +
                           (log_->last_error.empty() ? std::string("; the FMU logged no reason")
                                                     : ": " + log_->last_error),
                       fmi2Error);
  fmu.count_instance(+1);
}

FmuInstance::~FmuInstance() {
  if (component_ != nullptr) {
    for (fmi2FMUstate& s : live_states_) api().fmi2FreeFMUstate(component_, &s);
    api().fmi2FreeInstance(component_);
    fmu_.count_instance(-1);
  }
}

void FmuInstance::require(bool capability, const char* flag, const char* function) const {
  if (!capability)
    throw FmuCallError(std::string(function) + " of '" + name_ + "': FMU '" +
                           fmu_.description().model_name + "' does not declare " + flag,
                       fmi2Error);
}

void FmuInstance::set_real_input_derivatives(const std::vector<fmi2ValueReference>& vrs,
                                             const std::vector<fmi2Integer>& orders,
                                             const std::vector<double>& values) {
  require(fmu_.capabilities().can_interpolate_inputs, "canInterpolateInputs",
          "fmi2SetRealInputDerivatives");
  check(api().fmi2SetRealInputDerivatives(component_, vrs.data(), vrs.size(), orders.data(),
                                          values.data()),
        "fmi2SetRealInputDerivatives");
}

void FmuInstance::get_real_output_derivatives(const std::vector<fmi2ValueReference>& vrs,
                                              const std::vector<fmi2Integer>& orders,
                                              std::vector<double>& values) {
  int needed = 0;
  for (fmi2Integer o : orders) needed = std::max(needed, static_cast<int>(o));
  require(fmu_.capabilities().max_output_derivative_order >= needed, "maxOutputDerivativeOrder",
          "fmi2GetRealOutputDerivatives");
  values.resize(vrs.size());
  check(api().fmi2GetRealOutputDerivatives(component_, vrs.data(), vrs.size(), orders.data(),
                                           values.data()),
        "fmi2GetRealOutputDerivatives");
}

fmi2Status FmuInstance::check(fmi2Status status, const char* function, bool discard_ok) const {
  if (status == fmi2OK || status == fmi2Warning || (discard_ok && status == fmi2Discard))
    return status;
  std::string what = std::string(function) + " of '" + name_ + "' returned " + to_string(status);
  if (!log_->last_error.empty()) what += " (FMU: " + log_->last_error + ")";
  log_->last_error.clear();
  throw FmuCallError(what, status);
}

void FmuInstance::setup_experiment(double start_time, std::optional<double> stop_time,
                                   std::optional<double> tolerance) {
  check(api().fmi2SetupExperiment(component_, tolerance ? fmi2True : fmi2False,
                                  tolerance.value_or(0.0), start_time,
                                  stop_time ? fmi2True : fmi2False, stop_time.value_or(0.0)),
        "fmi2SetupExperiment");
}
void FmuInstance::enter_initialization_mode() {
  check(api().fmi2EnterInitializationMode(component_), "fmi2EnterInitializationMode");
}
void FmuInstance::exit_initialization_mode() {
  check(api().fmi2ExitInitializationMode(component_), "fmi2ExitInitializationMode");
}
fmi2Status FmuInstance::do_step(double t, double h, bool no_set_state_prior) {
  return check(api().fmi2DoStep(component_, t, h, no_set_state_prior ? fmi2True : fmi2False),
               "fmi2DoStep", true);
}
void FmuInstance::terminate() { check(api().fmi2Terminate(component_), "fmi2Terminate"); }

void FmuInstance::enable_log_categories(const std::vector<std::string>& categories) {
  if (categories.empty()) return;
  std::vector<fmi2String> names;
  names.reserve(categories.size());
  for (const std::string& c : categories) names.push_back(c.c_str());
  check(api().fmi2SetDebugLogging(component_, fmi2True, names.size(), names.data()),
        "fmi2SetDebugLogging");
}
void FmuInstance::reset() { check(api().fmi2Reset(component_), "fmi2Reset"); }
bool FmuInstance::terminated_status() {
  fmi2Boolean v = fmi2False;
  check(api().fmi2GetBooleanStatus(component_, fmi2Terminated, &v),
        "fmi2GetBooleanStatus(fmi2Terminated)");
  return v != fmi2False;
}
double FmuInstance::last_successful_time() {
  double v = 0.0;
  check(api().fmi2GetRealStatus(component_, fmi2LastSuccessfulTime, &v),
        "fmi2GetRealStatus(fmi2LastSuccessfulTime)");
  return v;
}

fmi2ValueReference FmuInstance::vr(const std::string& name) const {
  return fmu_.variable(name).value_reference;
}

double FmuInstance::get_real(fmi2ValueReference vr) {
  double v = 0;
  check(api().fmi2GetReal(component_, &vr, 1, &v), "fmi2GetReal");
  return v;
}
int FmuInstance::get_integer(fmi2ValueReference vr) {
  int v = 0;
  check(api().fmi2GetInteger(component_, &vr, 1, &v), "fmi2GetInteger");
  return v;
}
bool FmuInstance::get_boolean(fmi2ValueReference vr) {
  fmi2Boolean v = fmi2False;
  check(api().fmi2GetBoolean(component_, &vr, 1, &v), "fmi2GetBoolean");
  return v != fmi2False;
}
std::string FmuInstance::get_string(fmi2ValueReference vr) {
  fmi2String v = nullptr;
  check(api().fmi2GetString(component_, &vr, 1, &v), "fmi2GetString");
  return v ? v : "";
}
void FmuInstance::get_reals(const std::vector<fmi2ValueReference>& vrs, std::vector<double>& out) {
  out.resize(vrs.size());
  check(api().fmi2GetReal(component_, vrs.data(), vrs.size(), out.data()), "fmi2GetReal");
}
void FmuInstance::set_real(fmi2ValueReference vr, double value) {
  check(api().fmi2SetReal(component_, &vr, 1, &value), "fmi2SetReal");
}
void FmuInstance::set_integer(fmi2ValueReference vr, int value) {
  check(api().fmi2SetInteger(component_, &vr, 1, &value), "fmi2SetInteger");
}
void FmuInstance::set_boolean(fmi2ValueReference vr, bool value) {
  const fmi2Boolean b = value ? fmi2True : fmi2False;
  check(api().fmi2SetBoolean(component_, &vr, 1, &b), "fmi2SetBoolean");
}
void FmuInstance::set_string(fmi2ValueReference vr, const std::string& value) {
  const fmi2String s = value.c_str();
  check(api().fmi2SetString(component_, &vr, 1, &s), "fmi2SetString");
}
void FmuInstance::set_reals(const std::vector<fmi2ValueReference>& vrs,
                            const std::vector<double>& values) {
  check(api().fmi2SetReal(component_, vrs.data(), vrs.size(), values.data()), "fmi2SetReal");
}

fmi2FMUstate FmuInstance::get_state(fmi2FMUstate reuse) {
  require(can_save_state(), "canGetAndSetFMUstate", "fmi2GetFMUstate");
  fmi2FMUstate s = reuse;
  check(api().fmi2GetFMUstate(component_, &s), "fmi2GetFMUstate");
  if (s != reuse || reuse == nullptr) live_states_.push_back(s);
  return s;
}
void FmuInstance::set_state(fmi2FMUstate state) {
  require(can_save_state(), "canGetAndSetFMUstate", "fmi2SetFMUstate");
  check(api().fmi2SetFMUstate(component_, state), "fmi2SetFMUstate");
}
void FmuInstance::free_state(fmi2FMUstate& state) {
  if (state == nullptr) return;
  std::erase(live_states_, state);
  check(api().fmi2FreeFMUstate(component_, &state), "fmi2FreeFMUstate");
}
std::vector<char> FmuInstance::serialize_state(fmi2FMUstate state) {
  require(fmu_.capabilities().can_serialize_fmu_state, "canSerializeFMUstate",
          "fmi2SerializeFMUstate");
  std::size_t size = 0;
  check(api().fmi2SerializedFMUstateSize(component_, state, &size), "fmi2SerializedFMUstateSize");
  std::vector<char> bytes(size);
  check(api().fmi2SerializeFMUstate(component_, state, bytes.data(), size),
        "fmi2SerializeFMUstate");
  return bytes;
}
fmi2FMUstate FmuInstance::deserialize_state(const std::vector<char>& bytes) {
  require(fmu_.capabilities().can_serialize_fmu_state, "canSerializeFMUstate",
          "fmi2DeSerializeFMUstate");
  fmi2FMUstate s = nullptr;
  check(api().fmi2DeSerializeFMUstate(component_, bytes.data(), bytes.size(), &s),
        "fmi2DeSerializeFMUstate");
  live_states_.push_back(s);
  return s;
}

}  // namespace ff::master
