// Test FMU "StepLimits", written directly against the FMI 2.0 C API (not
// through flexflight's export layer, which never returns fmi2Discard), as a
// third-party FMU would be. It integrates x' = u and reports the time:
//   terminate_after = N > 0: the (N+1)-th fmi2DoStep returns fmi2Discard
//     with fmi2Terminated true and fmi2LastSuccessfulTime at its start;
//   terminate_at = T >= 0: the step across T advances to T and returns
//     fmi2Discard with fmi2Terminated true, fmi2LastSuccessfulTime = T;
//   max_step_size = H > 0: a step longer than H returns fmi2Discard
//     (fmi2Terminated false, nothing changed: fmi2LastSuccessfulTime = t).
// Value references: Real 0 terminate_at, 1 max_step_size, 2 u, 3 x, 4 clock;
// Integer 0 terminate_after, 1 count (steps completed), 2 discards.
// FMU state: a copy of the instance's values (get/set, no serialization).
#include <flexflight/fmi2/fmi2.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <new>
#include <string>

namespace {

constexpr const char* kGuid = "{5b0f3c2e-8d4a-4c71-9e36-step-limits-01}";

struct Values {
  double terminate_at = -1.0, max_step_size = 0.0, u = 0.0, x = 0.0, clock = 0.0;
  int terminate_after = 0, count = 0, discards = 0;
  double last_successful = 0.0;
  bool terminated = false;
};

struct Instance {
  std::string name;
  fmi2CallbackFunctions callbacks{};
  Values v;

  void log(fmi2Status status, const char* category, const std::string& message) const {
    if (callbacks.logger != nullptr)
      callbacks.logger(callbacks.componentEnvironment, name.c_str(), status, category, "%s",
                       message.c_str());
  }
};

Instance* as_instance(fmi2Component c) { return static_cast<Instance*>(c); }

double* real_slot(Values& v, fmi2ValueReference vr) {
  switch (vr) {
    case 0:
      return &v.terminate_at;
    case 1:
      return &v.max_step_size;
    case 2:
      return &v.u;
    case 3:
      return &v.x;
    case 4:
      return &v.clock;
    default:
      return nullptr;
  }
}
int* integer_slot(Values& v, fmi2ValueReference vr) {
  switch (vr) {
    case 0:
      return &v.terminate_after;
    case 1:
      return &v.count;
    case 2:
      return &v.discards;
    default:
      return nullptr;
  }
}

fmi2Status unknown(fmi2Component c, const char* what, fmi2ValueReference vr) {
  as_instance(c)->log(fmi2Error, "logStatusError",
                      std::string(what) + ": unknown value reference " + std::to_string(vr));
  return fmi2Error;
}

fmi2Status unsupported(fmi2Component c, const char* what) {
  if (c != nullptr)
    as_instance(c)->log(fmi2Error, "logStatusError", std::string(what) + " is not supported");
  return fmi2Error;
}

}  // namespace

extern "C" {

const char* fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char* fmi2GetVersion(void) { return "2.0"; }
fmi2Status fmi2SetDebugLogging(fmi2Component, fmi2Boolean, size_t, const fmi2String[]) {
  return fmi2OK;
}

fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String,
                              const fmi2CallbackFunctions* callbacks, fmi2Boolean, fmi2Boolean) {
  if (type != fmi2CoSimulation || guid == nullptr || std::strcmp(guid, kGuid) != 0) return nullptr;
  auto* inst = new (std::nothrow) Instance;
  if (inst == nullptr) return nullptr;
  inst->name = name != nullptr ? name : "";
  if (callbacks != nullptr) inst->callbacks = *callbacks;
  return inst;
}
void fmi2FreeInstance(fmi2Component c) { delete as_instance(c); }

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean, fmi2Real, fmi2Real start, fmi2Boolean,
                               fmi2Real) {
  as_instance(c)->v.clock = as_instance(c)->v.last_successful = start;
  return fmi2OK;
}
fmi2Status fmi2EnterInitializationMode(fmi2Component) { return fmi2OK; }
fmi2Status fmi2ExitInitializationMode(fmi2Component) { return fmi2OK; }
fmi2Status fmi2Terminate(fmi2Component) { return fmi2OK; }
fmi2Status fmi2Reset(fmi2Component c) {
  as_instance(c)->v = Values{};
  return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Real value[]) {
  for (size_t i = 0; i < n; ++i) {
    double* p = real_slot(as_instance(c)->v, vr[i]);
    if (p == nullptr) return unknown(c, "fmi2GetReal", vr[i]);
    value[i] = *p;
  }
  return fmi2OK;
}
fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                          fmi2Integer value[]) {
  for (size_t i = 0; i < n; ++i) {
    int* p = integer_slot(as_instance(c)->v, vr[i]);
    if (p == nullptr) return unknown(c, "fmi2GetInteger", vr[i]);
    value[i] = *p;
  }
  return fmi2OK;
}
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean[]) {
  return n == 0 ? fmi2OK : unknown(c, "fmi2GetBoolean", vr[0]);
}
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String[]) {
  return n == 0 ? fmi2OK : unknown(c, "fmi2GetString", vr[0]);
}
fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                       const fmi2Real value[]) {
  for (size_t i = 0; i < n; ++i) {
    double* p = real_slot(as_instance(c)->v, vr[i]);
    if (p == nullptr || vr[i] >= 3) return unknown(c, "fmi2SetReal", vr[i]);
    *p = value[i];
  }
  return fmi2OK;
}
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                          const fmi2Integer value[]) {
  for (size_t i = 0; i < n; ++i) {
    if (vr[i] != 0) return unknown(c, "fmi2SetInteger", vr[i]);
    as_instance(c)->v.terminate_after = value[i];
  }
  return fmi2OK;
}
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                          const fmi2Boolean[]) {
  return n == 0 ? fmi2OK : unknown(c, "fmi2SetBoolean", vr[0]);
}
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                         const fmi2String[]) {
  return n == 0 ? fmi2OK : unknown(c, "fmi2SetString", vr[0]);
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* state) {
  if (state == nullptr) return fmi2Error;
  if (*state == nullptr) *state = new (std::nothrow) Values;
  if (*state == nullptr) return fmi2Error;
  *static_cast<Values*>(*state) = as_instance(c)->v;
  return fmi2OK;
}
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state) {
  if (state == nullptr) return fmi2Error;
  as_instance(c)->v = *static_cast<const Values*>(state);
  return fmi2OK;
}
fmi2Status fmi2FreeFMUstate(fmi2Component, fmi2FMUstate* state) {
  if (state != nullptr) {
    delete static_cast<Values*>(*state);
    *state = nullptr;
  }
  return fmi2OK;
}
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate, size_t*) {
  return unsupported(c, "fmi2SerializedFMUstateSize");
}
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate, fmi2Byte[], size_t) {
  return unsupported(c, "fmi2SerializeFMUstate");
}
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte[], size_t, fmi2FMUstate*) {
  return unsupported(c, "fmi2DeSerializeFMUstate");
}
fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference[], size_t,
                                        const fmi2ValueReference[], size_t, const fmi2Real[],
                                        fmi2Real[]) {
  return unsupported(c, "fmi2GetDirectionalDerivative");
}
fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t,
                                       const fmi2Integer[], const fmi2Real[]) {
  return unsupported(c, "fmi2SetRealInputDerivatives");
}
fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t,
                                        const fmi2Integer[], fmi2Real[]) {
  return unsupported(c, "fmi2GetRealOutputDerivatives");
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean) {
  Instance& inst = *as_instance(c);
  Values& v = inst.v;
  if (v.terminated) return unsupported(c, "fmi2DoStep after the end of the simulation");
  char text[160];
  if (v.terminate_after > 0 && v.count >= v.terminate_after) {
    v.terminated = true;
    v.last_successful = t;
    std::snprintf(text, sizeof text, "ends the simulation after %d steps, at t = %.10g", v.count,
                  t);
    inst.log(fmi2Discard, "logStatusDiscard", text);
    return fmi2Discard;
  }
  if (v.max_step_size > 0 && h > v.max_step_size * (1.0 + 1e-12)) {
    ++v.discards;
    v.last_successful = t;
    std::snprintf(text, sizeof text, "step %.10g s is larger than max_step_size %.10g s", h,
                  v.max_step_size);
    inst.log(fmi2Discard, "logStatusDiscard", text);
    return fmi2Discard;
  }
  if (v.terminate_at >= 0 && t + h > v.terminate_at + 1e-12 * std::abs(v.terminate_at)) {
    const double reached = std::max(t, v.terminate_at);
    v.x += v.u * (reached - t);
    v.clock = v.last_successful = reached;
    v.terminated = true;
    std::snprintf(text, sizeof text, "ends the simulation at t = %.10g", reached);
    inst.log(fmi2Discard, "logStatusDiscard", text);
    return fmi2Discard;
  }
  v.x += v.u * h;
  v.clock = v.last_successful = t + h;
  ++v.count;
  return fmi2OK;
}
fmi2Status fmi2CancelStep(fmi2Component) { return fmi2OK; }
fmi2Status fmi2GetStatus(fmi2Component, const fmi2StatusKind, fmi2Status* value) {
  *value = fmi2OK;
  return fmi2OK;
}
fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind kind, fmi2Real* value) {
  if (kind != fmi2LastSuccessfulTime) return unsupported(c, "this fmi2GetRealStatus kind");
  *value = as_instance(c)->v.last_successful;
  return fmi2OK;
}
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind, fmi2Integer*) {
  return unsupported(c, "fmi2GetIntegerStatus");
}
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind kind, fmi2Boolean* value) {
  if (kind != fmi2Terminated) return unsupported(c, "this fmi2GetBooleanStatus kind");
  *value = as_instance(c)->v.terminated ? fmi2True : fmi2False;
  return fmi2OK;
}
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind, fmi2String*) {
  return unsupported(c, "fmi2GetStringStatus");
}

}  // extern "C"
