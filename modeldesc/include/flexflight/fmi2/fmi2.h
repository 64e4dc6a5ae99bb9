/* FMI 2.0 C API for flexflight, written from the function signatures of the
 * FMI 2.0 standard (types, callback structure, functions of both interface
 * types, and a function-pointer type for each function, named <fn>TYPE).
 * Used by the export layer (which defines the functions) and by the master
 * (which resolves them with dlsym). */
#ifndef FLEXFLIGHT_FMI2_H
#define FLEXFLIGHT_FMI2_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

// The FMI 2.0 standard's names (types, enumerators, members, parameters) as it spells them.
// NOLINTBEGIN(readability-identifier-naming)

/* ---- Platform types ("default" platform) ---- */
#define fmi2TypesPlatform "default"
#define fmi2Version "2.0"

typedef void* fmi2Component;
typedef void* fmi2ComponentEnvironment;
typedef void* fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef char fmi2Char;
typedef const fmi2Char* fmi2String;
typedef char fmi2Byte;

#define fmi2True 1
#define fmi2False 0

typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;
typedef enum {
  fmi2DoStepStatus,
  fmi2PendingStatus,
  fmi2LastSuccessfulTime,
  fmi2Terminated
} fmi2StatusKind;

typedef void (*fmi2CallbackLogger)(fmi2ComponentEnvironment, fmi2String instanceName, fmi2Status,
                                   fmi2String category, fmi2String message, ...);
typedef void* (*fmi2CallbackAllocateMemory)(size_t nobj, size_t size);
typedef void (*fmi2CallbackFreeMemory)(void* obj);
typedef void (*fmi2StepFinished)(fmi2ComponentEnvironment, fmi2Status);

typedef struct {
  fmi2CallbackLogger logger;
  fmi2CallbackAllocateMemory allocateMemory;
  fmi2CallbackFreeMemory freeMemory;
  fmi2StepFinished stepFinished;
  fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

typedef struct {
  fmi2Boolean newDiscreteStatesNeeded;
  fmi2Boolean terminateSimulation;
  fmi2Boolean nominalsOfContinuousStatesChanged;
  fmi2Boolean valuesOfContinuousStatesChanged;
  fmi2Boolean nextEventTimeDefined;
  fmi2Real nextEventTime;
} fmi2EventInfo;

/* ---- Function types: common ---- */
typedef const char* fmi2GetTypesPlatformTYPE(void);
typedef const char* fmi2GetVersionTYPE(void);
typedef fmi2Status fmi2SetDebugLoggingTYPE(fmi2Component, fmi2Boolean loggingOn, size_t nCategories,
                                           const fmi2String categories[]);
typedef fmi2Component fmi2InstantiateTYPE(fmi2String instanceName, fmi2Type fmuType,
                                          fmi2String fmuGUID, fmi2String fmuResourceLocation,
                                          const fmi2CallbackFunctions* functions,
                                          fmi2Boolean visible, fmi2Boolean loggingOn);
typedef void fmi2FreeInstanceTYPE(fmi2Component);
typedef fmi2Status fmi2SetupExperimentTYPE(fmi2Component, fmi2Boolean toleranceDefined,
                                           fmi2Real tolerance, fmi2Real startTime,
                                           fmi2Boolean stopTimeDefined, fmi2Real stopTime);
typedef fmi2Status fmi2EnterInitializationModeTYPE(fmi2Component);
typedef fmi2Status fmi2ExitInitializationModeTYPE(fmi2Component);
typedef fmi2Status fmi2TerminateTYPE(fmi2Component);
typedef fmi2Status fmi2ResetTYPE(fmi2Component);

typedef fmi2Status fmi2GetRealTYPE(fmi2Component, const fmi2ValueReference vr[], size_t nvr,
                                   fmi2Real value[]);
typedef fmi2Status fmi2GetIntegerTYPE(fmi2Component, const fmi2ValueReference vr[], size_t nvr,
                                      fmi2Integer value[]);
typedef fmi2Status fmi2GetBooleanTYPE(fmi2Component, const fmi2ValueReference vr[], size_t nvr,
                                      fmi2Boolean value[]);
typedef fmi2Status fmi2GetStringTYPE(fmi2Component, const fmi2ValueReference vr[], size_t nvr,
                                     fmi2String value[]);
typedef fmi2Status fmi2SetRealTYPE(fmi2Component, const fmi2ValueReference vr[], size_t nvr,
                                   const fmi2Real value[]);
typedef fmi2Status fmi2SetIntegerTYPE(fmi2Component, const fmi2ValueReference vr[], size_t nvr,
                                      const fmi2Integer value[]);
typedef fmi2Status fmi2SetBooleanTYPE(fmi2Component, const fmi2ValueReference vr[], size_t nvr,
                                      const fmi2Boolean value[]);
typedef fmi2Status fmi2SetStringTYPE(fmi2Component, const fmi2ValueReference vr[], size_t nvr,
                                     const fmi2String value[]);

typedef fmi2Status fmi2GetFMUstateTYPE(fmi2Component, fmi2FMUstate*);
typedef fmi2Status fmi2SetFMUstateTYPE(fmi2Component, fmi2FMUstate);
typedef fmi2Status fmi2FreeFMUstateTYPE(fmi2Component, fmi2FMUstate*);
typedef fmi2Status fmi2SerializedFMUstateSizeTYPE(fmi2Component, fmi2FMUstate, size_t*);
typedef fmi2Status fmi2SerializeFMUstateTYPE(fmi2Component, fmi2FMUstate, fmi2Byte[], size_t);
typedef fmi2Status fmi2DeSerializeFMUstateTYPE(fmi2Component, const fmi2Byte[], size_t,
                                               fmi2FMUstate*);
typedef fmi2Status fmi2GetDirectionalDerivativeTYPE(fmi2Component,
                                                    const fmi2ValueReference vUnknown_ref[],
                                                    size_t nUnknown,
                                                    const fmi2ValueReference vKnown_ref[],
                                                    size_t nKnown, const fmi2Real dvKnown[],
                                                    fmi2Real dvUnknown[]);

/* ---- Function types: model exchange ---- */
typedef fmi2Status fmi2EnterEventModeTYPE(fmi2Component);
typedef fmi2Status fmi2NewDiscreteStatesTYPE(fmi2Component, fmi2EventInfo*);
typedef fmi2Status fmi2EnterContinuousTimeModeTYPE(fmi2Component);
typedef fmi2Status fmi2CompletedIntegratorStepTYPE(fmi2Component,
                                                   fmi2Boolean noSetFMUStatePriorToCurrentPoint,
                                                   fmi2Boolean* enterEventMode,
                                                   fmi2Boolean* terminateSimulation);
typedef fmi2Status fmi2SetTimeTYPE(fmi2Component, fmi2Real);
typedef fmi2Status fmi2SetContinuousStatesTYPE(fmi2Component, const fmi2Real[], size_t);
typedef fmi2Status fmi2GetDerivativesTYPE(fmi2Component, fmi2Real[], size_t);
typedef fmi2Status fmi2GetEventIndicatorsTYPE(fmi2Component, fmi2Real[], size_t);
typedef fmi2Status fmi2GetContinuousStatesTYPE(fmi2Component, fmi2Real[], size_t);
typedef fmi2Status fmi2GetNominalsOfContinuousStatesTYPE(fmi2Component, fmi2Real[], size_t);

/* ---- Function types: co-simulation ---- */
typedef fmi2Status fmi2SetRealInputDerivativesTYPE(fmi2Component, const fmi2ValueReference[],
                                                   size_t, const fmi2Integer[], const fmi2Real[]);
typedef fmi2Status fmi2GetRealOutputDerivativesTYPE(fmi2Component, const fmi2ValueReference[],
                                                    size_t, const fmi2Integer[], fmi2Real[]);
typedef fmi2Status fmi2DoStepTYPE(fmi2Component, fmi2Real currentCommunicationPoint,
                                  fmi2Real communicationStepSize,
                                  fmi2Boolean noSetFMUStatePriorToCurrentPoint);
typedef fmi2Status fmi2CancelStepTYPE(fmi2Component);
typedef fmi2Status fmi2GetStatusTYPE(fmi2Component, const fmi2StatusKind, fmi2Status*);
typedef fmi2Status fmi2GetRealStatusTYPE(fmi2Component, const fmi2StatusKind, fmi2Real*);
typedef fmi2Status fmi2GetIntegerStatusTYPE(fmi2Component, const fmi2StatusKind, fmi2Integer*);
typedef fmi2Status fmi2GetBooleanStatusTYPE(fmi2Component, const fmi2StatusKind, fmi2Boolean*);
typedef fmi2Status fmi2GetStringStatusTYPE(fmi2Component, const fmi2StatusKind, fmi2String*);

/* ---- Exported functions ---- */
#if defined(FF_FMI2_EXPORTING)
#define FF_FMI2_EXPORT __attribute__((visibility("default")))
#else
#define FF_FMI2_EXPORT
#endif

FF_FMI2_EXPORT fmi2GetTypesPlatformTYPE fmi2GetTypesPlatform;
FF_FMI2_EXPORT fmi2GetVersionTYPE fmi2GetVersion;
FF_FMI2_EXPORT fmi2SetDebugLoggingTYPE fmi2SetDebugLogging;
FF_FMI2_EXPORT fmi2InstantiateTYPE fmi2Instantiate;
FF_FMI2_EXPORT fmi2FreeInstanceTYPE fmi2FreeInstance;
FF_FMI2_EXPORT fmi2SetupExperimentTYPE fmi2SetupExperiment;
FF_FMI2_EXPORT fmi2EnterInitializationModeTYPE fmi2EnterInitializationMode;
FF_FMI2_EXPORT fmi2ExitInitializationModeTYPE fmi2ExitInitializationMode;
FF_FMI2_EXPORT fmi2TerminateTYPE fmi2Terminate;
FF_FMI2_EXPORT fmi2ResetTYPE fmi2Reset;
FF_FMI2_EXPORT fmi2GetRealTYPE fmi2GetReal;
FF_FMI2_EXPORT fmi2GetIntegerTYPE fmi2GetInteger;
FF_FMI2_EXPORT fmi2GetBooleanTYPE fmi2GetBoolean;
FF_FMI2_EXPORT fmi2GetStringTYPE fmi2GetString;
FF_FMI2_EXPORT fmi2SetRealTYPE fmi2SetReal;
FF_FMI2_EXPORT fmi2SetIntegerTYPE fmi2SetInteger;
FF_FMI2_EXPORT fmi2SetBooleanTYPE fmi2SetBoolean;
FF_FMI2_EXPORT fmi2SetStringTYPE fmi2SetString;
FF_FMI2_EXPORT fmi2GetFMUstateTYPE fmi2GetFMUstate;
FF_FMI2_EXPORT fmi2SetFMUstateTYPE fmi2SetFMUstate;
FF_FMI2_EXPORT fmi2FreeFMUstateTYPE fmi2FreeFMUstate;
FF_FMI2_EXPORT fmi2SerializedFMUstateSizeTYPE fmi2SerializedFMUstateSize;
FF_FMI2_EXPORT fmi2SerializeFMUstateTYPE fmi2SerializeFMUstate;
FF_FMI2_EXPORT fmi2DeSerializeFMUstateTYPE fmi2DeSerializeFMUstate;
FF_FMI2_EXPORT fmi2GetDirectionalDerivativeTYPE fmi2GetDirectionalDerivative;
FF_FMI2_EXPORT fmi2EnterEventModeTYPE fmi2EnterEventMode;
FF_FMI2_EXPORT fmi2NewDiscreteStatesTYPE fmi2NewDiscreteStates;
FF_FMI2_EXPORT fmi2EnterContinuousTimeModeTYPE fmi2EnterContinuousTimeMode;
FF_FMI2_EXPORT fmi2CompletedIntegratorStepTYPE fmi2CompletedIntegratorStep;
FF_FMI2_EXPORT fmi2SetTimeTYPE fmi2SetTime;
FF_FMI2_EXPORT fmi2SetContinuousStatesTYPE fmi2SetContinuousStates;
FF_FMI2_EXPORT fmi2GetDerivativesTYPE fmi2GetDerivatives;
FF_FMI2_EXPORT fmi2GetEventIndicatorsTYPE fmi2GetEventIndicators;
FF_FMI2_EXPORT fmi2GetContinuousStatesTYPE fmi2GetContinuousStates;
FF_FMI2_EXPORT fmi2GetNominalsOfContinuousStatesTYPE fmi2GetNominalsOfContinuousStates;
FF_FMI2_EXPORT fmi2SetRealInputDerivativesTYPE fmi2SetRealInputDerivatives;
FF_FMI2_EXPORT fmi2GetRealOutputDerivativesTYPE fmi2GetRealOutputDerivatives;
FF_FMI2_EXPORT fmi2DoStepTYPE fmi2DoStep;
FF_FMI2_EXPORT fmi2CancelStepTYPE fmi2CancelStep;
FF_FMI2_EXPORT fmi2GetStatusTYPE fmi2GetStatus;
FF_FMI2_EXPORT fmi2GetRealStatusTYPE fmi2GetRealStatus;
FF_FMI2_EXPORT fmi2GetIntegerStatusTYPE fmi2GetIntegerStatus;
FF_FMI2_EXPORT fmi2GetBooleanStatusTYPE fmi2GetBooleanStatus;
FF_FMI2_EXPORT fmi2GetStringStatusTYPE fmi2GetStringStatus;

// NOLINTEND(readability-identifier-naming)

#ifdef __cplusplus
}
#endif
#endif
