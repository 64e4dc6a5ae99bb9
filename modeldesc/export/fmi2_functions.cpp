// The fmi2 C functions of a co-simulation FMU. Each checks its arguments and
// the state machine, calls the Instance, and maps exceptions to a status with
// a logged message; nothing escapes the C boundary.
#define FF_FMI2_EXPORTING 1
#include "flexflight/fmi2/fmi2.h"
#include "instance.hpp"

#include <cstdarg>
#include <cstring>
#include <exception>
#include <new>

using ff::fmi::FmuState;
using ff::fmi::Instance;
using ff::fmi::SavedState;
using ff::fmi::UsageError;

namespace {

constexpr unsigned bit(FmuState s) { return static_cast<unsigned>(s); }
constexpr unsigned kInst = bit(FmuState::Instantiated);
constexpr unsigned kInit = bit(FmuState::InitializationMode);
constexpr unsigned kStep = bit(FmuState::StepComplete);
constexpr unsigned kFailed = bit(FmuState::StepFailed);
constexpr unsigned kCanceled = bit(FmuState::StepCanceled);
constexpr unsigned kTerm = bit(FmuState::Terminated);
constexpr unsigned kErr = bit(FmuState::Error);

// Allowed states per function (FMI 2.0, co-simulation state machine).
constexpr unsigned kAnyButFatal = kInst | kInit | kStep | kFailed | kCanceled | kTerm | kErr;
constexpr unsigned kGetValues = kInit | kStep | kFailed | kCanceled | kTerm | kErr;
constexpr unsigned kSetValues = kInst | kInit | kStep;
constexpr unsigned kStatus = kStep | kFailed | kCanceled | kTerm;

// Runs `body` on the instance; UsageError leaves the state alone, a model
// failure (any other exception) has already moved the instance to Error
// where it happened, and an unknown exception or running out of memory makes
// it Fatal: from then on every call but fmi2FreeInstance returns fmi2Error.
template <class Body>
fmi2Status guarded(fmi2Component c, const char* function, unsigned allowed, Body&& body) {
  if (c == nullptr) return fmi2Error;  // nowhere to log: the importer passed no instance
  auto* inst = static_cast<Instance*>(c);
  if (inst->state() == FmuState::Fatal) {
    inst->log(ff::fmi::Status::Error, "logStatusError",
              std::string(function) + ": the instance is Fatal (only fmi2FreeInstance is allowed)");
    return fmi2Error;
  }
  try {
    inst->log_call(function);
    inst->require_state(allowed, function);
    body(*inst);
    return fmi2OK;
  } catch (const UsageError& e) {
    inst->log(ff::fmi::Status::Error, "logStatusError", std::string(function) + ": " + e.what());
    return fmi2Error;
  } catch (const std::bad_alloc&) {
    inst->enter_fatal_state();
    inst->log(ff::fmi::Status::Fatal, "logStatusFatal", std::string(function) + ": out of memory");
    return fmi2Fatal;
  } catch (const std::exception& e) {
    inst->log(ff::fmi::Status::Error, "logStatusError", std::string(function) + ": " + e.what());
    return fmi2Error;
  } catch (...) {
    inst->enter_fatal_state();
    inst->log(ff::fmi::Status::Fatal, "logStatusFatal",
              std::string(function) + ": unknown exception");
    return fmi2Fatal;
  }
}

void log_without_instance(const fmi2CallbackFunctions* f, fmi2String name, const char* msg) {
  if (f != nullptr && f->logger != nullptr)
    f->logger(f->componentEnvironment, name != nullptr ? name : "", fmi2Error, "logStatusError",
              "%s", msg);
}

}  // namespace

extern "C" {
// The fmi2 functions keep the FMI 2.0 standard's parameter names.
// NOLINTBEGIN(readability-identifier-naming)

const char* fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char* fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[]) {
  return guarded(c, "fmi2SetDebugLogging", kAnyButFatal, [&](Instance& i) {
    i.set_debug_logging(loggingOn != fmi2False, nCategories, categories);
  });
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation,
                              const fmi2CallbackFunctions* functions, fmi2Boolean /*visible*/,
                              fmi2Boolean loggingOn) {
  if (instanceName == nullptr || instanceName[0] == '\0') {
    log_without_instance(functions, instanceName, "fmi2Instantiate: instanceName is empty");
    return nullptr;
  }
  if (fmuType != fmi2CoSimulation) {
    log_without_instance(functions, instanceName,
                         "fmi2Instantiate: this FMU supports co-simulation only");
    return nullptr;
  }
  try {
    auto inst = std::make_unique<Instance>(
        instanceName, fmuResourceLocation != nullptr ? fmuResourceLocation : "", functions,
        loggingOn != fmi2False);
    if (fmuGUID == nullptr || inst->guid() != fmuGUID) {
      const std::string msg = std::string("fmi2Instantiate: GUID '") +
                              (fmuGUID != nullptr ? fmuGUID : "(null)") +
                              "' does not match this FMU's '" + inst->guid() + "'";
      inst->log(ff::fmi::Status::Error, "logStatusError", msg);
      return nullptr;
    }
    return inst.release();
  } catch (const std::exception& e) {
    log_without_instance(functions, instanceName, e.what());
    return nullptr;
  }
}

void fmi2FreeInstance(fmi2Component c) { delete static_cast<Instance*>(c); }

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
  return guarded(c, "fmi2SetupExperiment", kInst, [&](Instance& i) {
    i.setup_experiment(toleranceDefined != fmi2False, tolerance, startTime,
                       stopTimeDefined != fmi2False, stopTime);
  });
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
  return guarded(c, "fmi2EnterInitializationMode", kInst,
                 [](Instance& i) { i.enter_initialization_mode(); });
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
  return guarded(c, "fmi2ExitInitializationMode", kInit,
                 [](Instance& i) { i.exit_initialization_mode(); });
}

fmi2Status fmi2Terminate(fmi2Component c) {
  return guarded(c, "fmi2Terminate", kStep | kFailed | kCanceled,
                 [](Instance& i) { i.terminate(); });
}

fmi2Status fmi2Reset(fmi2Component c) {
  return guarded(c, "fmi2Reset", kAnyButFatal, [](Instance& i) { i.reset(); });
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       fmi2Real value[]) {
  return guarded(c, "fmi2GetReal", kGetValues, [&](Instance& i) { i.get_real(vr, nvr, value); });
}
fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Integer value[]) {
  return guarded(c, "fmi2GetInteger", kGetValues,
                 [&](Instance& i) { i.get_integer(vr, nvr, value); });
}
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Boolean value[]) {
  return guarded(c, "fmi2GetBoolean", kGetValues,
                 [&](Instance& i) { i.get_boolean(vr, nvr, value); });
}
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         fmi2String value[]) {
  return guarded(c, "fmi2GetString", kGetValues,
                 [&](Instance& i) { i.get_string(vr, nvr, value); });
}
fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       const fmi2Real value[]) {
  return guarded(c, "fmi2SetReal", kSetValues, [&](Instance& i) { i.set_real(vr, nvr, value); });
}
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Integer value[]) {
  return guarded(c, "fmi2SetInteger", kSetValues,
                 [&](Instance& i) { i.set_integer(vr, nvr, value); });
}
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Boolean value[]) {
  return guarded(c, "fmi2SetBoolean", kSetValues,
                 [&](Instance& i) { i.set_boolean(vr, nvr, value); });
}
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         const fmi2String value[]) {
  return guarded(c, "fmi2SetString", kSetValues,
                 [&](Instance& i) { i.set_string(vr, nvr, value); });
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* state) {
  return guarded(c, "fmi2GetFMUstate", kAnyButFatal, [&](Instance& i) {
    if (state == nullptr) throw UsageError("FMUstate is NULL");
    *state = i.get_fmu_state(static_cast<SavedState*>(*state));
  });
}
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state) {
  return guarded(c, "fmi2SetFMUstate", kAnyButFatal, [&](Instance& i) {
    if (state == nullptr) throw UsageError("FMUstate is NULL");
    i.set_fmu_state(*static_cast<const SavedState*>(state));
  });
}
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* state) {
  return guarded(c, "fmi2FreeFMUstate", kAnyButFatal, [&](Instance&) {
    if (state == nullptr) throw UsageError("FMUstate is NULL");
    delete static_cast<SavedState*>(*state);
    *state = nullptr;
  });
}
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate state, size_t* size) {
  return guarded(c, "fmi2SerializedFMUstateSize", kAnyButFatal, [&](Instance&) {
    if (state == nullptr || size == nullptr) throw UsageError("FMUstate or size is NULL");
    *size = static_cast<const SavedState*>(state)->bytes.size();
  });
}
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate state, fmi2Byte bytes[],
                                 size_t size) {
  return guarded(c, "fmi2SerializeFMUstate", kAnyButFatal, [&](Instance&) {
    if (state == nullptr || bytes == nullptr) throw UsageError("FMUstate or buffer is NULL");
    const auto& b = static_cast<const SavedState*>(state)->bytes;
    if (size < b.size())
      throw UsageError("buffer of " + std::to_string(size) + " bytes is smaller than the state (" +
                       std::to_string(b.size()) + ")");
    std::memcpy(bytes, b.data(), b.size());
  });
}
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte bytes[], size_t size,
                                   fmi2FMUstate* state) {
  return guarded(c, "fmi2DeSerializeFMUstate", kAnyButFatal, [&](Instance& i) {
    if (state == nullptr || (bytes == nullptr && size > 0))
      throw UsageError("FMUstate or buffer is NULL");
    auto saved = std::make_unique<SavedState>(SavedState{std::vector<char>(bytes, bytes + size)});
    i.check_saved_state(*saved);
    delete static_cast<SavedState*>(*state);
    *state = saved.release();
  });
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown_ref[],
                                        size_t nUnknown, const fmi2ValueReference vKnown_ref[],
                                        size_t nKnown, const fmi2Real dvKnown[],
                                        fmi2Real dvUnknown[]) {
  return guarded(c, "fmi2GetDirectionalDerivative",
                 kInit | kStep | kFailed | kCanceled | kTerm | kErr, [&](Instance& i) {
                   i.directional_derivative(vUnknown_ref, nUnknown, vKnown_ref, nKnown, dvKnown,
                                            dvUnknown);
                 });
}

// ---- Model exchange: not supported by these FMUs (no ModelExchange element) ----
#define FF_NO_ME(call)           \
  guarded(c, call, kAnyButFatal, \
          [](Instance&) { throw UsageError("model exchange is not supported"); })

fmi2Status fmi2EnterEventMode(fmi2Component c) { return FF_NO_ME("fmi2EnterEventMode"); }
fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo*) {
  return FF_NO_ME("fmi2NewDiscreteStates");
}
fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c) {
  return FF_NO_ME("fmi2EnterContinuousTimeMode");
}
fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean, fmi2Boolean*, fmi2Boolean*) {
  return FF_NO_ME("fmi2CompletedIntegratorStep");
}
fmi2Status fmi2SetTime(fmi2Component c, fmi2Real) { return FF_NO_ME("fmi2SetTime"); }
fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real[], size_t) {
  return FF_NO_ME("fmi2SetContinuousStates");
}
fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real[], size_t) {
  return FF_NO_ME("fmi2GetDerivatives");
}
fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real[], size_t) {
  return FF_NO_ME("fmi2GetEventIndicators");
}
fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real[], size_t) {
  return FF_NO_ME("fmi2GetContinuousStates");
}
fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real[], size_t) {
  return FF_NO_ME("fmi2GetNominalsOfContinuousStates");
}
#undef FF_NO_ME

// ---- Co-simulation ----
fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[]) {
  return guarded(c, "fmi2SetRealInputDerivatives", kInst | kInit | kStep,
                 [&](Instance& i) { i.set_input_derivatives(vr, nvr, order, value); });
}
fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Integer order[], fmi2Real value[]) {
  return guarded(c, "fmi2GetRealOutputDerivatives", kStep | kFailed | kCanceled | kTerm | kErr,
                 [&](Instance& i) { i.get_output_derivatives(vr, nvr, order, value); });
}
fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint,
                      fmi2Real communicationStepSize,
                      fmi2Boolean /*noSetFMUStatePriorToCurrentPoint*/) {
  return guarded(c, "fmi2DoStep", kStep,
                 [&](Instance& i) { i.do_step(currentCommunicationPoint, communicationStepSize); });
}
fmi2Status fmi2CancelStep(fmi2Component c) {
  // Steps run synchronously, so there is never a step in progress to cancel.
  return guarded(c, "fmi2CancelStep", 0u, [](Instance&) {});
}
fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status* value) {
  return guarded(c, "fmi2GetStatus", kStatus, [&](Instance&) {
    if (value == nullptr) throw UsageError("value is NULL");
    if (s != fmi2DoStepStatus) throw UsageError("fmi2GetStatus takes fmi2DoStepStatus only");
    *value = fmi2OK;  // steps are synchronous: the last one has completed
  });
}
fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real* value) {
  return guarded(c, "fmi2GetRealStatus", kStatus, [&](Instance& i) {
    if (value == nullptr) throw UsageError("value is NULL");
    if (s != fmi2LastSuccessfulTime)
      throw UsageError("fmi2GetRealStatus takes fmi2LastSuccessfulTime only");
    *value = i.last_successful_time();
  });
}
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind, fmi2Integer*) {
  return guarded(c, "fmi2GetIntegerStatus", kStatus,
                 [](Instance&) { throw UsageError("no integer status is defined"); });
}
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean* value) {
  return guarded(c, "fmi2GetBooleanStatus", kStatus, [&](Instance& i) {
    if (value == nullptr) throw UsageError("value is NULL");
    if (s != fmi2Terminated) throw UsageError("fmi2GetBooleanStatus takes fmi2Terminated only");
    *value = i.terminated() ? fmi2True : fmi2False;
  });
}
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind, fmi2String*) {
  return guarded(c, "fmi2GetStringStatus", kStatus,
                 [](Instance&) { throw UsageError("fmi2PendingStatus: no asynchronous steps"); });
}

// NOLINTEND(readability-identifier-naming)
}  // extern "C"
