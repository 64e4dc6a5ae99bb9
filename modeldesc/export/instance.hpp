// One FMU instance: the FMI 2.0 co-simulation state machine, logging, FMU
// state, and the calls into the model. Used only by fmi2_functions.cpp.
#pragma once

#include "flexflight/fmi2/fmi2.h"

#include <flexflight/fmi2/model.hpp>
#include <flexflight/modeldesc/model_description.hpp>

#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace ff::fmi {

// A call that breaks the standard (wrong state, NULL pointer, unknown value
// reference...): fmi2Error, the instance keeps its state.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class FmuState : unsigned {
  Instantiated = 1u << 0,
  InitializationMode = 1u << 1,
  StepComplete = 1u << 2,
  StepFailed = 1u << 3,
  StepCanceled = 1u << 4,
  Terminated = 1u << 5,
  Error = 1u << 6,
  Fatal = 1u << 7,
};
const char* to_string(FmuState s);

// A saved FMU state (fmi2FMUstate points to one).
struct SavedState {
  std::vector<char> bytes;
};

class Instance final : public Logger {
 public:
  Instance(std::string name, const std::string& resource_location,
           const fmi2CallbackFunctions* callbacks, bool logging_on);
  ~Instance() override;

  // Logger
  void log(Status status, const std::string& category, const std::string& message) override;
  void log_call(const char* call);  // the message is made only when logging is on

  const std::string& name() const { return context_.instance_name; }
  const std::string& guid() const { return description_.guid; }
  FmuState state() const { return state_; }
  void require_state(unsigned allowed_mask, const char* function) const;
  void enter_error_state() { state_ = FmuState::Error; }
  void enter_fatal_state() { state_ = FmuState::Fatal; }

  void set_debug_logging(bool on, std::size_t n, const fmi2String categories[]);
  void setup_experiment(bool tolerance_defined, double tolerance, double start_time,
                        bool stop_time_defined, double stop_time);
  void enter_initialization_mode();
  void exit_initialization_mode();
  void terminate();
  void reset();

  void get_real(const fmi2ValueReference vr[], std::size_t n, fmi2Real value[]);
  void get_integer(const fmi2ValueReference vr[], std::size_t n, fmi2Integer value[]);
  void get_boolean(const fmi2ValueReference vr[], std::size_t n, fmi2Boolean value[]);
  void get_string(const fmi2ValueReference vr[], std::size_t n, fmi2String value[]);
  void set_real(const fmi2ValueReference vr[], std::size_t n, const fmi2Real value[]);
  void set_integer(const fmi2ValueReference vr[], std::size_t n, const fmi2Integer value[]);
  void set_boolean(const fmi2ValueReference vr[], std::size_t n, const fmi2Boolean value[]);
  void set_string(const fmi2ValueReference vr[], std::size_t n, const fmi2String value[]);

  SavedState* get_fmu_state(SavedState* reuse);
  void set_fmu_state(const SavedState& s);
  void check_saved_state(const SavedState& s) const;

  void directional_derivative(const fmi2ValueReference unknown[], std::size_t n_unknown,
                              const fmi2ValueReference known[], std::size_t n_known,
                              const fmi2Real dv_known[], fmi2Real dv_unknown[]);
  void set_input_derivatives(const fmi2ValueReference vr[], std::size_t n,
                             const fmi2Integer order[], const fmi2Real value[]);
  void get_output_derivatives(const fmi2ValueReference vr[], std::size_t n,
                              const fmi2Integer order[], fmi2Real value[]);
  void do_step(double t, double h);
  double last_successful_time() const { return time_; }
  bool terminated() const { return state_ == FmuState::Terminated; }

 private:
  void create_model();
  const md::ScalarVariable& variable(fmi2ValueReference vr, md::VarType type) const;
  // A Real variable and its value, checked as variable() does, in one lookup.
  std::pair<const md::ScalarVariable*, double*> real_variable(fmi2ValueReference vr) const;
  void check_settable(const md::ScalarVariable& v) const;
  void refresh_outputs();
  void check_enumeration(const md::ScalarVariable& v, int value) const;
  // std::runtime_error naming the first non-finite Real output.
  void check_outputs_finite() const;
  // FMU state: the layer's fields, the variables and the model's own part.
  struct ParsedState {
    FmuState state = FmuState::Instantiated;
    double start_time = 0.0, time = 0.0, stop_time = 0.0, first_step_size = 0.0;
    bool stop_time_defined = false, outputs_stale = true;
    std::vector<char> variables, model;
  };
  ParsedState current_state() const;
  std::vector<char> save_bytes() const;
  ParsedState parse_state(const SavedState& s) const;  // UsageError saying what is wrong
  void apply_state(const ParsedState& p);

  fmi2CallbackFunctions callbacks_{};
  ModelContext context_;
  std::unique_ptr<Model> model_;
  md::ModelDescription description_;
  std::set<std::string> enabled_categories_;
  std::set<std::string> disabled_categories_;
  bool logging_on_ = false;

  FmuState state_ = FmuState::Instantiated;
  double start_time_ = 0.0;
  double time_ = 0.0;
  bool stop_time_defined_ = false;
  double stop_time_ = 0.0;
  double first_step_size_ = 0.0;
  bool outputs_stale_ = true;
  bool outputs_always_finite_ = true;
  // The Real outputs (value and variable), for check_outputs_finite() after every step.
  std::vector<std::pair<const double*, const md::ScalarVariable*>> real_outputs_;
};

}  // namespace ff::fmi
