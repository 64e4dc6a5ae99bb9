#include "instance.hpp"

#include "state_frame.hpp"

#include <flexflight/fmi2/description_builder.hpp>
#include <flexflight/fmi2/resource_uri.hpp>

#include <algorithm>
#include <cmath>

namespace ff::fmi {

namespace {

fmi2Status to_fmi(Status s) {
  switch (s) {
    case Status::OK:
      return fmi2OK;
    case Status::Warning:
      return fmi2Warning;
    case Status::Discard:
      return fmi2Discard;
    case Status::Error:
      return fmi2Error;
    case Status::Fatal:
      return fmi2Fatal;
  }
  return fmi2Error;
}

const char* category_for(Status s) {
  switch (s) {
    case Status::Warning:
      return "logStatusWarning";
    case Status::Discard:
      return "logStatusDiscard";
    case Status::Error:
      return "logStatusError";
    case Status::Fatal:
      return "logStatusFatal";
    case Status::OK:
      return "logInfo";
  }
  return "logInfo";
}
}  // namespace

const char* to_string(FmuState s) {
  switch (s) {
    case FmuState::Instantiated:
      return "Instantiated";
    case FmuState::InitializationMode:
      return "InitializationMode";
    case FmuState::StepComplete:
      return "StepComplete";
    case FmuState::StepFailed:
      return "StepFailed";
    case FmuState::StepCanceled:
      return "StepCanceled";
    case FmuState::Terminated:
      return "Terminated";
    case FmuState::Error:
      return "Error";
    case FmuState::Fatal:
      return "Fatal";
  }
  return "?";
}

Instance::Instance(std::string name, const std::string& resource_location,
                   const fmi2CallbackFunctions* callbacks, bool logging_on)
    : logging_on_(logging_on) {
  if (callbacks != nullptr) callbacks_ = *callbacks;
  context_.instance_name = std::move(name);
  context_.logger = this;
  if (!resource_location.empty()) {
    try {
      context_.resources = path_from_file_uri(resource_location);
    } catch (const std::exception& e) {
      log(Status::Warning, "logStatusWarning",
          std::string(e.what()) + "; file parameters resolve against the working directory");
    }
  }
  create_model();
}

Instance::~Instance() = default;

void Instance::create_model() {
  model_ = ff::fmi::create_model(context_);
  description_ = build_model_description(*model_);
  outputs_always_finite_ = model_->info().outputs_always_finite;
  real_outputs_.clear();
  const auto& vars = model_->variables();
  for (std::size_t k = 0; k < vars.size(); ++k) {
    const md::ScalarVariable& v = vars.variable(k);
    if (v.type == md::VarType::Real && v.causality == md::Causality::Output)
      real_outputs_.emplace_back(vars.real_address(v.value_reference), &v);
  }
  state_ = FmuState::Instantiated;
  start_time_ = time_ = 0.0;
  stop_time_defined_ = false;
  first_step_size_ = 0.0;
  outputs_stale_ = true;
}

void Instance::log(Status status, const std::string& category, const std::string& message) {
  if (callbacks_.logger == nullptr) return;
  const std::string cat = category.empty() ? category_for(status) : category;
  if (disabled_categories_.count(cat) != 0) return;
  const bool always = status != Status::OK;  // warnings and errors go out unless disabled
  if (!always && !(logging_on_ && (enabled_categories_.empty() || enabled_categories_.count(cat))))
    return;
  std::string escaped;  // the message is a printf format for the importer
  escaped.reserve(message.size());
  for (char c : message) {
    escaped += c;
    if (c == '%') escaped += '%';
  }
  callbacks_.logger(callbacks_.componentEnvironment, context_.instance_name.c_str(), to_fmi(status),
                    cat.c_str(), escaped.c_str());
}

void Instance::log_call(const char* call) {
  if (logging_on_) log(Status::OK, "logCalls", call);
}

void Instance::require_state(unsigned allowed_mask, const char* function) const {
  if ((static_cast<unsigned>(state_) & allowed_mask) == 0)
    throw UsageError(std::string(function) + " is not allowed in state " + to_string(state_));
}

void Instance::set_debug_logging(bool on, std::size_t n, const fmi2String categories[]) {
  if (n > 0 && categories == nullptr) throw UsageError("categories is NULL");
  logging_on_ = on || logging_on_;
  if (n == 0) {
    logging_on_ = on;
    enabled_categories_.clear();
    disabled_categories_.clear();
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (categories[i] == nullptr) throw UsageError("category " + std::to_string(i) + " is NULL");
    const std::string cat = categories[i];
    const bool known =
        std::any_of(description_.log_categories.begin(), description_.log_categories.end(),
                    [&](const md::LogCategory& c) { return c.name == cat; });
    if (!known) throw UsageError("unknown log category '" + cat + "'");
    if (on) {
      enabled_categories_.insert(cat);
      disabled_categories_.erase(cat);
    } else {
      disabled_categories_.insert(cat);
      enabled_categories_.erase(cat);
    }
  }
}

void Instance::setup_experiment(bool tolerance_defined, double tolerance, double start_time,
                                bool stop_time_defined, double stop_time) {
  if (!std::isfinite(start_time)) throw UsageError("startTime is not finite");
  if (stop_time_defined && !(stop_time >= start_time))
    throw UsageError("stopTime " + std::to_string(stop_time) + " is before startTime " +
                     std::to_string(start_time));
  if (tolerance_defined && !(tolerance > 0)) throw UsageError("tolerance must be > 0");
  start_time_ = time_ = start_time;
  stop_time_defined_ = stop_time_defined;
  stop_time_ = stop_time;
  model_->setup_experiment(start_time,
                           stop_time_defined ? std::optional<double>(stop_time) : std::nullopt,
                           tolerance_defined ? std::optional<double>(tolerance) : std::nullopt);
}

void Instance::enter_initialization_mode() {
  model_->enter_initialization();
  state_ = FmuState::InitializationMode;
  outputs_stale_ = true;
}

void Instance::exit_initialization_mode() {
  try {
    model_->exit_initialization();
    check_outputs_finite();
  } catch (...) {
    state_ = FmuState::Error;
    throw;
  }
  outputs_stale_ = false;
  state_ = FmuState::StepComplete;
}

void Instance::terminate() {
  model_->terminate();
  state_ = FmuState::Terminated;
}

void Instance::reset() { create_model(); }

const md::ScalarVariable& Instance::variable(fmi2ValueReference vr, md::VarType type) const {
  const md::ScalarVariable* v = model_->variables().lookup(vr).first;
  if (v == nullptr) throw UsageError("unknown value reference " + std::to_string(vr));
  const bool integer_like = type == md::VarType::Integer && v->type == md::VarType::Enumeration;
  if (v->type != type && !integer_like)
    throw UsageError("value reference " + std::to_string(vr) + " ('" + v->name + "') is " +
                     md::to_string(v->type) + ", not " + md::to_string(type));
  return *v;
}

std::pair<const md::ScalarVariable*, double*> Instance::real_variable(fmi2ValueReference vr) const {
  const auto [v, storage] = model_->variables().lookup(vr);
  if (v == nullptr || v->type != md::VarType::Real)
    variable(vr, md::VarType::Real);  // throws, naming the reference and its type
  return {v, static_cast<double*>(storage)};
}

void Instance::check_settable(const md::ScalarVariable& v) const {
  using md::Causality;
  using md::Initial;
  if (v.variability == md::Variability::Constant)
    throw UsageError("'" + v.name + "' is a constant and cannot be set");
  const bool has_start = v.initial == Initial::Exact || v.initial == Initial::Approx;
  const bool input = v.causality == Causality::Input;
  switch (state_) {
    case FmuState::Instantiated:
    case FmuState::InitializationMode:
      if (!has_start && !input)
        throw UsageError("'" + v.name + "' (" + md::to_string(v.causality) +
                         ", initial=calculated) cannot be set");
      return;
    case FmuState::StepComplete:
      if (input) return;
      if (v.causality == Causality::Parameter && v.variability == md::Variability::Tunable) return;
      throw UsageError("'" + v.name + "' (" + md::to_string(v.causality) + ", " +
                       md::to_string(v.variability) + ") cannot be set after initialization");
    default:
      throw UsageError(std::string("setting values is not allowed in state ") + to_string(state_));
  }
}

void Instance::check_enumeration(const md::ScalarVariable& v, int value) const {
  const md::SimpleType* type = description_.find_type(v.declared_type);
  if (type == nullptr) return;
  for (const auto& item : type->items)
    if (item.value == value) return;
  throw UsageError("'" + v.name + "' = " + std::to_string(value) + " is no item of " +
                   v.declared_type);
}

void Instance::check_outputs_finite() const {
  if (!outputs_always_finite_) return;
  for (const auto& [value, v] : real_outputs_)
    if (!std::isfinite(*value))
      throw std::runtime_error("output '" + v->name + "' = " + std::to_string(*value) +
                               " is not finite");
}

void Instance::refresh_outputs() {
  if (!outputs_stale_) return;
  if (state_ == FmuState::InitializationMode || state_ == FmuState::StepComplete)
    model_->compute_outputs();
  outputs_stale_ = false;
}

#define FF_CHECK_ARRAYS(n, vr, value) \
  if ((n) > 0 && ((vr) == nullptr || (value) == nullptr)) throw UsageError("vr or value is NULL")

void Instance::get_real(const fmi2ValueReference vr[], std::size_t n, fmi2Real value[]) {
  FF_CHECK_ARRAYS(n, vr, value);
  refresh_outputs();
  for (std::size_t i = 0; i < n; ++i) value[i] = *real_variable(vr[i]).second;
}
void Instance::get_integer(const fmi2ValueReference vr[], std::size_t n, fmi2Integer value[]) {
  FF_CHECK_ARRAYS(n, vr, value);
  refresh_outputs();
  for (std::size_t i = 0; i < n; ++i) {
    variable(vr[i], md::VarType::Integer);
    value[i] = model_->variables().get_integer(vr[i]);
  }
}
void Instance::get_boolean(const fmi2ValueReference vr[], std::size_t n, fmi2Boolean value[]) {
  FF_CHECK_ARRAYS(n, vr, value);
  refresh_outputs();
  for (std::size_t i = 0; i < n; ++i) {
    variable(vr[i], md::VarType::Boolean);
    value[i] = model_->variables().get_boolean(vr[i]) ? fmi2True : fmi2False;
  }
}
void Instance::get_string(const fmi2ValueReference vr[], std::size_t n, fmi2String value[]) {
  FF_CHECK_ARRAYS(n, vr, value);
  refresh_outputs();
  for (std::size_t i = 0; i < n; ++i) {
    variable(vr[i], md::VarType::String);
    value[i] = model_->variables().get_string(vr[i]).c_str();
  }
}

void Instance::set_real(const fmi2ValueReference vr[], std::size_t n, const fmi2Real value[]) {
  FF_CHECK_ARRAYS(n, vr, value);
  for (std::size_t i = 0; i < n; ++i) {  // all checked before any is set
    const md::ScalarVariable& v = *real_variable(vr[i]).first;
    check_settable(v);
    const std::string problem = md::VariableTable::check_real(v, value[i]);
    if (!problem.empty()) throw UsageError(problem);
  }
  for (std::size_t i = 0; i < n; ++i) *real_variable(vr[i]).second = value[i];
  outputs_stale_ = n > 0 || outputs_stale_;
}
void Instance::set_integer(const fmi2ValueReference vr[], std::size_t n,
                           const fmi2Integer value[]) {
  FF_CHECK_ARRAYS(n, vr, value);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& v = variable(vr[i], md::VarType::Integer);
    check_settable(v);
    if ((v.min && value[i] < *v.min) || (v.max && value[i] > *v.max))
      throw UsageError("'" + v.name + "' = " + std::to_string(value[i]) + " is out of its range");
    if (v.type == md::VarType::Enumeration) check_enumeration(v, value[i]);
  }
  for (std::size_t i = 0; i < n; ++i) model_->variables().set_integer(vr[i], value[i]);
  outputs_stale_ = n > 0 || outputs_stale_;
}
void Instance::set_boolean(const fmi2ValueReference vr[], std::size_t n,
                           const fmi2Boolean value[]) {
  FF_CHECK_ARRAYS(n, vr, value);
  for (std::size_t i = 0; i < n; ++i) check_settable(variable(vr[i], md::VarType::Boolean));
  for (std::size_t i = 0; i < n; ++i) model_->variables().set_boolean(vr[i], value[i] != fmi2False);
  outputs_stale_ = n > 0 || outputs_stale_;
}
void Instance::set_string(const fmi2ValueReference vr[], std::size_t n, const fmi2String value[]) {
  FF_CHECK_ARRAYS(n, vr, value);
  for (std::size_t i = 0; i < n; ++i) {
    check_settable(variable(vr[i], md::VarType::String));
    if (value[i] == nullptr) throw UsageError("string value " + std::to_string(i) + " is NULL");
  }
  for (std::size_t i = 0; i < n; ++i) model_->variables().set_string(vr[i], value[i]);
  outputs_stale_ = n > 0 || outputs_stale_;
}

Instance::ParsedState Instance::current_state() const {
  ParsedState p;
  p.state = state_;
  p.start_time = start_time_;
  p.time = time_;
  p.stop_time_defined = stop_time_defined_;
  p.stop_time = stop_time_;
  p.first_step_size = first_step_size_;
  p.outputs_stale = outputs_stale_;
  md::ByteWriter vars;
  model_->variables().save(vars);
  p.variables = vars.take();
  md::ByteWriter model_part;
  model_->save_state(model_part);
  p.model = model_part.take();
  return p;
}

std::vector<char> Instance::save_bytes() const {
  ParsedState p = current_state();
  md::ByteWriter layer;
  layer.reserve(64);  // also keeps GCC 12 from a false -Warray-bounds on the puts below
  layer.put(static_cast<std::uint32_t>(p.state));
  layer.put(p.start_time);
  layer.put(p.time);
  layer.put(p.stop_time_defined);
  layer.put(p.stop_time);
  layer.put(p.first_step_size);
  layer.put(p.outputs_stale);
  return frame_state(description_.guid, {layer.take(), std::move(p.variables), std::move(p.model)});
}

SavedState* Instance::get_fmu_state(SavedState* reuse) {
  auto bytes = save_bytes();
  if (reuse != nullptr) {
    reuse->bytes = std::move(bytes);
    return reuse;
  }
  return new SavedState{std::move(bytes)};
}

Instance::ParsedState Instance::parse_state(const SavedState& s) const {
  ParsedState p;
  try {
    auto sections = unframe_state(s.bytes, description_.guid, 3);
    md::ByteReader in(sections[0]);
    const auto word = in.get<std::uint32_t>();
    constexpr std::uint32_t kRestorable = (1u << 7) - 1;  // every state but Fatal
    if (word == 0 || (word & (word - 1)) != 0 || (word & ~kRestorable) != 0)
      throw std::runtime_error("FMU state holds an invalid state-machine word " +
                               std::to_string(word));
    p.state = static_cast<FmuState>(word);
    p.start_time = in.get<double>();
    p.time = in.get<double>();
    p.stop_time_defined = in.get<bool>();
    p.stop_time = in.get<double>();
    p.first_step_size = in.get<double>();
    p.outputs_stale = in.get<bool>();
    in.expect_end("the FMU state's layer section");
    if (!std::isfinite(p.start_time) || !std::isfinite(p.time) || p.time < p.start_time)
      throw std::runtime_error("FMU state holds an invalid time");
    if (p.stop_time_defined && !(p.stop_time >= p.time))
      throw std::runtime_error("FMU state holds a stop time before its time");
    if (!std::isfinite(p.first_step_size) || p.first_step_size < 0)
      throw std::runtime_error("FMU state holds an invalid step size");
    model_->variables().check_saved(md::ByteReader(sections[1]));
    p.variables = std::move(sections[1]);
    p.model = std::move(sections[2]);
  } catch (const std::runtime_error& e) {
    throw UsageError(e.what());
  }
  return p;
}

void Instance::check_saved_state(const SavedState& s) const { parse_state(s); }

void Instance::apply_state(const ParsedState& p) {
  md::ByteReader vars(p.variables);
  model_->variables().restore(vars);
  md::ByteReader model_in(p.model);
  model_->restore_state(model_in);
  model_in.expect_end("the FMU state's model section");
  model_->clear_input_derivatives();
  state_ = p.state;
  start_time_ = p.start_time;
  time_ = p.time;
  stop_time_defined_ = p.stop_time_defined;
  stop_time_ = p.stop_time;
  first_step_size_ = p.first_step_size;
  outputs_stale_ = p.outputs_stale;
}

void Instance::set_fmu_state(const SavedState& s) {
  const ParsedState p = parse_state(s);  // everything checked before anything changes
  const ParsedState before = current_state();
  try {
    apply_state(p);
  } catch (...) {
    // The model refused its part: all of it back as it was (or Error).
    try {
      apply_state(before);
    } catch (...) {
      state_ = FmuState::Error;
    }
    throw;
  }
}

void Instance::directional_derivative(const fmi2ValueReference unknown[], std::size_t n_unknown,
                                      const fmi2ValueReference known[], std::size_t n_known,
                                      const fmi2Real dv_known[], fmi2Real dv_unknown[]) {
  if (!description_.co_simulation->provides_directional_derivative)
    throw UsageError("this FMU does not provide directional derivatives");
  if ((n_unknown > 0 && (unknown == nullptr || dv_unknown == nullptr)) ||
      (n_known > 0 && (known == nullptr || dv_known == nullptr)))
    throw UsageError("an argument array is NULL");
  auto& vars = model_->variables();
  double scale = 1.0, seed = 0.0;
  for (std::size_t j = 0; j < n_known; ++j) {
    variable(known[j], md::VarType::Real);
    scale = std::max(scale, std::abs(vars.get_real(known[j])));
    seed = std::max(seed, std::abs(dv_known[j]));
  }
  for (std::size_t i = 0; i < n_unknown; ++i) variable(unknown[i], md::VarType::Real);
  if (seed == 0.0) {
    std::fill(dv_unknown, dv_unknown + n_unknown, 0.0);
    return;
  }
  // Central difference along the seed, then everything put back as it was.
  const SavedState saved{save_bytes()};
  const double eps = 1e-6 * scale / seed;
  std::vector<double> base(n_known), plus(n_unknown);
  for (std::size_t j = 0; j < n_known; ++j) base[j] = vars.get_real(known[j]);
  auto evaluate = [&](double sign, std::vector<double>& out) {
    for (std::size_t j = 0; j < n_known; ++j)
      vars.set_real(known[j], base[j] + sign * eps * dv_known[j]);
    model_->compute_outputs();
    out.resize(n_unknown);
    for (std::size_t i = 0; i < n_unknown; ++i) out[i] = vars.get_real(unknown[i]);
  };
  std::vector<double> minus;
  evaluate(+1.0, plus);
  evaluate(-1.0, minus);
  for (std::size_t i = 0; i < n_unknown; ++i) dv_unknown[i] = (plus[i] - minus[i]) / (2 * eps);
  set_fmu_state(saved);
}

void Instance::set_input_derivatives(const fmi2ValueReference vr[], std::size_t n,
                                     const fmi2Integer order[], const fmi2Real value[]) {
  if (!description_.co_simulation->can_interpolate_inputs)
    throw UsageError("this FMU cannot interpolate inputs (canInterpolateInputs=false)");
  if (n > 0 && (vr == nullptr || order == nullptr || value == nullptr))
    throw UsageError("an argument array is NULL");
  for (std::size_t i = 0; i < n; ++i) {
    const auto& v = variable(vr[i], md::VarType::Real);
    if (v.causality != md::Causality::Input) throw UsageError("'" + v.name + "' is not an input");
    if (order[i] < 1) throw UsageError("derivative order must be >= 1");
  }
  for (std::size_t i = 0; i < n; ++i) model_->set_input_derivative(vr[i], order[i], value[i]);
}

void Instance::get_output_derivatives(const fmi2ValueReference vr[], std::size_t n,
                                      const fmi2Integer order[], fmi2Real value[]) {
  if (n > 0 && (vr == nullptr || order == nullptr || value == nullptr))
    throw UsageError("an argument array is NULL");
  const int max_order = description_.co_simulation->max_output_derivative_order;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& v = variable(vr[i], md::VarType::Real);
    if (v.causality != md::Causality::Output) throw UsageError("'" + v.name + "' is not an output");
    if (order[i] < 1 || order[i] > max_order)
      throw UsageError("derivative order " + std::to_string(order[i]) +
                       " is outside 1..maxOutputDerivativeOrder=" + std::to_string(max_order));
    value[i] = model_->output_derivative(vr[i], order[i]);
  }
}

void Instance::do_step(double t, double h) {
  if (!std::isfinite(h) || !(h > 0.0))
    throw UsageError("communicationStepSize must be > 0, got " + std::to_string(h));
  if (!std::isfinite(t) || !std::isfinite(t + h))
    throw UsageError("currentCommunicationPoint " + std::to_string(t) + " (+ step " +
                     std::to_string(h) + ") is not finite");
  const double tol = 1e-9 * std::max(1.0, std::abs(time_));
  if (!(std::abs(t - time_) <= tol))
    throw UsageError("currentCommunicationPoint " + std::to_string(t) +
                     " differs from the FMU's time " + std::to_string(time_));
  if (stop_time_defined_ && t + h > stop_time_ + tol)
    throw UsageError("the step to " + std::to_string(t + h) + " goes past stopTime " +
                     std::to_string(stop_time_));
  const auto& cs = *description_.co_simulation;
  if (first_step_size_ == 0.0) first_step_size_ = h;
  if (!cs.can_handle_variable_communication_step_size &&
      std::abs(h - first_step_size_) > 1e-12 * first_step_size_)
    throw UsageError("this FMU needs a constant communication step size");
  refresh_outputs();
  try {
    model_->do_step(time_, h);
    check_outputs_finite();
  } catch (...) {
    model_->clear_input_derivatives();
    state_ = FmuState::Error;
    throw;
  }
  model_->clear_input_derivatives();
  time_ = t + h;
  outputs_stale_ = false;
}

}  // namespace ff::fmi
