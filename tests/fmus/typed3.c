/*
 * Typed3: an FMI 3.0 Co-Simulation test FMU with one input and one output of every type, arrays,
 * and behaviours an importer must handle: a stop request, a Fatal status, a log of every call.
 *
 *   <T>_out = <T>_in for every type (Float64: 2 * in + par, Boolean: not in)
 *   y[3] = 2 u[3];  M[2][3] = 10 i + j + u[j];  count = number of steps taken
 *   stop_time: the step that reaches it asks to terminate (terminateSimulation, lastSuccessfulTime)
 *   fatal_time: a step that starts at or after it returns fmi3Fatal
 *   call_log: a file that gets the name of every call; a call after the Fatal one is marked
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi3Functions.h"

#define TOKEN "{typed3-slfm-test-0001}"

enum {
    VR_F32_IN = 1, VR_F32_OUT, VR_F64_IN, VR_F64_OUT, VR_I8_IN, VR_I8_OUT, VR_U8_IN, VR_U8_OUT,
    VR_I16_IN, VR_I16_OUT, VR_U16_IN, VR_U16_OUT, VR_I32_IN, VR_I32_OUT, VR_U32_IN, VR_U32_OUT,
    VR_I64_IN, VR_I64_OUT, VR_U64_IN, VR_U64_OUT, VR_B_IN, VR_B_OUT, VR_S_IN, VR_S_OUT,
    VR_BIN_IN, VR_BIN_OUT, VR_E_IN, VR_E_OUT, VR_PAR, VR_FIXED, VR_U, VR_Y, VR_M, VR_STOP, VR_FATAL,
    VR_LOG, VR_COUNT
};

typedef struct {
    char name[64];
    fmi3LogMessageCallback log;
    fmi3InstanceEnvironment env;
    double time;
    int fatal;
    float f32_in;
    double f64_in, par, fixed, stop_time, fatal_time;
    fmi3Int8 i8_in; fmi3UInt8 u8_in; fmi3Int16 i16_in; fmi3UInt16 u16_in;
    fmi3Int32 i32_in, count; fmi3UInt32 u32_in; fmi3Int64 i64_in, e_in; fmi3UInt64 u64_in;
    fmi3Boolean b_in;
    char s_in[256], s_out[256], call_log[512];
    unsigned char bin_in[256];
    size_t bin_size;
    double u[3], y[3], m[6];
} Instance;

static void record(Instance *c, const char *call) {
    if (!c || !c->call_log[0]) return;
    FILE *f = fopen(c->call_log, "a");
    if (!f) return;
    fprintf(f, "%s%s\n", call, c->fatal ? " AFTER FATAL" : "");
    fclose(f);
}

static void outputs(Instance *c) {
    for (int j = 0; j < 3; j++) c->y[j] = 2.0 * c->u[j];
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 3; j++) c->m[3 * i + j] = 10.0 * i + j + c->u[j];
    strcpy(c->s_out, c->s_in);
}

static void defaults(Instance *c) {
    c->time = 0.0; c->fatal = 0; c->f32_in = 0.0f; c->f64_in = 0.0; c->par = 0.5; c->fixed = 1.0;
    c->stop_time = 1e300; c->fatal_time = 1e300; c->i8_in = 0; c->u8_in = 0; c->i16_in = 0; c->u16_in = 0;
    c->i32_in = 0; c->count = 0; c->u32_in = 0; c->i64_in = 0; c->e_in = 1; c->u64_in = 0; c->b_in = fmi3False;
    strcpy(c->s_in, "hello");
    memcpy(c->bin_in, "\x66\x6f\x6f", 3);
    c->bin_size = 3;
    c->u[0] = 1.0; c->u[1] = 2.0; c->u[2] = 3.0;
    outputs(c);
}

#define ENTER(name)                 \
    Instance *c = (Instance *)instance; \
    record(c, name)

const char *fmi3GetVersion(void) { return fmi3Version; }

fmi3Status fmi3SetDebugLogging(fmi3Instance instance, fmi3Boolean loggingOn, size_t nCategories,
                               const fmi3String categories[]) {
    ENTER("fmi3SetDebugLogging");
    return fmi3OK;
}

fmi3Instance fmi3InstantiateModelExchange(fmi3String instanceName, fmi3String instantiationToken,
                                          fmi3String resourcePath, fmi3Boolean visible, fmi3Boolean loggingOn,
                                          fmi3InstanceEnvironment instanceEnvironment,
                                          fmi3LogMessageCallback logMessage) {
    return NULL;
}

fmi3Instance fmi3InstantiateCoSimulation(fmi3String instanceName, fmi3String instantiationToken,
                                         fmi3String resourcePath, fmi3Boolean visible, fmi3Boolean loggingOn,
                                         fmi3Boolean eventModeUsed, fmi3Boolean earlyReturnAllowed,
                                         const fmi3ValueReference requiredIntermediateVariables[],
                                         size_t nRequiredIntermediateVariables,
                                         fmi3InstanceEnvironment instanceEnvironment,
                                         fmi3LogMessageCallback logMessage,
                                         fmi3IntermediateUpdateCallback intermediateUpdate) {
    if (!instantiationToken || strcmp(instantiationToken, TOKEN) != 0) return NULL;
    Instance *c = (Instance *)calloc(1, sizeof(Instance));
    if (!c) return NULL;
    snprintf(c->name, sizeof(c->name), "%s", instanceName ? instanceName : "?");
    c->log = logMessage;
    c->env = instanceEnvironment;
    defaults(c);
    return c;
}

fmi3Instance fmi3InstantiateScheduledExecution(fmi3String instanceName, fmi3String instantiationToken,
                                               fmi3String resourcePath, fmi3Boolean visible, fmi3Boolean loggingOn,
                                               fmi3InstanceEnvironment instanceEnvironment,
                                               fmi3LogMessageCallback logMessage, fmi3ClockUpdateCallback clockUpdate,
                                               fmi3LockPreemptionCallback lockPreemption,
                                               fmi3UnlockPreemptionCallback unlockPreemption) {
    return NULL;
}

void fmi3FreeInstance(fmi3Instance instance) {
    ENTER("fmi3FreeInstance");
    free(c);
}

fmi3Status fmi3EnterInitializationMode(fmi3Instance instance, fmi3Boolean toleranceDefined, fmi3Float64 tolerance,
                                       fmi3Float64 startTime, fmi3Boolean stopTimeDefined, fmi3Float64 stopTime) {
    ENTER("fmi3EnterInitializationMode");
    c->time = startTime;
    return fmi3OK;
}

fmi3Status fmi3ExitInitializationMode(fmi3Instance instance) {
    ENTER("fmi3ExitInitializationMode");
    outputs(c);
    return fmi3OK;
}

fmi3Status fmi3EnterEventMode(fmi3Instance instance) { ENTER("fmi3EnterEventMode"); return fmi3Error; }
fmi3Status fmi3Terminate(fmi3Instance instance) { ENTER("fmi3Terminate"); return fmi3OK; }

fmi3Status fmi3Reset(fmi3Instance instance) {
    ENTER("fmi3Reset");
    char log[512];
    strcpy(log, c->call_log);
    defaults(c);
    strcpy(c->call_log, log);
    return fmi3OK;
}

/* One getter and one setter per numeric type: the input's value, and the output (= input). */
#define NUMERIC(T, Name, IN, OUT, field, out_expr)                                                        \
    fmi3Status fmi3Get##Name(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, T values[], \
                             size_t nValues) {                                                             \
        ENTER("fmi3Get" #Name);                                                                             \
        if (nvr != nValues) return fmi3Error;                                                              \
        for (size_t i = 0; i < nvr; i++) {                                                                  \
            if (vr[i] == IN) values[i] = c->field;                                                         \
            else if (vr[i] == OUT) values[i] = (out_expr);                                                \
            else return fmi3Error;                                                                          \
        }                                                                                                   \
        return fmi3OK;                                                                                      \
    }                                                                                                       \
    fmi3Status fmi3Set##Name(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, const T values[], \
                             size_t nValues) {                                                             \
        ENTER("fmi3Set" #Name);                                                                             \
        if (nvr != nValues) return fmi3Error;                                                              \
        for (size_t i = 0; i < nvr; i++) {                                                                  \
            if (vr[i] == IN) c->field = values[i];                                                         \
            else return fmi3Error;                                                                          \
        }                                                                                                   \
        return fmi3OK;                                                                                      \
    }

NUMERIC(fmi3Float32, Float32, VR_F32_IN, VR_F32_OUT, f32_in, c->f32_in)
NUMERIC(fmi3Int8, Int8, VR_I8_IN, VR_I8_OUT, i8_in, c->i8_in)
NUMERIC(fmi3UInt8, UInt8, VR_U8_IN, VR_U8_OUT, u8_in, c->u8_in)
NUMERIC(fmi3Int16, Int16, VR_I16_IN, VR_I16_OUT, i16_in, c->i16_in)
NUMERIC(fmi3UInt16, UInt16, VR_U16_IN, VR_U16_OUT, u16_in, c->u16_in)
NUMERIC(fmi3UInt32, UInt32, VR_U32_IN, VR_U32_OUT, u32_in, c->u32_in)
NUMERIC(fmi3UInt64, UInt64, VR_U64_IN, VR_U64_OUT, u64_in, c->u64_in)

fmi3Status fmi3GetFloat64(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, fmi3Float64 values[],
                          size_t nValues) {
    ENTER("fmi3GetFloat64");
    size_t k = 0;
    for (size_t i = 0; i < nvr; i++) {
        const double *src = NULL;
        size_t n = 1;
        double scalar = 0.0;
        switch (vr[i]) {
            case VR_F64_IN: scalar = c->f64_in; break;
            case VR_F64_OUT: scalar = 2.0 * c->f64_in + c->par; break;
            case VR_PAR: scalar = c->par; break;
            case VR_FIXED: scalar = c->fixed; break;
            case VR_STOP: scalar = c->stop_time; break;
            case VR_FATAL: scalar = c->fatal_time; break;
            case VR_U: src = c->u; n = 3; break;
            case VR_Y: src = c->y; n = 3; break;
            case VR_M: src = c->m; n = 6; break;
            case 0: scalar = c->time; break;
            default: return fmi3Error;
        }
        if (k + n > nValues) return fmi3Error;
        for (size_t j = 0; j < n; j++) values[k++] = src ? src[j] : scalar;
    }
    return k == nValues ? fmi3OK : fmi3Error;
}

fmi3Status fmi3SetFloat64(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                          const fmi3Float64 values[], size_t nValues) {
    ENTER("fmi3SetFloat64");
    size_t k = 0;
    for (size_t i = 0; i < nvr; i++) {
        switch (vr[i]) {
            case VR_F64_IN: c->f64_in = values[k++]; break;
            case VR_PAR: c->par = values[k++]; break;
            case VR_FIXED: c->fixed = values[k++]; break;
            case VR_STOP: c->stop_time = values[k++]; break;
            case VR_FATAL: c->fatal_time = values[k++]; break;
            case VR_U:
                if (k + 3 > nValues) return fmi3Error;
                for (int j = 0; j < 3; j++) c->u[j] = values[k++];
                outputs(c);
                break;
            default: return fmi3Error;
        }
    }
    return k == nValues ? fmi3OK : fmi3Error;
}

fmi3Status fmi3GetInt32(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, fmi3Int32 values[],
                        size_t nValues) {
    ENTER("fmi3GetInt32");
    for (size_t i = 0; i < nvr; i++) {
        if (vr[i] == VR_I32_IN || vr[i] == VR_I32_OUT) values[i] = c->i32_in;
        else if (vr[i] == VR_COUNT) values[i] = c->count;
        else return fmi3Error;
    }
    return fmi3OK;
}

fmi3Status fmi3SetInt32(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, const fmi3Int32 values[],
                        size_t nValues) {
    ENTER("fmi3SetInt32");
    for (size_t i = 0; i < nvr; i++) {
        if (vr[i] == VR_I32_IN) c->i32_in = values[i];
        else return fmi3Error;
    }
    return fmi3OK;
}

fmi3Status fmi3GetInt64(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, fmi3Int64 values[],
                        size_t nValues) {
    ENTER("fmi3GetInt64");
    for (size_t i = 0; i < nvr; i++) {
        if (vr[i] == VR_I64_IN || vr[i] == VR_I64_OUT) values[i] = c->i64_in;
        else if (vr[i] == VR_E_IN || vr[i] == VR_E_OUT) values[i] = c->e_in;
        else return fmi3Error;
    }
    return fmi3OK;
}

fmi3Status fmi3SetInt64(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, const fmi3Int64 values[],
                        size_t nValues) {
    ENTER("fmi3SetInt64");
    for (size_t i = 0; i < nvr; i++) {
        if (vr[i] == VR_I64_IN) c->i64_in = values[i];
        else if (vr[i] == VR_E_IN) c->e_in = values[i];
        else return fmi3Error;
    }
    return fmi3OK;
}

fmi3Status fmi3GetBoolean(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, fmi3Boolean values[],
                          size_t nValues) {
    ENTER("fmi3GetBoolean");
    for (size_t i = 0; i < nvr; i++) {
        if (vr[i] == VR_B_IN) values[i] = c->b_in;
        else if (vr[i] == VR_B_OUT) values[i] = !c->b_in;
        else return fmi3Error;
    }
    return fmi3OK;
}

fmi3Status fmi3SetBoolean(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                          const fmi3Boolean values[], size_t nValues) {
    ENTER("fmi3SetBoolean");
    for (size_t i = 0; i < nvr; i++) {
        if (vr[i] == VR_B_IN) c->b_in = values[i];
        else return fmi3Error;
    }
    return fmi3OK;
}

fmi3Status fmi3GetString(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, fmi3String values[],
                         size_t nValues) {
    ENTER("fmi3GetString");
    for (size_t i = 0; i < nvr; i++) {
        if (vr[i] == VR_S_IN) values[i] = c->s_in;
        else if (vr[i] == VR_S_OUT) values[i] = c->s_in;
        else if (vr[i] == VR_LOG) values[i] = c->call_log;
        else return fmi3Error;
    }
    return fmi3OK;
}

fmi3Status fmi3SetString(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, const fmi3String values[],
                         size_t nValues) {
    ENTER("fmi3SetString");
    for (size_t i = 0; i < nvr; i++) {
        if (!values[i]) return fmi3Error;
        if (vr[i] == VR_S_IN) snprintf(c->s_in, sizeof(c->s_in), "%s", values[i]);
        else if (vr[i] == VR_LOG) snprintf(c->call_log, sizeof(c->call_log), "%s", values[i]);
        else return fmi3Error;
    }
    return fmi3OK;
}

fmi3Status fmi3GetBinary(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, size_t valueSizes[],
                         fmi3Binary values[], size_t nValues) {
    ENTER("fmi3GetBinary");
    for (size_t i = 0; i < nvr; i++) {
        if (vr[i] != VR_BIN_IN && vr[i] != VR_BIN_OUT) return fmi3Error;
        values[i] = c->bin_in;
        valueSizes[i] = c->bin_size;
    }
    return fmi3OK;
}

fmi3Status fmi3SetBinary(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, const size_t valueSizes[],
                         const fmi3Binary values[], size_t nValues) {
    ENTER("fmi3SetBinary");
    for (size_t i = 0; i < nvr; i++) {
        if (vr[i] != VR_BIN_IN || valueSizes[i] > sizeof(c->bin_in)) return fmi3Error;
        memcpy(c->bin_in, values[i], valueSizes[i]);
        c->bin_size = valueSizes[i];
    }
    return fmi3OK;
}

fmi3Status fmi3DoStep(fmi3Instance instance, fmi3Float64 currentCommunicationPoint,
                      fmi3Float64 communicationStepSize, fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                      fmi3Boolean *eventHandlingNeeded, fmi3Boolean *terminateSimulation, fmi3Boolean *earlyReturn,
                      fmi3Float64 *lastSuccessfulTime) {
    ENTER("fmi3DoStep");
    *eventHandlingNeeded = fmi3False;
    *terminateSimulation = fmi3False;
    *earlyReturn = fmi3False;
    *lastSuccessfulTime = currentCommunicationPoint;
    if (c->fatal) return fmi3Fatal;
    if (currentCommunicationPoint >= c->fatal_time - 1e-12) {
        c->fatal = 1;
        if (c->log) c->log(c->env, fmi3Fatal, "logStatusFatal", "Typed3: fatal_time reached");
        return fmi3Fatal;
    }
    c->time = currentCommunicationPoint + communicationStepSize;
    c->count += 1;
    outputs(c);
    *lastSuccessfulTime = c->time;
    if (c->time >= c->stop_time - 1e-12) {
        *terminateSimulation = fmi3True;
        if (c->log) c->log(c->env, fmi3OK, "logEvents", "Typed3: stop_time reached");
    }
    return fmi3OK;
}

/* What this model does not do: refused with an error, after recording the call. */
#define REFUSE(call) { ENTER(call); (void)c; return fmi3Error; }

fmi3Status fmi3GetClock(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, fmi3Clock values[])
    REFUSE("fmi3GetClock")
fmi3Status fmi3SetClock(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, const fmi3Clock values[])
    REFUSE("fmi3SetClock")
fmi3Status fmi3GetNumberOfVariableDependencies(fmi3Instance instance, fmi3ValueReference valueReference,
                                               size_t *nDependencies) REFUSE("fmi3GetNumberOfVariableDependencies")
fmi3Status fmi3GetVariableDependencies(fmi3Instance instance, fmi3ValueReference dependent,
                                       size_t elementIndicesOfDependent[], fmi3ValueReference independents[],
                                       size_t elementIndicesOfIndependents[], fmi3DependencyKind dependencyKinds[],
                                       size_t nDependencies) REFUSE("fmi3GetVariableDependencies")
fmi3Status fmi3GetFMUState(fmi3Instance instance, fmi3FMUState *FMUState) REFUSE("fmi3GetFMUState")
fmi3Status fmi3SetFMUState(fmi3Instance instance, fmi3FMUState FMUState) REFUSE("fmi3SetFMUState")
fmi3Status fmi3FreeFMUState(fmi3Instance instance, fmi3FMUState *FMUState) REFUSE("fmi3FreeFMUState")
fmi3Status fmi3SerializedFMUStateSize(fmi3Instance instance, fmi3FMUState FMUState, size_t *size)
    REFUSE("fmi3SerializedFMUStateSize")
fmi3Status fmi3SerializeFMUState(fmi3Instance instance, fmi3FMUState FMUState, fmi3Byte serializedState[],
                                 size_t size) REFUSE("fmi3SerializeFMUState")
fmi3Status fmi3DeserializeFMUState(fmi3Instance instance, const fmi3Byte serializedState[], size_t size,
                                   fmi3FMUState *FMUState) REFUSE("fmi3DeserializeFMUState")
fmi3Status fmi3GetDirectionalDerivative(fmi3Instance instance, const fmi3ValueReference unknowns[],
                                        size_t nUnknowns, const fmi3ValueReference knowns[], size_t nKnowns,
                                        const fmi3Float64 seed[], size_t nSeed, fmi3Float64 sensitivity[],
                                        size_t nSensitivity) REFUSE("fmi3GetDirectionalDerivative")
fmi3Status fmi3GetAdjointDerivative(fmi3Instance instance, const fmi3ValueReference unknowns[], size_t nUnknowns,
                                    const fmi3ValueReference knowns[], size_t nKnowns, const fmi3Float64 seed[],
                                    size_t nSeed, fmi3Float64 sensitivity[], size_t nSensitivity)
    REFUSE("fmi3GetAdjointDerivative")
fmi3Status fmi3EnterConfigurationMode(fmi3Instance instance) REFUSE("fmi3EnterConfigurationMode")
fmi3Status fmi3ExitConfigurationMode(fmi3Instance instance) REFUSE("fmi3ExitConfigurationMode")
fmi3Status fmi3GetIntervalDecimal(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                                  fmi3Float64 intervals[], fmi3IntervalQualifier qualifiers[])
    REFUSE("fmi3GetIntervalDecimal")
fmi3Status fmi3GetIntervalFraction(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                                   fmi3UInt64 counters[], fmi3UInt64 resolutions[], fmi3IntervalQualifier qualifiers[])
    REFUSE("fmi3GetIntervalFraction")
fmi3Status fmi3GetShiftDecimal(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                               fmi3Float64 shifts[]) REFUSE("fmi3GetShiftDecimal")
fmi3Status fmi3GetShiftFraction(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                                fmi3UInt64 counters[], fmi3UInt64 resolutions[]) REFUSE("fmi3GetShiftFraction")
fmi3Status fmi3SetIntervalDecimal(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                                  const fmi3Float64 intervals[]) REFUSE("fmi3SetIntervalDecimal")
fmi3Status fmi3SetIntervalFraction(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                                   const fmi3UInt64 counters[], const fmi3UInt64 resolutions[])
    REFUSE("fmi3SetIntervalFraction")
fmi3Status fmi3SetShiftDecimal(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                               const fmi3Float64 shifts[]) REFUSE("fmi3SetShiftDecimal")
fmi3Status fmi3SetShiftFraction(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                                const fmi3UInt64 counters[], const fmi3UInt64 resolutions[])
    REFUSE("fmi3SetShiftFraction")
fmi3Status fmi3EvaluateDiscreteStates(fmi3Instance instance) REFUSE("fmi3EvaluateDiscreteStates")
fmi3Status fmi3UpdateDiscreteStates(fmi3Instance instance, fmi3Boolean *discreteStatesNeedUpdate,
                                    fmi3Boolean *terminateSimulation, fmi3Boolean *nominalsOfContinuousStatesChanged,
                                    fmi3Boolean *valuesOfContinuousStatesChanged, fmi3Boolean *nextEventTimeDefined,
                                    fmi3Float64 *nextEventTime) REFUSE("fmi3UpdateDiscreteStates")
fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance instance) REFUSE("fmi3EnterContinuousTimeMode")
fmi3Status fmi3CompletedIntegratorStep(fmi3Instance instance, fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi3Boolean *enterEventMode, fmi3Boolean *terminateSimulation)
    REFUSE("fmi3CompletedIntegratorStep")
fmi3Status fmi3SetTime(fmi3Instance instance, fmi3Float64 time) REFUSE("fmi3SetTime")
fmi3Status fmi3SetContinuousStates(fmi3Instance instance, const fmi3Float64 continuousStates[],
                                   size_t nContinuousStates) REFUSE("fmi3SetContinuousStates")
fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance instance, fmi3Float64 derivatives[],
                                             size_t nContinuousStates) REFUSE("fmi3GetContinuousStateDerivatives")
fmi3Status fmi3GetEventIndicators(fmi3Instance instance, fmi3Float64 eventIndicators[], size_t nEventIndicators)
    REFUSE("fmi3GetEventIndicators")
fmi3Status fmi3GetContinuousStates(fmi3Instance instance, fmi3Float64 continuousStates[], size_t nContinuousStates)
    REFUSE("fmi3GetContinuousStates")
fmi3Status fmi3GetNominalsOfContinuousStates(fmi3Instance instance, fmi3Float64 nominals[],
                                             size_t nContinuousStates) REFUSE("fmi3GetNominalsOfContinuousStates")
fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance instance, size_t *nEventIndicators)
    REFUSE("fmi3GetNumberOfEventIndicators")
fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance instance, size_t *nContinuousStates)
    REFUSE("fmi3GetNumberOfContinuousStates")
fmi3Status fmi3EnterStepMode(fmi3Instance instance) REFUSE("fmi3EnterStepMode")
fmi3Status fmi3GetOutputDerivatives(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                                    const fmi3Int32 orders[], fmi3Float64 values[], size_t nValues)
    REFUSE("fmi3GetOutputDerivatives")
fmi3Status fmi3ActivateModelPartition(fmi3Instance instance, fmi3ValueReference clockReference,
                                      fmi3Float64 activationTime) REFUSE("fmi3ActivateModelPartition")
