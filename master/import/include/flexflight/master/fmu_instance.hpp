// One instance of an imported FMU, used through the fmi2 C API only. Every
// call's status is checked: fmi2Error/fmi2Fatal (and fmi2Discard where the
// call cannot be discarded) throw FmuCallError naming instance and function.
#pragma once

#include <flexflight/master/imported_fmu.hpp>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ff::master {

class FmuCallError : public std::runtime_error {
 public:
  FmuCallError(const std::string& what, fmi2Status status)
      : std::runtime_error(what), status_(status) {}
  fmi2Status status() const { return status_; }

 private:
  fmi2Status status_;
};

// Receives the FMU's log messages (already formatted).
using LogSink = std::function<void(const std::string& instance, fmi2Status status,
                                   const std::string& category, const std::string& message)>;

// Writes "[instance] status category: message" to stderr, for messages of
// status `min_status` or worse (fmi2OK: everything).
LogSink stderr_log_sink(fmi2Status min_status = fmi2OK);
const char* to_string(fmi2Status status);

// What the logger callback receives as componentEnvironment.
struct FmuLogContext {
  LogSink sink;
  std::string last_error;  // the last message of status fmi2Error or worse
};

class FmuInstance {
 public:
  FmuInstance(const ImportedFmu& fmu, const std::string& instance_name,
              LogSink sink = stderr_log_sink(), bool logging_on = false);
  ~FmuInstance();
  FmuInstance(const FmuInstance&) = delete;
  FmuInstance& operator=(const FmuInstance&) = delete;

  const std::string& name() const { return name_; }
  const ImportedFmu& fmu() const { return fmu_; }
  const Fmi2Api& api() const { return fmu_.api(); }
  fmi2Component component() const { return component_; }

  void setup_experiment(double start_time, std::optional<double> stop_time = std::nullopt,
                        std::optional<double> tolerance = std::nullopt);
  void enter_initialization_mode();
  void exit_initialization_mode();
  // Returns fmi2OK, fmi2Warning or fmi2Discard; throws on fmi2Error/fmi2Fatal.
  fmi2Status do_step(double t, double h, bool no_set_state_prior = false);
  void terminate();
  void reset();
  // fmi2SetDebugLogging(true) for these categories only (each must be one the FMU declares).
  void enable_log_categories(const std::vector<std::string>& categories);
  // After fmi2Discard from fmi2DoStep (FMI 2.0 CS): whether the FMU wants the
  // simulation to end (fmi2GetBooleanStatus(fmi2Terminated)), and the time it
  // reached (fmi2GetRealStatus(fmi2LastSuccessfulTime)).
  bool terminated_status();
  double last_successful_time();

  fmi2ValueReference vr(const std::string& name) const;
  double get_real(fmi2ValueReference vr);
  int get_integer(fmi2ValueReference vr);
  bool get_boolean(fmi2ValueReference vr);
  std::string get_string(fmi2ValueReference vr);
  void get_reals(const std::vector<fmi2ValueReference>& vrs, std::vector<double>& out);
  void set_real(fmi2ValueReference vr, double value);
  void set_integer(fmi2ValueReference vr, int value);
  void set_boolean(fmi2ValueReference vr, bool value);
  void set_string(fmi2ValueReference vr, const std::string& value);
  void set_reals(const std::vector<fmi2ValueReference>& vrs, const std::vector<double>& values);
  double get_real(const std::string& name) { return get_real(vr(name)); }
  void set_real(const std::string& name, double value) { set_real(vr(name), value); }

  // Input derivatives for the coming step (canInterpolateInputs) and output
  // derivatives at the current point (order <= maxOutputDerivativeOrder).
  // Both throw FmuCallError when the FMU lacks the capability.
  void set_real_input_derivatives(const std::vector<fmi2ValueReference>& vrs,
                                  const std::vector<fmi2Integer>& orders,
                                  const std::vector<double>& values);
  void get_real_output_derivatives(const std::vector<fmi2ValueReference>& vrs,
                                   const std::vector<fmi2Integer>& orders,
                                   std::vector<double>& values);

  // FMU state (canGetAndSetFMUstate, canSerializeFMUstate); FmuCallError when
  // the FMU does not declare the capability. States not freed by free_state are
  // freed by the destructor, before fmi2FreeInstance.
  bool can_save_state() const { return fmu_.capabilities().can_get_and_set_fmu_state; }
  fmi2FMUstate get_state(fmi2FMUstate reuse = nullptr);
  void set_state(fmi2FMUstate state);
  void free_state(fmi2FMUstate& state);
  std::vector<char> serialize_state(fmi2FMUstate state);
  fmi2FMUstate deserialize_state(const std::vector<char>& bytes);

  // Throws FmuCallError for fmi2Error/fmi2Fatal (and fmi2Discard unless allowed).
  fmi2Status check(fmi2Status status, const char* function, bool discard_ok = false) const;

 private:
  void require(bool capability, const char* flag, const char* function) const;

  const ImportedFmu& fmu_;
  std::string name_;
  std::unique_ptr<FmuLogContext> log_;
  fmi2CallbackFunctions callbacks_{};
  fmi2Component component_ = nullptr;
  std::vector<fmi2FMUstate> live_states_;  // handed out, not yet freed
};

}  // namespace ff::master
