#include "call_sequence.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace ff::fuzz {

namespace {

using md::Causality;
using md::VarType;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr unsigned kAll = 1 | 2 | 4 | 8 | 16;  // every state but Fatal
constexpr unsigned kGet = 2 | 4 | 8 | 16;      // Init, Step, Term, Err

void logger(fmi2ComponentEnvironment env, fmi2String, fmi2Status, fmi2String, fmi2String message,
            ...) {
  char buf[512];
  va_list args;
  va_start(args, message);
  std::vsnprintf(buf, sizeof buf, message, args);  // the message is a format: exercise it
  va_end(args);
  *static_cast<std::string*>(env) = buf;
}

std::string num(double x) {
  std::ostringstream o;
  o.precision(17);
  o << x;
  return o.str();
}

bool has_start(const md::ScalarVariable& v) {
  if (v.initial == md::Initial::Exact || v.initial == md::Initial::Approx) return true;
  return v.initial == md::Initial::Unset && v.causality == Causality::Parameter;
}

}  // namespace

CallSequence::CallSequence(const master::ImportedFmu& fmu, std::uint64_t seed,
                           const FuzzOptions& options, Tally& tally)
    : fmu_(fmu), api_(fmu.api()), options_(options), tally_(tally), rng_(seed) {
  for (const auto& v : fmu_.description().variables)
    by_type_[static_cast<int>(v.type == VarType::Enumeration ? VarType::Integer : v.type)]
        .push_back(&v);
}

CallSequence::~CallSequence() {
  if (c_ != nullptr) api_.fmi2FreeInstance(c_);
}

void CallSequence::call(const std::string& what, unsigned legal, bool must_fail, int status) {
  ++tally_.calls;
  log_.push_back(what + " -> " + std::to_string(status) +
                 (status == fmi2OK ? "" : " [" + last_message_.substr(0, 160) + "]"));
  if (status == fmi2OK)
    ++tally_.ok;
  else if (status == fmi2Fatal)
    ++tally_.fatal;
  else
    ++tally_.refused;
  const bool fail_required = must_fail || (legal & possible_) == 0;
  if (status == fmi2OK && fail_required && violation_.empty()) {
    ++tally_.ok_where_error_required;
    violation_ = "fmi2OK where the standard requires an error: " + what;
  }
  if (status == fmi2Fatal) {
    possible_ = Fatal;
  } else if (status == fmi2OK) {
    possible_ &= legal;
  } else if (!fail_required) {
    possible_ |= Err;  // a legal call the model refused
  }
}

bool CallSequence::settable(const md::ScalarVariable& v, unsigned state) const {
  return (settable_states(v) & state) != 0;
}

unsigned CallSequence::settable_states(const md::ScalarVariable& v) const {
  if (v.variability == md::Variability::Constant) return 0;
  const bool input = v.causality == Causality::Input;
  unsigned s = 0;
  if (has_start(v) || input) s |= Inst | Init;
  if (input || (v.causality == Causality::Parameter && v.variability == md::Variability::Tunable))
    s |= Step;
  return s;
}

const md::ScalarVariable& CallSequence::pick(VarType type, bool settable_only) {
  const auto& all = by_type_[static_cast<int>(type)];
  if (all.empty()) throw std::logic_error("the FMU has no variable of the type picked");
  if (settable_only) {
    std::vector<const md::ScalarVariable*> s;
    for (const auto* v : all)
      if (settable_states(*v) != 0) s.push_back(v);
    if (!s.empty()) return *s[index(s.size())];
  }
  return *all[index(all.size())];
}

double CallSequence::real_value(const md::ScalarVariable& v, bool& must_fail) {
  const double start = std::holds_alternative<double>(v.start) ? std::get<double>(v.start) : 0.0;
  double x = 0.0;
  const double r = uniform(0.0, 1.0);
  if (r < 0.35) {
    x = start * (chance(0.5) ? 1.0 : uniform(0.5, 2.0)) + (chance(0.3) ? uniform(-1, 1) : 0.0);
  } else if (r < 0.55) {
    x = uniform(-1.0, 1.0) * std::pow(10.0, uniform(-3.0, 3.0));
  } else if (r < 0.65 && (v.min || v.max)) {
    const bool lower = v.min && (!v.max || chance(0.5));
    const double b = lower ? *v.min : *v.max;
    x = chance(0.5) ? b : std::nextafter(b, lower ? -kInf : kInf);  // just outside
  } else if (r < 0.75) {
    const double special[] = {0.0, -0.0, 1.0, -1.0, 1e-300, 1e100, -1e100, 1e300, -1e300, 1e-10};
    x = special[index(std::size(special))];
  } else if (r < 0.80) {
    const double bad[] = {kNan, kInf, -kInf};
    x = bad[index(3)];
  } else {
    x = (chance(0.5) ? 1.0 : -1.0) * std::pow(10.0, uniform(-10.0, chance(0.2) ? 100.0 : 8.0));
  }
  const bool bounded = v.causality == Causality::Parameter || v.causality == Causality::Input;
  if (bounded && (!std::isfinite(x) || (v.min && x < *v.min) || (v.max && x > *v.max)))
    must_fail = true;
  return x;
}

int CallSequence::integer_value(const md::ScalarVariable& v, bool& must_fail) {
  int x = 0;
  if (v.type == VarType::Enumeration) {
    const md::SimpleType* t = fmu_.description().find_type(v.declared_type);
    std::vector<int> items;
    if (t != nullptr)
      for (const auto& i : t->items)
        if (options_.allow_cfd || v.name != "model" || i.value != 3) items.push_back(i.value);
    if (!items.empty() && chance(0.85)) return items[index(items.size())];
    const int odd[] = {0, -1, 99, std::numeric_limits<int>::max()};
    x = odd[index(4)];
    if (t != nullptr &&
        std::none_of(t->items.begin(), t->items.end(), [&](const auto& i) { return i.value == x; }))
      must_fail = true;
  } else {
    const double r = uniform(0.0, 1.0);
    const int start = std::holds_alternative<int>(v.start) ? std::get<int>(v.start) : 0;
    if (r < 0.4)
      x = start;
    else if (r < 0.8)
      x = static_cast<int>(uniform(-3.0, 40.0));
    else {
      const int odd[] = {std::numeric_limits<int>::max(), std::numeric_limits<int>::min(),
                         1'000'000, 1 << 30, -1};
      x = odd[index(std::size(odd))];
    }
  }
  if ((v.min && x < *v.min) || (v.max && x > *v.max)) must_fail = true;
  return x;
}

std::string CallSequence::string_value(const md::ScalarVariable& v) {
  const std::string start =
      std::holds_alternative<std::string>(v.start) ? std::get<std::string>(v.start) : "";
  const std::string pool[] = {start,
                              start,
                              "",
                              "missing.csv",
                              "/dev/zero",
                              "/",
                              "/etc/passwd",
                              "../../../escape",
                              "%s%n%s%x",
                              std::string(5000, 'a')};
  return pool[index(std::size(pool))];
}

std::vector<char> CallSequence::snapshot() {
  fmi2FMUstate s = nullptr;
  std::vector<char> bytes;
  if (api_.fmi2GetFMUstate(c_, &s) != fmi2OK) return bytes;
  std::size_t n = 0;
  if (api_.fmi2SerializedFMUstateSize(c_, s, &n) == fmi2OK) {
    bytes.resize(n);
    if (api_.fmi2SerializeFMUstate(c_, s, bytes.data(), n) != fmi2OK) bytes.clear();
  }
  api_.fmi2FreeFMUstate(c_, &s);
  return bytes;
}

void CallSequence::check_outputs(const char* after) {
  std::vector<fmi2ValueReference> vrs;
  for (const auto* v : by_type_[static_cast<int>(VarType::Real)])
    if (v->causality == Causality::Output) vrs.push_back(v->value_reference);
  std::vector<double> out(vrs.size());
  if (vrs.empty() || api_.fmi2GetReal(c_, vrs.data(), vrs.size(), out.data()) != fmi2OK) return;
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (std::isfinite(out[i])) continue;
    ++tally_.non_finite_outputs;
    if (violation_.empty())
      violation_ = std::string("fmi2OK from ") + after + " with a non-finite output (vr " +
                   std::to_string(vrs[i]) + " = " + num(out[i]) + ")";
    return;
  }
}

void CallSequence::happy_start() {
  const int n = static_cast<int>(index(6));
  for (int i = 0; i < n; ++i) set_values();
  const int st = api_.fmi2SetupExperiment(c_, fmi2False, 0.0, 0.0, fmi2False, 0.0);
  call("fmi2SetupExperiment(0)", Inst, false, st);
  if (st == fmi2OK) time_ = 0.0, stop_time_ = 1e300;
  const int en = api_.fmi2EnterInitializationMode(c_);
  call("fmi2EnterInitializationMode", Inst, false, en);
  if (en == fmi2OK) possible_ = Init;
  if (chance(0.5)) set_values();
  const int ex = api_.fmi2ExitInitializationMode(c_);
  call("fmi2ExitInitializationMode", Init, false, ex);
  if (ex == fmi2OK) {
    possible_ = Step;
    check_outputs("fmi2ExitInitializationMode");
  }
}

void CallSequence::set_values() {
  const double r = uniform(0.0, 1.0);
  fmi2Status st = fmi2OK;
  bool must_fail = false;
  std::string what;
  unsigned legal = 0;
  if (r < 0.05) {  // NULL arrays with n > 0
    st = chance(0.5) ? api_.fmi2SetReal(c_, nullptr, 2, nullptr)
                     : api_.fmi2SetInteger(c_, nullptr, 1, nullptr);
    call("fmi2Set* with NULL arrays", kAll, true, st);
    return;
  }
  if (r < 0.10) {  // an unknown value reference, or one of another type
    const fmi2ValueReference vr = chance(0.5) ? 0u : 999'999u;
    const double x = 1.0;
    call("fmi2SetReal(unknown vr)", kAll, true, api_.fmi2SetReal(c_, &vr, 1, &x));
    if (by_type_[static_cast<int>(VarType::Integer)].empty()) return;
    const auto& other = pick(VarType::Integer, false);  // a Real call on an Integer
    const fmi2ValueReference ovr = other.value_reference;
    call("fmi2SetReal(Integer '" + other.name + "')", kAll, true,
         api_.fmi2SetReal(c_, &ovr, 1, &x));
    return;
  }
  const double kind = uniform(0.0, 1.0);
  VarType type = kind < 0.6   ? VarType::Real
                 : kind < 0.8 ? VarType::Integer
                 : kind < 0.9 ? VarType::Boolean
                              : VarType::String;
  if (by_type_[static_cast<int>(type)].empty()) type = VarType::Real;
  const auto& v = pick(type, chance(0.85));
  const fmi2ValueReference vr = v.value_reference;
  legal = settable_states(v);
  if (legal == 0) must_fail = true;
  switch (type) {
    case VarType::Real: {
      const double x = real_value(v, must_fail);
      what = "fmi2SetReal('" + v.name + "' = " + num(x) + ")";
      st = api_.fmi2SetReal(c_, &vr, 1, &x);
      break;
    }
    case VarType::Integer: {
      const int x = integer_value(v, must_fail);
      what = "fmi2SetInteger('" + v.name + "' = " + std::to_string(x) + ")";
      st = api_.fmi2SetInteger(c_, &vr, 1, &x);
      break;
    }
    case VarType::Boolean: {
      const fmi2Boolean x = chance(0.8) ? static_cast<fmi2Boolean>(index(2)) : 7;
      what = "fmi2SetBoolean('" + v.name + "' = " + std::to_string(x) + ")";
      st = api_.fmi2SetBoolean(c_, &vr, 1, &x);
      break;
    }
    default: {
      const bool null_string = chance(0.05);
      const std::string x = string_value(v);
      const fmi2String p = null_string ? nullptr : x.c_str();
      if (null_string) must_fail = true;
      what = "fmi2SetString('" + v.name + "' = '" + x.substr(0, 40) + "')";
      st = api_.fmi2SetString(c_, &vr, 1, &p);
      break;
    }
  }
  call(what, legal == 0 ? kAll : legal, must_fail, st);
}

void CallSequence::get_values() {
  const double r = uniform(0.0, 1.0);
  if (r < 0.1) {
    double x = 0;
    const fmi2ValueReference vr = 123'456u;
    call("fmi2GetReal(unknown vr)", kGet, true, api_.fmi2GetReal(c_, &vr, 1, &x));
    call("fmi2GetReal(NULL)", kGet, true, api_.fmi2GetReal(c_, nullptr, 3, nullptr));
    return;
  }
  if (r < 0.2 && !by_type_[static_cast<int>(VarType::String)].empty()) {
    const auto& v = pick(VarType::String, false);
    const fmi2ValueReference vr = v.value_reference;
    fmi2String s = nullptr;
    call("fmi2GetString('" + v.name + "')", kGet, false, api_.fmi2GetString(c_, &vr, 1, &s));
    return;
  }
  if (r < 0.3 && !by_type_[static_cast<int>(VarType::Integer)].empty()) {
    const auto& v = pick(VarType::Integer, false);
    const fmi2ValueReference vr = v.value_reference;
    int x = 0;
    call("fmi2GetInteger('" + v.name + "')", kGet, false, api_.fmi2GetInteger(c_, &vr, 1, &x));
    return;
  }
  std::vector<fmi2ValueReference> vrs;
  for (int k = 0, n = 1 + static_cast<int>(index(8)); k < n; ++k)
    vrs.push_back(pick(VarType::Real, false).value_reference);
  std::vector<double> out(vrs.size());
  call("fmi2GetReal(" + std::to_string(vrs.size()) + " values)", kGet, false,
       api_.fmi2GetReal(c_, vrs.data(), vrs.size(), out.data()));
}

void CallSequence::do_step() {
  double t = time_, h = std::pow(10.0, uniform(-6.0, -1.0));
  bool must_fail = false;
  const double tol = 1e-9 * std::max(1.0, std::abs(time_));
  const double r = uniform(0.0, 1.0);
  if (r < 0.04)
    t = kNan, must_fail = true;
  else if (r < 0.06)
    t = time_ + (chance(0.5) ? 1.0 : -1.0) * std::max(1e-3, 100 * tol), must_fail = true;
  else if (r < 0.08)
    h = chance(0.5) ? 0.0 : -h, must_fail = true;
  else if (r < 0.10)
    h = chance(0.5) ? kNan : kInf, must_fail = true;
  else if (r < 0.12)
    t = -kInf, must_fail = true;
  else if (r < 0.15)
    h = uniform(0.1, 2.0);
  else if (r < 0.20)
    t = time_ + 0.1 * tol;  // within the tolerance
  if (!must_fail && t + h > stop_time_ + tol * 10) must_fail = true;
  const bool ambiguous = !must_fail && t + h > stop_time_ - tol * 10;
  if (ambiguous) h *= 0.5;
  const fmi2Status st = api_.fmi2DoStep(c_, t, h, chance(0.5) ? fmi2True : fmi2False);
  call("fmi2DoStep(" + num(t) + ", " + num(h) + ")", Step, must_fail, st);
  if (st == fmi2OK) {
    ++tally_.steps_ok;
    time_ = t + h;
    check_outputs("fmi2DoStep");
  }
}

void CallSequence::state_calls() {
  const double r = uniform(0.0, 1.0);
  if (r < 0.35 || saved_.empty()) {  // save, sometimes reusing a saved state
    fmi2FMUstate s = nullptr;
    std::size_t reuse = saved_.size();
    if (!saved_.empty() && chance(0.3)) reuse = index(saved_.size()), s = saved_[reuse].state;
    const unsigned before = possible_;
    const fmi2Status st = api_.fmi2GetFMUstate(c_, &s);
    call("fmi2GetFMUstate", kAll, false, st);
    if (st != fmi2OK) return;
    const Saved record{s, before & kAll, time_, stop_time_};
    if (reuse < saved_.size())
      saved_[reuse] = record;
    else
      saved_.push_back(record);
    return;
  }
  const std::size_t k = index(saved_.size());
  if (r < 0.8) {  // restore
    const std::vector<char> before = possible_ == Fatal ? std::vector<char>{} : snapshot();
    const fmi2Status st = api_.fmi2SetFMUstate(c_, saved_[k].state);
    call("fmi2SetFMUstate", kAll, false, st);
    if (st == fmi2OK) {
      possible_ = saved_[k].possible;
      time_ = saved_[k].time;
      stop_time_ = saved_[k].stop;
    } else if (st != fmi2Fatal && !before.empty()) {
      ++tally_.restores_refused;
      if (snapshot() != before) {
        ++tally_.partial_restores;
        if (violation_.empty()) violation_ = "a refused fmi2SetFMUstate changed the instance";
      }
    }
    return;
  }
  if (r < 0.9) {
    serialize_round_trip();
    return;
  }
  fmi2FMUstate s = saved_[k].state;
  const fmi2Status st = api_.fmi2FreeFMUstate(c_, &s);
  call("fmi2FreeFMUstate", kAll, false, st);
  if (st == fmi2OK) saved_.erase(saved_.begin() + static_cast<std::ptrdiff_t>(k));
}

void CallSequence::serialize_round_trip() {
  const Saved origin = saved_[index(saved_.size())];
  std::size_t n = 0;
  const fmi2Status st = api_.fmi2SerializedFMUstateSize(c_, origin.state, &n);
  call("fmi2SerializedFMUstateSize", kAll, false, st);
  if (st != fmi2OK) return;
  std::vector<char> bytes(n);
  const fmi2Status ser = api_.fmi2SerializeFMUstate(c_, origin.state, bytes.data(), n);
  call("fmi2SerializeFMUstate", kAll, false, ser);
  if (ser != fmi2OK) return;
  bool corrupted = false;
  const double r = uniform(0.0, 1.0);
  if (r < 0.5 && !bytes.empty()) {
    for (int k = 0, flips = 1 + static_cast<int>(index(4)); k < flips; ++k) {
      const std::size_t at = index(bytes.size());
      bytes[at] = static_cast<char>(bytes[at] ^ static_cast<char>(1 + index(255)));
    }
    corrupted = true;
  } else if (r < 0.6) {
    bytes.resize(index(bytes.size() + 1));
    corrupted = bytes.size() != n;
  } else if (r < 0.7) {
    bytes.push_back(static_cast<char>(index(256)));
    corrupted = true;
  }
  fmi2FMUstate s = nullptr;
  const fmi2Status de = api_.fmi2DeSerializeFMUstate(c_, bytes.data(), bytes.size(), &s);
  call(std::string("fmi2DeSerializeFMUstate(") + (corrupted ? "corrupted" : "intact") + ")", kAll,
       corrupted, de);
  if (de == fmi2OK) saved_.push_back(Saved{s, origin.possible, origin.time, origin.stop});
}

void CallSequence::misc_calls() {
  const double r = uniform(0.0, 1.0);
  const auto& caps = fmu_.capabilities();
  if (r < 0.15) {
    const bool stop_defined = chance(0.5);
    double start = chance(0.9) ? 0.0 : uniform(-10, 10), stop = start + uniform(-0.5, 2.0);
    bool must_fail = stop_defined && stop < start;
    if (chance(0.05)) start = kNan, must_fail = true;
    const fmi2Status st = api_.fmi2SetupExperiment(c_, fmi2False, 0.0, start,
                                                   stop_defined ? fmi2True : fmi2False, stop);
    call("fmi2SetupExperiment(" + num(start) + ", " + num(stop) + ")", Inst, must_fail, st);
    if (st == fmi2OK) time_ = start, stop_time_ = stop_defined ? stop : 1e300;
  } else if (r < 0.3) {
    const fmi2Status st = api_.fmi2EnterInitializationMode(c_);
    call("fmi2EnterInitializationMode", Inst, false, st);
    if (st == fmi2OK) possible_ = Init;
  } else if (r < 0.45) {
    const fmi2Status st = api_.fmi2ExitInitializationMode(c_);
    call("fmi2ExitInitializationMode", Init, false, st);
    if (st == fmi2OK) possible_ = Step, check_outputs("fmi2ExitInitializationMode");
  } else if (r < 0.52) {
    const fmi2Status st = api_.fmi2Terminate(c_);
    call("fmi2Terminate", Step, false, st);
    if (st == fmi2OK) possible_ = Term;
  } else if (r < 0.58) {
    const fmi2Status st = api_.fmi2Reset(c_);
    call("fmi2Reset", kAll, false, st);
    if (st == fmi2OK) possible_ = Inst, time_ = 0.0, stop_time_ = 1e300;
  } else if (r < 0.68) {
    std::vector<fmi2ValueReference> in;
    for (const auto* v : by_type_[static_cast<int>(VarType::Real)])
      if (v->causality == Causality::Input) in.push_back(v->value_reference);
    if (in.empty()) return;
    const fmi2ValueReference vr = in[index(in.size())];
    bool must_fail = !caps.can_interpolate_inputs;
    int order = chance(0.9) ? 1 : static_cast<int>(index(4)) - 1;
    if (order < 1) must_fail = true;
    double x = uniform(-1, 1) * std::pow(10.0, uniform(-3, 6));
    if (chance(0.05)) x = kNan;  // refused by the next doStep, not here
    call("fmi2SetRealInputDerivatives(" + num(x) + ")", Inst | Init | Step, must_fail,
         api_.fmi2SetRealInputDerivatives(c_, &vr, 1, &order, &x));
  } else if (r < 0.74) {
    const auto& v = pick(VarType::Real, false);
    const fmi2ValueReference vr = v.value_reference;
    int order = 1 + static_cast<int>(index(2));
    double x = 0;
    const bool must_fail =
        v.causality != Causality::Output || order > caps.max_output_derivative_order;
    call("fmi2GetRealOutputDerivatives('" + v.name + "')", Step | Term | Err, must_fail,
         api_.fmi2GetRealOutputDerivatives(c_, &vr, 1, &order, &x));
  } else if (r < 0.8) {
    const fmi2ValueReference unknown = pick(VarType::Real, false).value_reference;
    const fmi2ValueReference known = pick(VarType::Real, false).value_reference;
    const double seed = uniform(-2, 2);
    double dv = 0;
    call("fmi2GetDirectionalDerivative", kGet, !caps.provides_directional_derivative,
         api_.fmi2GetDirectionalDerivative(c_, &unknown, 1, &known, 1, &seed, &dv));
  } else if (r < 0.88) {
    fmi2Status status = fmi2OK;
    fmi2Real real = 0;
    fmi2Boolean boolean = fmi2False;
    call("fmi2GetStatus(doStep)", Step | Term, false,
         api_.fmi2GetStatus(c_, fmi2DoStepStatus, &status));
    call("fmi2GetStatus(pending)", Step | Term, true,
         api_.fmi2GetStatus(c_, fmi2PendingStatus, &status));
    call("fmi2GetRealStatus", Step | Term, false,
         api_.fmi2GetRealStatus(c_, fmi2LastSuccessfulTime, &real));
    call("fmi2GetBooleanStatus", Step | Term, false,
         api_.fmi2GetBooleanStatus(c_, fmi2Terminated, &boolean));
    call("fmi2GetRealStatus(NULL)", Step | Term, true,
         api_.fmi2GetRealStatus(c_, fmi2LastSuccessfulTime, nullptr));
  } else if (r < 0.93) {
    call("fmi2CancelStep", 0, true, api_.fmi2CancelStep(c_));
  } else {
    const fmi2String categories[] = {"logCalls", "logStatusError", "noSuchCategory"};
    const std::size_t n = 1 + index(3);
    call("fmi2SetDebugLogging(" + std::to_string(n) + ")", kAll, n == 3,
         api_.fmi2SetDebugLogging(c_, fmi2True, n, categories));
  }
}

void CallSequence::one_call() {
  if (possible_ == Fatal) {  // everything but fmi2FreeInstance must fail from now on
    double x = 0;
    const fmi2ValueReference vr = pick(VarType::Real, false).value_reference;
    call("fmi2GetReal after Fatal", 0, true, api_.fmi2GetReal(c_, &vr, 1, &x));
    call("fmi2Reset after Fatal", 0, true, api_.fmi2Reset(c_));
    return;
  }
  const double r = uniform(0.0, 1.0);
  if (r < 0.30)
    set_values();
  else if (r < 0.42)
    get_values();
  else if (r < 0.67)
    do_step();
  else if (r < 0.82)
    state_calls();
  else
    misc_calls();
}

std::string CallSequence::run() {
  fmi2CallbackFunctions callbacks{};
  callbacks.logger = logger;
  callbacks.componentEnvironment = &last_message_;
  const std::string uri = fmu_.resource_uri();
  const auto& d = fmu_.description();
  c_ = api_.fmi2Instantiate("fuzz", fmi2CoSimulation, d.guid.c_str(), uri.c_str(), &callbacks,
                            fmi2False, chance(0.2) ? fmi2True : fmi2False);
  ++tally_.calls;
  if (c_ == nullptr) return "fmi2Instantiate failed: " + last_message_;
  if (chance(0.8)) happy_start();
  const int n = 1 + static_cast<int>(index(static_cast<std::size_t>(options_.max_calls)));
  for (int i = 0; i < n && violation_.empty(); ++i) one_call();
  for (auto& s : saved_)
    if (possible_ != Fatal) api_.fmi2FreeFMUstate(c_, &s.state);
  ++tally_.sequences;
  if (violation_.empty()) return {};
  std::string report = violation_ + "\n  last FMU message: " + last_message_ + "\n  calls:";
  const std::size_t from = log_.size() > 25 ? log_.size() - 25 : 0;
  for (std::size_t i = from; i < log_.size(); ++i) report += "\n    " + log_[i];
  return report;
}

}  // namespace ff::fuzz
