/*
 * FMI 2.0 Co-Simulation and Model Exchange entry points for a model that implements model_api.h.
 * The rules (call order, what is settable when, validation) are in fmu_instance.c, shared with the
 * FMI 3.0 wrapper; this file adapts FMI 2.0's signatures and callbacks to them.
 *
 * The instantiation token (MODEL_GUID) comes from the generated model_config.h.
 */
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"
#include "fmu_instance.h"
#include "model_config.h"

static void host_log(const Instance *inst, int status, const char *category, const char *message) {
    const fmi2CallbackFunctions *cb = (const fmi2CallbackFunctions *)inst->host_data;
    if (!cb || !cb->logger) return;
    /* The logger's message is a printf format, but many importers print it without formatting:
     * pass the finished text, with '%' doubled so a formatting importer prints it unchanged. */
    char escaped[1024];
    size_t k = 0;
    for (const char *p = message; *p && k + 2 < sizeof(escaped); p++) {
        if (*p == '%') escaped[k++] = '%';
        escaped[k++] = *p;
    }
    escaped[k] = '\0';
    cb->logger(cb->componentEnvironment, inst->name, (fmi2Status)status, category, escaped);
}

static void *host_alloc(const Instance *inst, size_t n) {
    const fmi2CallbackFunctions *cb = (const fmi2CallbackFunctions *)inst->host_data;
    if (cb && cb->allocateMemory) return cb->allocateMemory(1, n);
    return calloc(1, n);
}

static void host_release(const Instance *inst, void *p) {
    const fmi2CallbackFunctions *cb = (const fmi2CallbackFunctions *)inst->host_data;
    if (!p) return;
    if (cb && cb->freeMemory) cb->freeMemory(p);
    else free(p);
}

#define ENTER(function, allowed)                                                  \
    Instance *inst = (Instance *)c;                                               \
    if (instance_bad_state(inst, function, allowed)) return fmi2Error

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[]) {
    ENTER("fmi2SetDebugLogging", ALIVE);
    (void)nCategories;
    (void)categories;
    inst->logging_on = loggingOn;
    return fmi2OK;
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation, const fmi2CallbackFunctions *functions,
                              fmi2Boolean visible, fmi2Boolean loggingOn) {
    (void)fmuResourceLocation;
    (void)visible;
    if (!functions) return NULL;
    Instance probe;
    memset(&probe, 0, sizeof(probe));
    probe.name = (char *)(instanceName ? instanceName : "?");
    probe.fmi_version = 2;
    probe.co_simulation = fmuType == fmi2CoSimulation;
    probe.logging_on = loggingOn;
    probe.time_vr = -1;
    probe.host = (Host){host_log, host_alloc, host_release};
    probe.host_data = (void *)functions;
    if (!fmuGUID || strcmp(fmuGUID, MODEL_GUID) != 0) {
        instance_log(&probe, fmi2Error, "logStatusError", "fmi2Instantiate: GUID %s does not match this binary's %s",
                     fmuGUID ? fmuGUID : "(null)", MODEL_GUID);
        return NULL;
    }
    /* The importer's callbacks struct need not outlive this call: keep a copy. */
    fmi2CallbackFunctions *cb = (fmi2CallbackFunctions *)host_alloc(&probe, sizeof(*cb));
    if (!cb) return NULL;
    *cb = *functions;
    probe.host_data = cb;
    Instance *inst = instance_new(&probe);
    if (!inst) host_release(&probe, cb);
    return inst;
}

void fmi2FreeInstance(fmi2Component c) {
    Instance *inst = (Instance *)c;
    if (!inst) return;
    Instance copy = *inst;
    instance_free(inst);
    host_release(&copy, copy.host_data);
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
    ENTER("fmi2SetupExperiment", Instantiated);
    (void)toleranceDefined;
    (void)tolerance;
    (void)stopTimeDefined;
    (void)stopTime;
    return (fmi2Status)instance_set_start_time(inst, "fmi2SetupExperiment", startTime);
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
    ENTER("fmi2EnterInitializationMode", Instantiated);
    inst->state = InitializationMode;
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    ENTER("fmi2ExitInitializationMode", InitializationMode);
    return (fmi2Status)instance_exit_initialization(inst, "fmi2ExitInitializationMode");
}

fmi2Status fmi2Terminate(fmi2Component c) {
    ENTER("fmi2Terminate", RUNNING);
    inst->state = Terminated;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c) {
    ENTER("fmi2Reset", ALIVE);
    instance_reset(inst);
    return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[]) {
    ENTER("fmi2GetReal", READABLE);
    return (fmi2Status)instance_get_reals(inst, "fmi2GetReal", vr, nvr, value);
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[]) {
    ENTER("fmi2SetReal", SETTABLE);
    return (fmi2Status)instance_set_reals(inst, "fmi2SetReal", vr, nvr, value);
}

/* The model has Real variables only. */
#define NO_SUCH_TYPE(function, states, type, value_type)                                                      \
    fmi2Status function(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, value_type value[]) {     \
        ENTER(#function, states);                                                                             \
        (void)value;                                                                                          \
        return (fmi2Status)instance_no_such_type(inst, #function, vr, nvr, type);                             \
    }

NO_SUCH_TYPE(fmi2GetInteger, READABLE, "Integer", fmi2Integer)
NO_SUCH_TYPE(fmi2GetBoolean, READABLE, "Boolean", fmi2Boolean)
NO_SUCH_TYPE(fmi2GetString, READABLE, "String", fmi2String)
NO_SUCH_TYPE(fmi2SetInteger, SETTABLE, "Integer", const fmi2Integer)
NO_SUCH_TYPE(fmi2SetBoolean, SETTABLE, "Boolean", const fmi2Boolean)
NO_SUCH_TYPE(fmi2SetString, SETTABLE, "String", const fmi2String)

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *FMUstate) {
    ENTER("fmi2GetFMUstate", ALIVE);
    return (fmi2Status)instance_get_snapshot(inst, "fmi2GetFMUstate", FMUstate);
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate FMUstate) {
    ENTER("fmi2SetFMUstate", ALIVE);
    return (fmi2Status)instance_set_snapshot(inst, "fmi2SetFMUstate", FMUstate);
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *FMUstate) {
    ENTER("fmi2FreeFMUstate", ANY_STATE);
    instance_free_snapshot(inst, FMUstate);
    return fmi2OK;
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate FMUstate, size_t *size) {
    ENTER("fmi2SerializedFMUstateSize", ALIVE);
    (void)FMUstate;
    *size = instance_snapshot_size();
    return fmi2OK;
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate FMUstate, fmi2Byte serializedState[], size_t size) {
    ENTER("fmi2SerializeFMUstate", ALIVE);
    return (fmi2Status)instance_serialize(inst, "fmi2SerializeFMUstate", FMUstate, (unsigned char *)serializedState,
                                          size);
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[], size_t size,
                                   fmi2FMUstate *FMUstate) {
    ENTER("fmi2DeSerializeFMUstate", ALIVE);
    return (fmi2Status)instance_deserialize(inst, "fmi2DeSerializeFMUstate", (const unsigned char *)serializedState,
                                            size, FMUstate);
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown_ref[], size_t nUnknown,
                                        const fmi2ValueReference vKnown_ref[], size_t nKnown,
                                        const fmi2Real dvKnown[], fmi2Real dvUnknown[]) {
    ENTER("fmi2GetDirectionalDerivative", ALIVE);
    (void)vUnknown_ref; (void)nUnknown; (void)vKnown_ref; (void)nKnown; (void)dvKnown; (void)dvUnknown;
    return (fmi2Status)instance_fail(inst, "fmi2GetDirectionalDerivative: not provided (providesDirectionalDerivative is false)");
}

/* ---------------------------------------------------------------- Model Exchange */

fmi2Status fmi2EnterEventMode(fmi2Component c) {
    ENTER("fmi2EnterEventMode", EventMode | ContinuousTimeMode);
    inst->state = EventMode;
    return fmi2OK;
}

fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo *eventInfo) {
    ENTER("fmi2NewDiscreteStates", EventMode);
    eventInfo->newDiscreteStatesNeeded = fmi2False;
    eventInfo->terminateSimulation = fmi2False;
    eventInfo->nominalsOfContinuousStatesChanged = fmi2False;
    eventInfo->valuesOfContinuousStatesChanged = fmi2False;
    eventInfo->nextEventTimeDefined = fmi2False;
    eventInfo->nextEventTime = 0.0;
    return fmi2OK;
}

fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c) {
    ENTER("fmi2EnterContinuousTimeMode", EventMode);
    inst->state = ContinuousTimeMode;
    return fmi2OK;
}

fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi2Boolean *enterEventMode, fmi2Boolean *terminateSimulation) {
    ENTER("fmi2CompletedIntegratorStep", ContinuousTimeMode);
    (void)noSetFMUStatePriorToCurrentPoint;
    *enterEventMode = fmi2False;
    *terminateSimulation = fmi2False;
    return fmi2OK;
}

fmi2Status fmi2SetTime(fmi2Component c, fmi2Real time) {
    ENTER("fmi2SetTime", EventMode | ContinuousTimeMode);
    inst->time = time;
    return fmi2OK;
}

fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t nx) {
    ENTER("fmi2SetContinuousStates", ContinuousTimeMode);
    return (fmi2Status)instance_set_states(inst, "fmi2SetContinuousStates", x, nx);
}

fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real derivatives[], size_t nx) {
    ENTER("fmi2GetDerivatives", READABLE);
    return (fmi2Status)instance_get_derivatives(inst, "fmi2GetDerivatives", derivatives, nx);
}

fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real eventIndicators[], size_t ni) {
    ENTER("fmi2GetEventIndicators", READABLE);
    return (fmi2Status)instance_get_event_indicators(inst, "fmi2GetEventIndicators", eventIndicators, ni);
}

fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t nx) {
    ENTER("fmi2GetContinuousStates", READABLE);
    return (fmi2Status)instance_get_states(inst, "fmi2GetContinuousStates", x, nx);
}

fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real x_nominal[], size_t nx) {
    ENTER("fmi2GetNominalsOfContinuousStates", ALIVE);
    return (fmi2Status)instance_get_nominals(inst, "fmi2GetNominalsOfContinuousStates", x_nominal, nx);
}

/* ---------------------------------------------------------------- Co-Simulation */

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[]) {
    ENTER("fmi2SetRealInputDerivatives", Instantiated | InitializationMode | StepMode);
    (void)vr; (void)order; (void)value;
    if (nvr > 0)
        return (fmi2Status)instance_fail(inst, "fmi2SetRealInputDerivatives: not supported (canInterpolateInputs is false)");
    return fmi2OK;
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Integer order[], fmi2Real value[]) {
    ENTER("fmi2GetRealOutputDerivatives", StepMode | Terminated | Error);
    (void)vr; (void)order; (void)value;
    if (nvr > 0)
        return (fmi2Status)instance_fail(inst, "fmi2GetRealOutputDerivatives: not supported (maxOutputDerivativeOrder is 0)");
    return fmi2OK;
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint, fmi2Real communicationStepSize,
                      fmi2Boolean noSetFMUStatePriorToCurrentPoint) {
    ENTER("fmi2DoStep", StepMode);
    (void)noSetFMUStatePriorToCurrentPoint;
    return (fmi2Status)instance_do_step(inst, "fmi2DoStep", currentCommunicationPoint, communicationStepSize);
}

fmi2Status fmi2CancelStep(fmi2Component c) {
    ENTER("fmi2CancelStep", StepMode);
    return (fmi2Status)instance_fail(inst, "fmi2CancelStep: not supported (doStep never returns fmi2Pending)");
}

static fmi2Status status_query(fmi2Component c, const char *function) {
    ENTER(function, StepMode | Terminated | Error);
    return (fmi2Status)instance_fail(inst, "%s: no asynchronous status is provided", function);
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value) {
    (void)s; (void)value;
    return status_query(c, "fmi2GetStatus");
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *value) {
    Instance *inst = (Instance *)c;
    if (s == fmi2LastSuccessfulTime && inst &&
        !instance_bad_state(inst, "fmi2GetRealStatus", StepMode | Terminated | Error)) {
        *value = inst->time;
        return fmi2OK;
    }
    return status_query(c, "fmi2GetRealStatus");
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *value) {
    (void)s; (void)value;
    return status_query(c, "fmi2GetIntegerStatus");
}

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *value) {
    (void)s; (void)value;
    return status_query(c, "fmi2GetBooleanStatus");
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *value) {
    (void)s; (void)value;
    return status_query(c, "fmi2GetStringStatus");
}
