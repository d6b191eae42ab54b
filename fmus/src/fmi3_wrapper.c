/*
 * FMI 3.0 Co-Simulation and Model Exchange entry points for a model that implements model_api.h.
 * The rules (call order, what is settable when, validation) are in fmu_instance.c, shared with the
 * FMI 2.0 wrapper; this file adapts FMI 3.0's signatures to them. The model has Float64 variables
 * only, no clocks, no event indicators and no structural parameters; every other entry point is
 * present (the standard asks for all of them) and refuses with a message saying why.
 *
 * The instantiation token (MODEL_GUID) and the time variable's reference come from model_config.h.
 *
 * A sampled build (model_config.h defines MODEL_VR_SAMPLE, a compiled law's FMI 3.0 build with a
 * sample interval) has one input clock, `sample`, of fixed interval MODEL_SAMPLE_INTERVAL, and
 * hasEventMode. Instantiated with eventModeUsed, the law runs only at the clock's ticks: setting the
 * clock in Event Mode and fmi3UpdateDiscreteStates compute the outputs from the inputs of that
 * instant, hold them, and advance the law's state by the interval; fmi3DoStep only advances time.
 * Without eventModeUsed the clock cannot tick and the law runs at every step as in the other builds.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fmi3Functions.h"
#include "fmu_instance.h"
#include "model_config.h"

#ifdef MODEL_VR_SAMPLE
typedef struct {
    int on;          /* eventModeUsed: the law runs at ticks only */
    int active;      /* the clock was set in this Event Mode */
    double interval; /* the clock's interval (fmi3SetIntervalDecimal in Initialization Mode) */
    double held[MODEL_N_VARS];
} Sampling;
#endif

typedef struct {
    fmi3InstanceEnvironment env;
    fmi3LogMessageCallback log;
#ifdef MODEL_VR_SAMPLE
    Sampling sampling;
#endif
} Callbacks;

static void host_log(const Instance *inst, int status, const char *category, const char *message) {
    const Callbacks *cb = (const Callbacks *)inst->host_data;
    if (cb && cb->log) cb->log(cb->env, (fmi3Status)status, category, message);
}

static void *host_alloc(const Instance *inst, size_t n) {
    (void)inst;
    return calloc(1, n);
}

static void host_release(const Instance *inst, void *p) {
    (void)inst;
    free(p);
}

#define ENTER(function, allowed)                                                  \
    Instance *inst = (Instance *)instance;                                        \
    if (instance_bad_state(inst, function, allowed)) return fmi3Error

#ifdef MODEL_VR_SAMPLE
static Sampling *sampling(const Instance *inst) { return &((Callbacks *)inst->host_data)->sampling; }

static void sampling_reset(Sampling *sp, int on) {
    memset(sp, 0, sizeof(*sp));
    sp->on = on;
    sp->interval = MODEL_SAMPLE_INTERVAL;
}

/* A tick: the outputs from the present inputs, held until the next tick; the law's state advanced by
 * the interval (as a twin stepped once per interval would be). */
static int sampling_tick(Instance *inst) {
    Sampling *sp = sampling(inst);
    char msg[256];
    if (model_validate(inst->data, msg, sizeof(msg)))
        return instance_fail(inst, "fmi3UpdateDiscreteStates at t = %g: %s", inst->time, msg);
    for (unsigned int vr = 1; vr < MODEL_N_VARS; vr++)
        if (model_variable_kind(vr) == VAR_OUTPUT) model_get_real(inst->data, vr, &sp->held[vr]);
    model_step(inst->data, sp->interval);
    return ST_OK;
}
#endif

static Instance *instantiate(const char *function, fmi3String name, fmi3String token, int co_simulation,
                             fmi3Boolean loggingOn, fmi3InstanceEnvironment env, fmi3LogMessageCallback log) {
    Callbacks given;
    memset(&given, 0, sizeof(given));
    given.env = env;
    given.log = log;
    Instance probe;
    memset(&probe, 0, sizeof(probe));
    probe.name = (char *)(name ? name : "?");
    probe.fmi_version = 3;
    probe.co_simulation = co_simulation;
    probe.logging_on = loggingOn;
    probe.time_vr = MODEL_VR_TIME;
    probe.host = (Host){host_log, host_alloc, host_release};
    probe.host_data = &given;
    if (!token || strcmp(token, MODEL_GUID) != 0) {
        instance_log(&probe, fmi3Error, "logStatusError", "%s: instantiationToken %s does not match this binary's %s",
                     function, token ? token : "(null)", MODEL_GUID);
        return NULL;
    }
    Callbacks *kept = (Callbacks *)calloc(1, sizeof(Callbacks));
    if (!kept) return NULL;
    *kept = given;
    probe.host_data = kept;
    Instance *inst = instance_new(&probe);
    if (!inst) free(kept);
    return inst;
}

const char *fmi3GetVersion(void) { return fmi3Version; }

fmi3Status fmi3SetDebugLogging(fmi3Instance instance, fmi3Boolean loggingOn, size_t nCategories,
                               const fmi3String categories[]) {
    ENTER("fmi3SetDebugLogging", ALIVE);
    (void)nCategories;
    (void)categories;
    inst->logging_on = loggingOn;
    return fmi3OK;
}

fmi3Instance fmi3InstantiateModelExchange(fmi3String instanceName, fmi3String instantiationToken,
                                          fmi3String resourcePath, fmi3Boolean visible, fmi3Boolean loggingOn,
                                          fmi3InstanceEnvironment instanceEnvironment,
                                          fmi3LogMessageCallback logMessage) {
    (void)resourcePath;
    (void)visible;
    return instantiate("fmi3InstantiateModelExchange", instanceName, instantiationToken, 0, loggingOn,
                       instanceEnvironment, logMessage);
}

fmi3Instance fmi3InstantiateCoSimulation(fmi3String instanceName, fmi3String instantiationToken,
                                         fmi3String resourcePath, fmi3Boolean visible, fmi3Boolean loggingOn,
                                         fmi3Boolean eventModeUsed, fmi3Boolean earlyReturnAllowed,
                                         const fmi3ValueReference requiredIntermediateVariables[],
                                         size_t nRequiredIntermediateVariables,
                                         fmi3InstanceEnvironment instanceEnvironment,
                                         fmi3LogMessageCallback logMessage,
                                         fmi3IntermediateUpdateCallback intermediateUpdate) {
    (void)resourcePath;
    (void)visible;
    (void)earlyReturnAllowed;
    (void)requiredIntermediateVariables;
    (void)nRequiredIntermediateVariables;
    (void)intermediateUpdate;
#ifdef MODEL_VR_SAMPLE
    Instance *inst = instantiate("fmi3InstantiateCoSimulation", instanceName, instantiationToken, 1, loggingOn,
                                 instanceEnvironment, logMessage);
    if (inst) sampling_reset(sampling(inst), eventModeUsed);
    return inst;
#else
    /* hasEventMode is false: an importer asking for event mode gets step mode, which the standard
     * allows (the FMU has no events to report). */
    (void)eventModeUsed;
    return instantiate("fmi3InstantiateCoSimulation", instanceName, instantiationToken, 1, loggingOn,
                       instanceEnvironment, logMessage);
#endif
}

fmi3Instance fmi3InstantiateScheduledExecution(fmi3String instanceName, fmi3String instantiationToken,
                                               fmi3String resourcePath, fmi3Boolean visible, fmi3Boolean loggingOn,
                                               fmi3InstanceEnvironment instanceEnvironment,
                                               fmi3LogMessageCallback logMessage, fmi3ClockUpdateCallback clockUpdate,
                                               fmi3LockPreemptionCallback lockPreemption,
                                               fmi3UnlockPreemptionCallback unlockPreemption) {
    (void)instantiationToken; (void)resourcePath; (void)visible; (void)loggingOn;
    (void)clockUpdate; (void)lockPreemption; (void)unlockPreemption;
    if (logMessage)
        logMessage(instanceEnvironment, fmi3Error, "logStatusError",
                   "fmi3InstantiateScheduledExecution: not supported (the model description offers CoSimulation "
                   "and ModelExchange)");
    (void)instanceName;
    return NULL;
}

void fmi3FreeInstance(fmi3Instance instance) {
    Instance *inst = (Instance *)instance;
    if (!inst) return;
    void *kept = inst->host_data;
    instance_free(inst);
    free(kept);
}

fmi3Status fmi3EnterInitializationMode(fmi3Instance instance, fmi3Boolean toleranceDefined, fmi3Float64 tolerance,
                                       fmi3Float64 startTime, fmi3Boolean stopTimeDefined, fmi3Float64 stopTime) {
    ENTER("fmi3EnterInitializationMode", Instantiated);
    (void)toleranceDefined;
    (void)tolerance;
    (void)stopTimeDefined;
    (void)stopTime;
    if (instance_set_start_time(inst, "fmi3EnterInitializationMode", startTime)) return fmi3Error;
    inst->state = InitializationMode;
    return fmi3OK;
}

fmi3Status fmi3ExitInitializationMode(fmi3Instance instance) {
    ENTER("fmi3ExitInitializationMode", InitializationMode);
    int status = instance_exit_initialization(inst, "fmi3ExitInitializationMode");
#ifdef MODEL_VR_SAMPLE
    if (status == ST_OK && inst->co_simulation && sampling(inst)->on) inst->state = EventMode;
#endif
    return (fmi3Status)status;
}

fmi3Status fmi3EnterEventMode(fmi3Instance instance) {
#ifdef MODEL_VR_SAMPLE
    if (instance && ((Instance *)instance)->co_simulation && sampling((Instance *)instance)->on) {
        ENTER("fmi3EnterEventMode", StepMode);
        inst->state = EventMode;
        return fmi3OK;
    }
#endif
    ENTER("fmi3EnterEventMode", EventMode | ContinuousTimeMode);
    if (inst->co_simulation)
        return (fmi3Status)instance_fail(inst, "fmi3EnterEventMode: not supported in Co-Simulation (hasEventMode is false)");
    inst->state = EventMode;
    return fmi3OK;
}

fmi3Status fmi3Terminate(fmi3Instance instance) {
    ENTER("fmi3Terminate", RUNNING);
    inst->state = Terminated;
    return fmi3OK;
}

fmi3Status fmi3Reset(fmi3Instance instance) {
    ENTER("fmi3Reset", ALIVE);
    instance_reset(inst);
#ifdef MODEL_VR_SAMPLE
    sampling_reset(sampling(inst), sampling(inst)->on);
#endif
    return fmi3OK;
}

/* Scalar variables only: nValues equals nValueReferences. */
static int bad_count(Instance *inst, const char *function, size_t nvr, size_t nvalues) {
    if (nvr == nvalues) return 0;
    instance_fail(inst, "%s: %u values for %u value references (the model has scalar variables only)", function,
                  (unsigned)nvalues, (unsigned)nvr);
    return 1;
}

fmi3Status fmi3GetFloat64(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences,
                          fmi3Float64 values[], size_t nValues) {
    ENTER("fmi3GetFloat64", READABLE);
    if (bad_count(inst, "fmi3GetFloat64", nValueReferences, nValues)) return fmi3Error;
#ifdef MODEL_VR_SAMPLE
    if (sampling(inst)->on && inst->state != InitializationMode) { /* the outputs of the last tick */
        for (size_t i = 0; i < nValueReferences; i++) {
            unsigned int vr = valueReferences[i];
            if (model_variable_kind(vr) == VAR_OUTPUT) values[i] = sampling(inst)->held[vr];
            else if (instance_get_reals(inst, "fmi3GetFloat64", &valueReferences[i], 1, &values[i])) return fmi3Error;
        }
        return fmi3OK;
    }
#endif
    return (fmi3Status)instance_get_reals(inst, "fmi3GetFloat64", valueReferences, nValueReferences, values);
}

fmi3Status fmi3SetFloat64(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences,
                          const fmi3Float64 values[], size_t nValues) {
    ENTER("fmi3SetFloat64", SETTABLE);
    if (bad_count(inst, "fmi3SetFloat64", nValueReferences, nValues)) return fmi3Error;
    for (size_t i = 0; i < nValueReferences; i++)
        if (valueReferences[i] == MODEL_VR_TIME)
            return (fmi3Status)instance_fail(inst, "fmi3SetFloat64: value reference %u is the time, which is not settable",
                                             valueReferences[i]);
    return (fmi3Status)instance_set_reals(inst, "fmi3SetFloat64", valueReferences, nValueReferences, values);
}

/* The value types the model has none of. */
#define NO_SUCH_TYPE(function, states, type, value_type)                                                          \
    fmi3Status function(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, value_type values[],   \
                        size_t nValues) {                                                                         \
        ENTER(#function, states);                                                                                 \
        (void)values;                                                                                             \
        (void)nValues;                                                                                            \
        return (fmi3Status)instance_no_such_type(inst, #function, vr, nvr, type);                                 \
    }

NO_SUCH_TYPE(fmi3GetFloat32, READABLE, "Float32", fmi3Float32)
NO_SUCH_TYPE(fmi3GetInt8, READABLE, "Int8", fmi3Int8)
NO_SUCH_TYPE(fmi3GetUInt8, READABLE, "UInt8", fmi3UInt8)
NO_SUCH_TYPE(fmi3GetInt16, READABLE, "Int16", fmi3Int16)
NO_SUCH_TYPE(fmi3GetUInt16, READABLE, "UInt16", fmi3UInt16)
NO_SUCH_TYPE(fmi3GetInt32, READABLE, "Int32", fmi3Int32)
NO_SUCH_TYPE(fmi3GetUInt32, READABLE, "UInt32", fmi3UInt32)
NO_SUCH_TYPE(fmi3GetInt64, READABLE, "Int64", fmi3Int64)
NO_SUCH_TYPE(fmi3GetUInt64, READABLE, "UInt64", fmi3UInt64)
NO_SUCH_TYPE(fmi3GetBoolean, READABLE, "Boolean", fmi3Boolean)
NO_SUCH_TYPE(fmi3GetString, READABLE, "String", fmi3String)
NO_SUCH_TYPE(fmi3SetFloat32, SETTABLE, "Float32", const fmi3Float32)
NO_SUCH_TYPE(fmi3SetInt8, SETTABLE, "Int8", const fmi3Int8)
NO_SUCH_TYPE(fmi3SetUInt8, SETTABLE, "UInt8", const fmi3UInt8)
NO_SUCH_TYPE(fmi3SetInt16, SETTABLE, "Int16", const fmi3Int16)
NO_SUCH_TYPE(fmi3SetUInt16, SETTABLE, "UInt16", const fmi3UInt16)
NO_SUCH_TYPE(fmi3SetInt32, SETTABLE, "Int32", const fmi3Int32)
NO_SUCH_TYPE(fmi3SetUInt32, SETTABLE, "UInt32", const fmi3UInt32)
NO_SUCH_TYPE(fmi3SetInt64, SETTABLE, "Int64", const fmi3Int64)
NO_SUCH_TYPE(fmi3SetUInt64, SETTABLE, "UInt64", const fmi3UInt64)
NO_SUCH_TYPE(fmi3SetBoolean, SETTABLE, "Boolean", const fmi3Boolean)
NO_SUCH_TYPE(fmi3SetString, SETTABLE, "String", const fmi3String)

fmi3Status fmi3GetBinary(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, size_t valueSizes[],
                         fmi3Binary values[], size_t nValues) {
    ENTER("fmi3GetBinary", READABLE);
    (void)valueSizes; (void)values; (void)nValues;
    return (fmi3Status)instance_no_such_type(inst, "fmi3GetBinary", vr, nvr, "Binary");
}

fmi3Status fmi3SetBinary(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, const size_t valueSizes[],
                         const fmi3Binary values[], size_t nValues) {
    ENTER("fmi3SetBinary", SETTABLE);
    (void)valueSizes; (void)values; (void)nValues;
    return (fmi3Status)instance_no_such_type(inst, "fmi3SetBinary", vr, nvr, "Binary");
}

fmi3Status fmi3GetClock(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, fmi3Clock values[]) {
    ENTER("fmi3GetClock", READABLE);
    (void)values;
    return (fmi3Status)instance_no_such_type(inst, "fmi3GetClock", vr, nvr, "Clock");
}

fmi3Status fmi3SetClock(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, const fmi3Clock values[]) {
    ENTER("fmi3SetClock", SETTABLE);
#ifdef MODEL_VR_SAMPLE
    if (nvr == 1 && vr[0] == MODEL_VR_SAMPLE) {
        if (inst->state != EventMode || !sampling(inst)->on)
            return (fmi3Status)instance_fail(inst, "fmi3SetClock(sample): only in Event Mode (with eventModeUsed)");
        sampling(inst)->active = values[0];
        return fmi3OK;
    }
#endif
    (void)values;
    return (fmi3Status)instance_no_such_type(inst, "fmi3SetClock", vr, nvr, "Clock");
}

static fmi3Status not_provided(fmi3Instance instance, const char *function, const char *why) {
    ENTER(function, ANY_STATE);
    return (fmi3Status)instance_fail(inst, "%s: not provided (%s)", function, why);
}

fmi3Status fmi3GetNumberOfVariableDependencies(fmi3Instance instance, fmi3ValueReference valueReference,
                                               size_t *nDependencies) {
    (void)valueReference; (void)nDependencies;
    return not_provided(instance, "fmi3GetNumberOfVariableDependencies", "the model description lists them");
}

fmi3Status fmi3GetVariableDependencies(fmi3Instance instance, fmi3ValueReference dependent,
                                       size_t elementIndicesOfDependent[], fmi3ValueReference independents[],
                                       size_t elementIndicesOfIndependents[], fmi3DependencyKind dependencyKinds[],
                                       size_t nDependencies) {
    (void)dependent; (void)elementIndicesOfDependent; (void)independents; (void)elementIndicesOfIndependents;
    (void)dependencyKinds; (void)nDependencies;
    return not_provided(instance, "fmi3GetVariableDependencies", "the model description lists them");
}

fmi3Status fmi3GetFMUState(fmi3Instance instance, fmi3FMUState *FMUState) {
    ENTER("fmi3GetFMUState", ALIVE);
    return (fmi3Status)instance_get_snapshot(inst, "fmi3GetFMUState", FMUState);
}

fmi3Status fmi3SetFMUState(fmi3Instance instance, fmi3FMUState FMUState) {
    ENTER("fmi3SetFMUState", ALIVE);
    return (fmi3Status)instance_set_snapshot(inst, "fmi3SetFMUState", FMUState);
}

fmi3Status fmi3FreeFMUState(fmi3Instance instance, fmi3FMUState *FMUState) {
    ENTER("fmi3FreeFMUState", ANY_STATE);
    instance_free_snapshot(inst, FMUState);
    return fmi3OK;
}

fmi3Status fmi3SerializedFMUStateSize(fmi3Instance instance, fmi3FMUState FMUState, size_t *size) {
    ENTER("fmi3SerializedFMUStateSize", ALIVE);
    (void)FMUState;
    *size = instance_snapshot_size();
    return fmi3OK;
}

fmi3Status fmi3SerializeFMUState(fmi3Instance instance, fmi3FMUState FMUState, fmi3Byte serializedState[],
                                 size_t size) {
    ENTER("fmi3SerializeFMUState", ALIVE);
    return (fmi3Status)instance_serialize(inst, "fmi3SerializeFMUState", FMUState, serializedState, size);
}

fmi3Status fmi3DeserializeFMUState(fmi3Instance instance, const fmi3Byte serializedState[], size_t size,
                                   fmi3FMUState *FMUState) {
    ENTER("fmi3DeserializeFMUState", ALIVE);
    return (fmi3Status)instance_deserialize(inst, "fmi3DeserializeFMUState", serializedState, size, FMUState);
}

fmi3Status fmi3GetDirectionalDerivative(fmi3Instance instance, const fmi3ValueReference unknowns[], size_t nUnknowns,
                                        const fmi3ValueReference knowns[], size_t nKnowns, const fmi3Float64 seed[],
                                        size_t nSeed, fmi3Float64 sensitivity[], size_t nSensitivity) {
    (void)unknowns; (void)nUnknowns; (void)knowns; (void)nKnowns; (void)seed; (void)nSeed; (void)sensitivity;
    (void)nSensitivity;
    return not_provided(instance, "fmi3GetDirectionalDerivative", "providesDirectionalDerivatives is false");
}

fmi3Status fmi3GetAdjointDerivative(fmi3Instance instance, const fmi3ValueReference unknowns[], size_t nUnknowns,
                                    const fmi3ValueReference knowns[], size_t nKnowns, const fmi3Float64 seed[],
                                    size_t nSeed, fmi3Float64 sensitivity[], size_t nSensitivity) {
    (void)unknowns; (void)nUnknowns; (void)knowns; (void)nKnowns; (void)seed; (void)nSeed; (void)sensitivity;
    (void)nSensitivity;
    return not_provided(instance, "fmi3GetAdjointDerivative", "providesAdjointDerivatives is false");
}

fmi3Status fmi3EnterConfigurationMode(fmi3Instance instance) {
    return not_provided(instance, "fmi3EnterConfigurationMode", "the model has no structural parameters");
}

fmi3Status fmi3ExitConfigurationMode(fmi3Instance instance) {
    return not_provided(instance, "fmi3ExitConfigurationMode", "the model has no structural parameters");
}

fmi3Status fmi3GetIntervalDecimal(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                  size_t nValueReferences, fmi3Float64 intervals[],
                                  fmi3IntervalQualifier qualifiers[]) {
#ifdef MODEL_VR_SAMPLE
    if (nValueReferences == 1 && valueReferences[0] == MODEL_VR_SAMPLE) {
        ENTER("fmi3GetIntervalDecimal", InitializationMode | EventMode);
        intervals[0] = sampling(inst)->interval;
        qualifiers[0] = fmi3IntervalUnchanged; /* a fixed interval, the description's or the importer's */
        return fmi3OK;
    }
#endif
    (void)valueReferences; (void)nValueReferences; (void)intervals; (void)qualifiers;
    return not_provided(instance, "fmi3GetIntervalDecimal", "the model has no clocks");
}

fmi3Status fmi3GetIntervalFraction(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                   size_t nValueReferences, fmi3UInt64 counters[], fmi3UInt64 resolutions[],
                                   fmi3IntervalQualifier qualifiers[]) {
    (void)valueReferences; (void)nValueReferences; (void)counters; (void)resolutions; (void)qualifiers;
    return not_provided(instance, "fmi3GetIntervalFraction", "the model has no clocks");
}

fmi3Status fmi3GetShiftDecimal(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                               size_t nValueReferences, fmi3Float64 shifts[]) {
    (void)valueReferences; (void)nValueReferences; (void)shifts;
    return not_provided(instance, "fmi3GetShiftDecimal", "the model has no clocks");
}

fmi3Status fmi3GetShiftFraction(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                size_t nValueReferences, fmi3UInt64 counters[], fmi3UInt64 resolutions[]) {
    (void)valueReferences; (void)nValueReferences; (void)counters; (void)resolutions;
    return not_provided(instance, "fmi3GetShiftFraction", "the model has no clocks");
}

fmi3Status fmi3SetIntervalDecimal(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                  size_t nValueReferences, const fmi3Float64 intervals[]) {
#ifdef MODEL_VR_SAMPLE
    if (nValueReferences == 1 && valueReferences[0] == MODEL_VR_SAMPLE) {
        ENTER("fmi3SetIntervalDecimal", InitializationMode); /* a fixed clock: before the run only */
        if (!(intervals[0] > 0.0) || !isfinite(intervals[0]))
            return (fmi3Status)instance_fail(inst, "fmi3SetIntervalDecimal(sample) = %g is invalid: expected a "
                                                   "finite value > 0", intervals[0]);
        sampling(inst)->interval = intervals[0];
        return fmi3OK;
    }
#endif
    (void)valueReferences; (void)nValueReferences; (void)intervals;
    return not_provided(instance, "fmi3SetIntervalDecimal", "the model has no clocks");
}

fmi3Status fmi3SetIntervalFraction(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                   size_t nValueReferences, const fmi3UInt64 counters[],
                                   const fmi3UInt64 resolutions[]) {
    (void)valueReferences; (void)nValueReferences; (void)counters; (void)resolutions;
    return not_provided(instance, "fmi3SetIntervalFraction", "the model has no clocks");
}

fmi3Status fmi3SetShiftDecimal(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                               size_t nValueReferences, const fmi3Float64 shifts[]) {
    (void)valueReferences; (void)nValueReferences; (void)shifts;
    return not_provided(instance, "fmi3SetShiftDecimal", "the model has no clocks");
}

fmi3Status fmi3SetShiftFraction(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                size_t nValueReferences, const fmi3UInt64 counters[],
                                const fmi3UInt64 resolutions[]) {
    (void)valueReferences; (void)nValueReferences; (void)counters; (void)resolutions;
    return not_provided(instance, "fmi3SetShiftFraction", "the model has no clocks");
}

fmi3Status fmi3EvaluateDiscreteStates(fmi3Instance instance) {
    ENTER("fmi3EvaluateDiscreteStates", ALIVE);
    return fmi3OK; /* no discrete states */
}

fmi3Status fmi3UpdateDiscreteStates(fmi3Instance instance, fmi3Boolean *discreteStatesNeedUpdate,
                                    fmi3Boolean *terminateSimulation, fmi3Boolean *nominalsOfContinuousStatesChanged,
                                    fmi3Boolean *valuesOfContinuousStatesChanged, fmi3Boolean *nextEventTimeDefined,
                                    fmi3Float64 *nextEventTime) {
    ENTER("fmi3UpdateDiscreteStates", EventMode);
#ifdef MODEL_VR_SAMPLE
    if (sampling(inst)->active) {
        sampling(inst)->active = 0;
        if (sampling_tick(inst)) return fmi3Error;
    }
#endif
    *discreteStatesNeedUpdate = fmi3False;
    *terminateSimulation = fmi3False;
    *nominalsOfContinuousStatesChanged = fmi3False;
    *valuesOfContinuousStatesChanged = fmi3False;
    *nextEventTimeDefined = fmi3False;
    *nextEventTime = 0.0;
    return fmi3OK;
}

/* ---------------------------------------------------------------- Model Exchange */

fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance instance) {
    ENTER("fmi3EnterContinuousTimeMode", EventMode);
    inst->state = ContinuousTimeMode;
    return fmi3OK;
}

fmi3Status fmi3CompletedIntegratorStep(fmi3Instance instance, fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi3Boolean *enterEventMode, fmi3Boolean *terminateSimulation) {
    ENTER("fmi3CompletedIntegratorStep", ContinuousTimeMode);
    (void)noSetFMUStatePriorToCurrentPoint;
    *enterEventMode = fmi3False;
    *terminateSimulation = fmi3False;
    return fmi3OK;
}

fmi3Status fmi3SetTime(fmi3Instance instance, fmi3Float64 time) {
    ENTER("fmi3SetTime", EventMode | ContinuousTimeMode);
    inst->time = time;
    return fmi3OK;
}

fmi3Status fmi3SetContinuousStates(fmi3Instance instance, const fmi3Float64 continuousStates[],
                                   size_t nContinuousStates) {
    ENTER("fmi3SetContinuousStates", ContinuousTimeMode);
    return (fmi3Status)instance_set_states(inst, "fmi3SetContinuousStates", continuousStates, nContinuousStates);
}

fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance instance, fmi3Float64 derivatives[],
                                             size_t nContinuousStates) {
    ENTER("fmi3GetContinuousStateDerivatives", READABLE);
    return (fmi3Status)instance_get_derivatives(inst, "fmi3GetContinuousStateDerivatives",
                                                derivatives, nContinuousStates);
}

fmi3Status fmi3GetEventIndicators(fmi3Instance instance, fmi3Float64 eventIndicators[], size_t nEventIndicators) {
    ENTER("fmi3GetEventIndicators", READABLE);
    return (fmi3Status)instance_get_event_indicators(inst, "fmi3GetEventIndicators",
                                                     eventIndicators, nEventIndicators);
}

fmi3Status fmi3GetContinuousStates(fmi3Instance instance, fmi3Float64 continuousStates[], size_t nContinuousStates) {
    ENTER("fmi3GetContinuousStates", READABLE);
    return (fmi3Status)instance_get_states(inst, "fmi3GetContinuousStates", continuousStates, nContinuousStates);
}

fmi3Status fmi3GetNominalsOfContinuousStates(fmi3Instance instance, fmi3Float64 nominals[], size_t nContinuousStates) {
    ENTER("fmi3GetNominalsOfContinuousStates", ALIVE);
    return (fmi3Status)instance_get_nominals(inst, "fmi3GetNominalsOfContinuousStates", nominals, nContinuousStates);
}

fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance instance, size_t *nEventIndicators) {
    ENTER("fmi3GetNumberOfEventIndicators", ALIVE);
    *nEventIndicators = 0;
    return fmi3OK;
}

fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance instance, size_t *nContinuousStates) {
    ENTER("fmi3GetNumberOfContinuousStates", ALIVE);
    *nContinuousStates = model_n_states();
    return fmi3OK;
}

/* ---------------------------------------------------------------- Co-Simulation */

fmi3Status fmi3EnterStepMode(fmi3Instance instance) {
    ENTER("fmi3EnterStepMode", EventMode);
#ifdef MODEL_VR_SAMPLE
    if (inst->co_simulation && sampling(inst)->on) {
        inst->state = StepMode;
        return fmi3OK;
    }
#endif
    return (fmi3Status)instance_fail(inst, "fmi3EnterStepMode: not needed (hasEventMode is false: the FMU is in "
                                           "step mode after initialization)");
}

fmi3Status fmi3GetOutputDerivatives(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                    size_t nValueReferences, const fmi3Int32 orders[], fmi3Float64 values[],
                                    size_t nValues) {
    ENTER("fmi3GetOutputDerivatives", StepMode | Terminated | Error);
    (void)valueReferences; (void)orders; (void)values; (void)nValues;
    if (nValueReferences > 0)
        return (fmi3Status)instance_fail(inst, "fmi3GetOutputDerivatives: not supported (maxOutputDerivativeOrder is 0)");
    return fmi3OK;
}

fmi3Status fmi3DoStep(fmi3Instance instance, fmi3Float64 currentCommunicationPoint, fmi3Float64 communicationStepSize,
                      fmi3Boolean noSetFMUStatePriorToCurrentPoint, fmi3Boolean *eventHandlingNeeded,
                      fmi3Boolean *terminateSimulation, fmi3Boolean *earlyReturn, fmi3Float64 *lastSuccessfulTime) {
    ENTER("fmi3DoStep", StepMode);
    (void)noSetFMUStatePriorToCurrentPoint;
#ifdef MODEL_VR_SAMPLE
    int status = (sampling(inst)->on ? instance_hold_step : instance_do_step)(inst, "fmi3DoStep",
                                                                             currentCommunicationPoint,
                                                                             communicationStepSize);
#else
    int status = instance_do_step(inst, "fmi3DoStep", currentCommunicationPoint, communicationStepSize);
#endif
    *eventHandlingNeeded = fmi3False;
    *terminateSimulation = fmi3False;
    *earlyReturn = fmi3False;
    *lastSuccessfulTime = inst->time;
    return (fmi3Status)status;
}

fmi3Status fmi3ActivateModelPartition(fmi3Instance instance, fmi3ValueReference clockReference,
                                      fmi3Float64 activationTime) {
    (void)clockReference; (void)activationTime;
    return not_provided(instance, "fmi3ActivateModelPartition", "Scheduled Execution is not offered");
}
