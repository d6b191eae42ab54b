/*
 * Generic FMI 2.0 Co-Simulation and Model Exchange wrapper around a model that implements
 * model_api.h. The call order is enforced here, once, with a bit mask of the states in which
 * each function may be called; models never check it themselves.
 *
 * The instantiation token (MODEL_GUID) comes from the generated model_config.h.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"
#include "model_api.h"
#include "model_config.h"

typedef enum {
    StartAndEnd = 1 << 0,
    Instantiated = 1 << 1,
    InitializationMode = 1 << 2,
    StepComplete = 1 << 3,
    EventMode = 1 << 4,
    ContinuousTimeMode = 1 << 5,
    Terminated = 1 << 6,
    Error = 1 << 7,
    Fatal = 1 << 8
} ModelState;

#define ANY_STATE (~0)
#define ALIVE (Instantiated | InitializationMode | StepComplete | EventMode | ContinuousTimeMode | Terminated | Error)
#define RUNNING (StepComplete | EventMode | ContinuousTimeMode)
#define READABLE (InitializationMode | RUNNING | Terminated | Error)

typedef struct {
    char *name;
    fmi2Type type;
    fmi2CallbackFunctions cb;
    fmi2Boolean logging_on;
    ModelState state;
    double time;
    ModelData *data;
} Instance;

typedef struct {
    ModelState state;
    double time;
    /* ModelData follows */
} Snapshot;

static const char *state_name(ModelState s) {
    switch (s) {
    case StartAndEnd: return "StartAndEnd";
    case Instantiated: return "Instantiated";
    case InitializationMode: return "InitializationMode";
    case StepComplete: return "StepComplete";
    case EventMode: return "EventMode";
    case ContinuousTimeMode: return "ContinuousTimeMode";
    case Terminated: return "Terminated";
    case Error: return "Error";
    case Fatal: return "Fatal";
    }
    return "unknown";
}

static void log_message(const Instance *inst, fmi2Status status, const char *category, const char *fmt, ...) {
    if (!inst || !inst->cb.logger) return;
    if (!inst->logging_on && status < fmi2Warning) return;
    char buf[512], escaped[1024];
    va_list args;
    va_start(args, fmt);
    vsnprintf(buf, sizeof(buf), fmt, args);
    va_end(args);
    /* The logger's message is a printf format, but many importers print it without formatting:
     * pass the finished text, with '%' doubled so a formatting importer prints it unchanged. */
    size_t k = 0;
    for (const char *p = buf; *p && k + 2 < sizeof(escaped); p++) {
        if (*p == '%') escaped[k++] = '%';
        escaped[k++] = *p;
    }
    escaped[k] = '\0';
    inst->cb.logger(inst->cb.componentEnvironment, inst->name, status, category, escaped);
}

static fmi2Status fail(Instance *inst, const char *fmt, ...) {
    char buf[512];
    va_list args;
    va_start(args, fmt);
    vsnprintf(buf, sizeof(buf), fmt, args);
    va_end(args);
    log_message(inst, fmi2Error, "logStatusError", "%s", buf);
    inst->state = Error;
    return fmi2Error;
}

/* Returns nonzero (after logging) when the call is not allowed in the instance's state. */
static int bad_state(Instance *inst, const char *function, int allowed) {
    if (!inst) return 1;
    if (inst->state & allowed) return 0;
    char expected[256] = "";
    for (int bit = 1; bit <= Fatal; bit <<= 1) {
        if (allowed & bit) {
            if (expected[0]) strncat(expected, " or ", sizeof(expected) - strlen(expected) - 1);
            strncat(expected, state_name((ModelState)bit), sizeof(expected) - strlen(expected) - 1);
        }
    }
    log_message(inst, fmi2Error, "logStatusError", "%s: expected state %s but was %s", function, expected,
                state_name(inst->state));
    return 1;
}

#define ENTER(function, allowed)                                                  \
    Instance *inst = (Instance *)c;                                               \
    if (bad_state(inst, function, allowed)) return fmi2Error

static void *alloc_mem(const Instance *inst, size_t n) {
    if (inst->cb.allocateMemory) return inst->cb.allocateMemory(1, n);
    return calloc(1, n);
}

static void free_mem(const Instance *inst, void *p) {
    if (!p) return;
    if (inst->cb.freeMemory) inst->cb.freeMemory(p);
    else free(p);
}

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
    probe.cb = *functions;
    probe.name = (char *)(instanceName ? instanceName : "?");
    probe.logging_on = loggingOn;
    if (!fmuGUID || strcmp(fmuGUID, MODEL_GUID) != 0) {
        log_message(&probe, fmi2Error, "logStatusError", "fmi2Instantiate: GUID %s does not match this binary's %s",
                    fmuGUID ? fmuGUID : "(null)", MODEL_GUID);
        return NULL;
    }
    Instance *inst = (Instance *)alloc_mem(&probe, sizeof(Instance));
    if (!inst) return NULL;
    *inst = probe;
    size_t len = strlen(probe.name) + 1;
    inst->name = (char *)alloc_mem(&probe, len);
    inst->data = (ModelData *)alloc_mem(&probe, model_data_size());
    if (!inst->name || !inst->data) {
        free_mem(&probe, inst->name);
        free_mem(&probe, inst->data);
        free_mem(&probe, inst);
        return NULL;
    }
    memcpy(inst->name, probe.name, len);
    inst->type = fmuType;
    inst->state = Instantiated;
    model_set_start_values(inst->data);
    return inst;
}

void fmi2FreeInstance(fmi2Component c) {
    Instance *inst = (Instance *)c;
    if (!inst) return;
    Instance copy = *inst;
    free_mem(&copy, inst->data);
    free_mem(&copy, inst->name);
    free_mem(&copy, inst);
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
    ENTER("fmi2SetupExperiment", Instantiated);
    (void)toleranceDefined;
    (void)tolerance;
    (void)stopTimeDefined;
    (void)stopTime;
    if (!isfinite(startTime)) return fail(inst, "fmi2SetupExperiment: startTime = %g is not finite", startTime);
    inst->time = startTime;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
    ENTER("fmi2EnterInitializationMode", Instantiated);
    inst->state = InitializationMode;
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    ENTER("fmi2ExitInitializationMode", InitializationMode);
    char msg[256];
    if (model_validate(inst->data, msg, sizeof(msg))) return fail(inst, "fmi2ExitInitializationMode: %s", msg);
    inst->state = inst->type == fmi2CoSimulation ? StepComplete : EventMode;
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component c) {
    ENTER("fmi2Terminate", RUNNING);
    inst->state = Terminated;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c) {
    ENTER("fmi2Reset", ALIVE);
    inst->state = Instantiated;
    inst->time = 0.0;
    model_set_start_values(inst->data);
    return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[]) {
    ENTER("fmi2GetReal", READABLE);
    for (size_t i = 0; i < nvr; i++) {
        if (model_get_real(inst->data, vr[i], &value[i]))
            return fail(inst, "fmi2GetReal: unknown value reference %u", vr[i]);
    }
    return fmi2OK;
}

static int settable(VariableKind kind, ModelState state) {
    switch (kind) {
    case VAR_INPUT: return (state & (Instantiated | InitializationMode | RUNNING)) != 0;
    case VAR_PARAMETER: return (state & (Instantiated | InitializationMode | StepComplete | EventMode)) != 0;
    case VAR_STATE: return (state & (Instantiated | InitializationMode)) != 0;
    default: return 0;
    }
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[]) {
    ENTER("fmi2SetReal", Instantiated | InitializationMode | RUNNING);
    int running = (inst->state & RUNNING) != 0;
    for (size_t i = 0; i < nvr; i++) {
        VariableKind kind = model_variable_kind(vr[i]);
        if (kind == VAR_UNKNOWN) return fail(inst, "fmi2SetReal: unknown value reference %u", vr[i]);
        if (!settable(kind, inst->state))
            return fail(inst, "fmi2SetReal: value reference %u cannot be set in state %s", vr[i],
                        state_name(inst->state));
        double old = 0.0;
        model_get_real(inst->data, vr[i], &old);
        model_set_real(inst->data, vr[i], value[i]);
        char msg[256];
        /* Before initialization a bad value may still be corrected; once running it is refused
         * at once, and the previous value is kept. */
        if (running && model_validate(inst->data, msg, sizeof(msg))) {
            model_set_real(inst->data, vr[i], old);
            return fail(inst, "fmi2SetReal at t = %g: %s", inst->time, msg);
        }
    }
    return fmi2OK;
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[]) {
    ENTER("fmi2GetInteger", READABLE);
    (void)value;
    if (nvr > 0) return fail(inst, "fmi2GetInteger: unknown value reference %u (the model has no Integer variables)", vr[0]);
    return fmi2OK;
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[]) {
    ENTER("fmi2GetBoolean", READABLE);
    (void)value;
    if (nvr > 0) return fail(inst, "fmi2GetBoolean: unknown value reference %u (the model has no Boolean variables)", vr[0]);
    return fmi2OK;
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2String value[]) {
    ENTER("fmi2GetString", READABLE);
    (void)value;
    if (nvr > 0) return fail(inst, "fmi2GetString: unknown value reference %u (the model has no String variables)", vr[0]);
    return fmi2OK;
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer value[]) {
    ENTER("fmi2SetInteger", Instantiated | InitializationMode | RUNNING);
    (void)value;
    if (nvr > 0) return fail(inst, "fmi2SetInteger: unknown value reference %u (the model has no Integer variables)", vr[0]);
    return fmi2OK;
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Boolean value[]) {
    ENTER("fmi2SetBoolean", Instantiated | InitializationMode | RUNNING);
    (void)value;
    if (nvr > 0) return fail(inst, "fmi2SetBoolean: unknown value reference %u (the model has no Boolean variables)", vr[0]);
    return fmi2OK;
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[]) {
    ENTER("fmi2SetString", Instantiated | InitializationMode | RUNNING);
    (void)value;
    if (nvr > 0) return fail(inst, "fmi2SetString: unknown value reference %u (the model has no String variables)", vr[0]);
    return fmi2OK;
}

/* FMU state: the model data is plain values, so a snapshot is a copy. */
static size_t snapshot_size(void) { return sizeof(Snapshot) + model_data_size(); }

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *FMUstate) {
    ENTER("fmi2GetFMUstate", ALIVE);
    Snapshot *s = (Snapshot *)*FMUstate;
    if (!s) s = (Snapshot *)alloc_mem(inst, snapshot_size());
    if (!s) return fail(inst, "fmi2GetFMUstate: out of memory");
    s->state = inst->state;
    s->time = inst->time;
    memcpy(s + 1, inst->data, model_data_size());
    *FMUstate = s;
    return fmi2OK;
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate FMUstate) {
    ENTER("fmi2SetFMUstate", ALIVE);
    const Snapshot *s = (const Snapshot *)FMUstate;
    if (!s) return fail(inst, "fmi2SetFMUstate: FMUstate is NULL");
    inst->state = s->state;
    inst->time = s->time;
    memcpy(inst->data, s + 1, model_data_size());
    return fmi2OK;
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *FMUstate) {
    ENTER("fmi2FreeFMUstate", ANY_STATE);
    if (FMUstate && *FMUstate) {
        free_mem(inst, *FMUstate);
        *FMUstate = NULL;
    }
    return fmi2OK;
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate FMUstate, size_t *size) {
    ENTER("fmi2SerializedFMUstateSize", ALIVE);
    (void)FMUstate;
    *size = snapshot_size();
    return fmi2OK;
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate FMUstate, fmi2Byte serializedState[], size_t size) {
    ENTER("fmi2SerializeFMUstate", ALIVE);
    if (!FMUstate || size != snapshot_size())
        return fail(inst, "fmi2SerializeFMUstate: expected a buffer of %u bytes but got %u", (unsigned)snapshot_size(),
                    (unsigned)size);
    memcpy(serializedState, FMUstate, size);
    return fmi2OK;
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[], size_t size,
                                   fmi2FMUstate *FMUstate) {
    ENTER("fmi2DeSerializeFMUstate", ALIVE);
    if (size != snapshot_size())
        return fail(inst, "fmi2DeSerializeFMUstate: expected %u bytes but got %u", (unsigned)snapshot_size(),
                    (unsigned)size);
    void *s = alloc_mem(inst, size);
    if (!s) return fail(inst, "fmi2DeSerializeFMUstate: out of memory");
    memcpy(s, serializedState, size);
    *FMUstate = s;
    return fmi2OK;
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown_ref[], size_t nUnknown,
                                        const fmi2ValueReference vKnown_ref[], size_t nKnown,
                                        const fmi2Real dvKnown[], fmi2Real dvUnknown[]) {
    ENTER("fmi2GetDirectionalDerivative", ALIVE);
    (void)vUnknown_ref; (void)nUnknown; (void)vKnown_ref; (void)nKnown; (void)dvKnown; (void)dvUnknown;
    return fail(inst, "fmi2GetDirectionalDerivative: not provided (providesDirectionalDerivative is false)");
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

static fmi2Status check_nx(Instance *inst, const char *function, size_t nx) {
    if (nx != model_n_states())
        return fail(inst, "%s: expected %u continuous states but got %u", function, (unsigned)model_n_states(),
                    (unsigned)nx);
    return fmi2OK;
}

fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t nx) {
    ENTER("fmi2SetContinuousStates", ContinuousTimeMode);
    if (check_nx(inst, "fmi2SetContinuousStates", nx) != fmi2OK) return fmi2Error;
    model_set_states(inst->data, x);
    return fmi2OK;
}

fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real derivatives[], size_t nx) {
    ENTER("fmi2GetDerivatives", READABLE);
    if (check_nx(inst, "fmi2GetDerivatives", nx) != fmi2OK) return fmi2Error;
    model_get_derivatives(inst->data, derivatives);
    return fmi2OK;
}

fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real eventIndicators[], size_t ni) {
    ENTER("fmi2GetEventIndicators", READABLE);
    (void)eventIndicators;
    if (ni != 0) return fail(inst, "fmi2GetEventIndicators: expected 0 event indicators but got %u", (unsigned)ni);
    return fmi2OK;
}

fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t nx) {
    ENTER("fmi2GetContinuousStates", READABLE);
    if (check_nx(inst, "fmi2GetContinuousStates", nx) != fmi2OK) return fmi2Error;
    model_get_states(inst->data, x);
    return fmi2OK;
}

fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real x_nominal[], size_t nx) {
    ENTER("fmi2GetNominalsOfContinuousStates", ALIVE);
    if (check_nx(inst, "fmi2GetNominalsOfContinuousStates", nx) != fmi2OK) return fmi2Error;
    for (size_t i = 0; i < nx; i++) x_nominal[i] = 1.0;
    return fmi2OK;
}

/* ---------------------------------------------------------------- Co-Simulation */

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[]) {
    ENTER("fmi2SetRealInputDerivatives", Instantiated | InitializationMode | StepComplete);
    (void)vr; (void)order; (void)value;
    if (nvr > 0) return fail(inst, "fmi2SetRealInputDerivatives: not supported (canInterpolateInputs is false)");
    return fmi2OK;
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Integer order[], fmi2Real value[]) {
    ENTER("fmi2GetRealOutputDerivatives", StepComplete | Terminated | Error);
    (void)vr; (void)order; (void)value;
    if (nvr > 0) return fail(inst, "fmi2GetRealOutputDerivatives: not supported (maxOutputDerivativeOrder is 0)");
    return fmi2OK;
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint, fmi2Real communicationStepSize,
                      fmi2Boolean noSetFMUStatePriorToCurrentPoint) {
    ENTER("fmi2DoStep", StepComplete);
    (void)noSetFMUStatePriorToCurrentPoint;
    if (!(communicationStepSize > 0.0) || !isfinite(communicationStepSize))
        return fail(inst, "fmi2DoStep: communicationStepSize = %g is invalid: expected a finite value > 0",
                    communicationStepSize);
    double tol = 1e-9 * (1.0 + fabs(inst->time));
    if (fabs(currentCommunicationPoint - inst->time) > tol)
        return fail(inst, "fmi2DoStep: currentCommunicationPoint = %.17g but the FMU is at t = %.17g",
                    currentCommunicationPoint, inst->time);
    char msg[256];
    if (model_validate(inst->data, msg, sizeof(msg)))
        return fail(inst, "fmi2DoStep at t = %g: %s", currentCommunicationPoint, msg);
    model_step(inst->data, communicationStepSize);
    /* Time follows the master's communication points, so it cannot drift from them. */
    inst->time = currentCommunicationPoint + communicationStepSize;
    return fmi2OK;
}

fmi2Status fmi2CancelStep(fmi2Component c) {
    ENTER("fmi2CancelStep", StepComplete);
    return fail(inst, "fmi2CancelStep: not supported (doStep never returns fmi2Pending)");
}

static fmi2Status status_query(fmi2Component c, const char *function) {
    ENTER(function, StepComplete | Terminated | Error);
    return fail(inst, "%s: no asynchronous status is provided", function);
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value) {
    (void)s; (void)value;
    return status_query(c, "fmi2GetStatus");
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *value) {
    Instance *inst = (Instance *)c;
    if (s == fmi2LastSuccessfulTime && inst && !bad_state(inst, "fmi2GetRealStatus", StepComplete | Terminated | Error)) {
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
