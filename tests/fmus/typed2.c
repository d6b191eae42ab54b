/*
 * Typed2: an FMI 2.0 Co-Simulation test FMU with an input and an output of every FMI 2.0 type, and
 * behaviours an importer must handle: a stop request, a Fatal status, a log of every call.
 *
 *   r_out = 2 r_in + r_par, i_out = i_in + 1, b_out = not b_in, s_out = s_in, e_out = e_in
 *   count = number of steps taken
 *   stop_time: the step that reaches it returns Discard with fmi2Terminated set
 *   fatal_time: a step that starts at or after it returns fmi2Fatal
 *   hang_time: a step that starts at or after it never returns (spins in C, where Python cannot interrupt)
 *   call_log: a file that gets the name of every call; a call after the Fatal one is marked
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"

#define GUID "{typed2-slfm-test-0001}"

enum {
    VR_R_IN = 1, VR_R_OUT, VR_R_PAR, VR_R_FIXED, VR_STOP, VR_FATAL, VR_HANG, /* Real */
    VR_I_IN = 1, VR_I_OUT, VR_COUNT, VR_E_IN, VR_E_OUT,              /* Integer and Enumeration */
    VR_B_IN = 1, VR_B_OUT,                                           /* Boolean */
    VR_S_IN = 1, VR_S_OUT, VR_LOG                                    /* String */
};

typedef struct {
    char name[64];
    const fmi2CallbackFunctions *cb;
    double time, r_in, r_par, r_fixed, stop_time, fatal_time, hang_time, last_time;
    int i_in, count, e_in, b_in, fatal, terminated;
    char s_in[256], s_out[256], call_log[512];
} Instance;

static void record(Instance *c, const char *call) {
    if (!c || !c->call_log[0]) return;
    FILE *f = fopen(c->call_log, "a");
    if (!f) return;
    fprintf(f, "%s%s\n", call, c->fatal ? " AFTER FATAL" : "");
    fclose(f);
}

static void defaults(Instance *c) {
    c->time = 0.0; c->r_in = 0.0; c->r_par = 0.5; c->r_fixed = 1.0; c->stop_time = 1e300; c->fatal_time = 1e300; c->hang_time = 1e300;
    c->last_time = 0.0; c->i_in = 0; c->count = 0; c->e_in = 1; c->b_in = 0; c->fatal = 0; c->terminated = 0;
    strcpy(c->s_in, "hello");
    strcpy(c->s_out, "hello");
}

#define ENTER(call)                 \
    Instance *c = (Instance *)comp; \
    record(c, call)

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component comp, fmi2Boolean on, size_t n, const fmi2String categories[]) {
    ENTER("fmi2SetDebugLogging");
    return fmi2OK;
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String guid, fmi2String location,
                              const fmi2CallbackFunctions *functions, fmi2Boolean visible, fmi2Boolean loggingOn) {
    if (fmuType != fmi2CoSimulation || !guid || strcmp(guid, GUID) != 0) return NULL;
    Instance *c = (Instance *)calloc(1, sizeof(Instance));
    if (!c) return NULL;
    snprintf(c->name, sizeof(c->name), "%s", instanceName ? instanceName : "?");
    c->cb = functions;
    defaults(c);
    return c;
}

void fmi2FreeInstance(fmi2Component comp) {
    ENTER("fmi2FreeInstance");
    free(c);
}

fmi2Status fmi2SetupExperiment(fmi2Component comp, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
    ENTER("fmi2SetupExperiment");
    c->time = c->last_time = startTime;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component comp) { ENTER("fmi2EnterInitializationMode"); return fmi2OK; }

fmi2Status fmi2ExitInitializationMode(fmi2Component comp) {
    ENTER("fmi2ExitInitializationMode");
    strcpy(c->s_out, c->s_in);
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component comp) { ENTER("fmi2Terminate"); return fmi2OK; }

fmi2Status fmi2Reset(fmi2Component comp) {
    ENTER("fmi2Reset");
    char log[512];
    strcpy(log, c->call_log);
    defaults(c);
    strcpy(c->call_log, log);
    return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[]) {
    ENTER("fmi2GetReal");
    for (size_t i = 0; i < nvr; i++) {
        switch (vr[i]) {
            case VR_R_IN: value[i] = c->r_in; break;
            case VR_R_OUT: value[i] = 2.0 * c->r_in + c->r_par; break;
            case VR_R_PAR: value[i] = c->r_par; break;
            case VR_R_FIXED: value[i] = c->r_fixed; break;
            case VR_STOP: value[i] = c->stop_time; break;
            case VR_FATAL: value[i] = c->fatal_time; break;
            case VR_HANG: value[i] = c->hang_time; break;
            default: return fmi2Error;
        }
    }
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[]) {
    ENTER("fmi2SetReal");
    for (size_t i = 0; i < nvr; i++) {
        switch (vr[i]) {
            case VR_R_IN: c->r_in = value[i]; break;
            case VR_R_PAR: c->r_par = value[i]; break;
            case VR_R_FIXED: c->r_fixed = value[i]; break;
            case VR_STOP: c->stop_time = value[i]; break;
            case VR_FATAL: c->fatal_time = value[i]; break;
            case VR_HANG: c->hang_time = value[i]; break;
            default: return fmi2Error;
        }
    }
    return fmi2OK;
}

fmi2Status fmi2GetInteger(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[]) {
    ENTER("fmi2GetInteger");
    for (size_t i = 0; i < nvr; i++) {
        switch (vr[i]) {
            case VR_I_IN: value[i] = c->i_in; break;
            case VR_I_OUT: value[i] = c->i_in + 1; break;
            case VR_COUNT: value[i] = c->count; break;
            case VR_E_IN: case VR_E_OUT: value[i] = c->e_in; break;
            default: return fmi2Error;
        }
    }
    return fmi2OK;
}

fmi2Status fmi2SetInteger(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer value[]) {
    ENTER("fmi2SetInteger");
    for (size_t i = 0; i < nvr; i++) {
        if (vr[i] == VR_I_IN) c->i_in = value[i];
        else if (vr[i] == VR_E_IN) c->e_in = value[i];
        else return fmi2Error;
    }
    return fmi2OK;
}

fmi2Status fmi2GetBoolean(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[]) {
    ENTER("fmi2GetBoolean");
    for (size_t i = 0; i < nvr; i++) {
        if (vr[i] == VR_B_IN) value[i] = c->b_in;
        else if (vr[i] == VR_B_OUT) value[i] = !c->b_in;
        else return fmi2Error;
    }
    return fmi2OK;
}

fmi2Status fmi2SetBoolean(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, const fmi2Boolean value[]) {
    ENTER("fmi2SetBoolean");
    for (size_t i = 0; i < nvr; i++) {
        if (vr[i] == VR_B_IN) c->b_in = value[i] != 0;
        else return fmi2Error;
    }
    return fmi2OK;
}

fmi2Status fmi2GetString(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, fmi2String value[]) {
    ENTER("fmi2GetString");
    for (size_t i = 0; i < nvr; i++) {
        if (vr[i] == VR_S_IN) value[i] = c->s_in;
        else if (vr[i] == VR_S_OUT) value[i] = c->s_out;
        else if (vr[i] == VR_LOG) value[i] = c->call_log;
        else return fmi2Error;
    }
    return fmi2OK;
}

fmi2Status fmi2SetString(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[]) {
    ENTER("fmi2SetString");
    for (size_t i = 0; i < nvr; i++) {
        if (!value[i]) return fmi2Error;
        if (vr[i] == VR_S_IN) snprintf(c->s_in, sizeof(c->s_in), "%s", value[i]);
        else if (vr[i] == VR_LOG) snprintf(c->call_log, sizeof(c->call_log), "%s", value[i]);
        else return fmi2Error;
    }
    return fmi2OK;
}

fmi2Status fmi2DoStep(fmi2Component comp, fmi2Real t, fmi2Real h, fmi2Boolean noSetFMUStatePriorToCurrentPoint) {
    ENTER("fmi2DoStep");
    if (c->fatal) return fmi2Fatal;
    if (t >= c->fatal_time - 1e-12) {
        c->fatal = 1;
        if (c->cb && c->cb->logger)
            c->cb->logger(c->cb->componentEnvironment, c->name, fmi2Fatal, "logStatusFatal", "Typed2: fatal_time reached");
        return fmi2Fatal;
    }
    if (t >= c->hang_time - 1e-12) {
        volatile int spin = 1;
        while (spin) {
        }
    }
    c->time = c->last_time = t + h;
    c->count += 1;
    strcpy(c->s_out, c->s_in);
    if (c->time >= c->stop_time - 1e-12) {
        c->terminated = 1;
        return fmi2Discard;
    }
    return fmi2OK;
}

fmi2Status fmi2GetBooleanStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Boolean *value) {
    ENTER("fmi2GetBooleanStatus");
    if (s != fmi2Terminated) return fmi2Discard;
    *value = c->terminated;
    return fmi2OK;
}

fmi2Status fmi2GetRealStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Real *value) {
    ENTER("fmi2GetRealStatus");
    if (s != fmi2LastSuccessfulTime) return fmi2Discard;
    *value = c->last_time;
    return fmi2OK;
}

/* What this model does not do: refused with an error, after recording the call. */
#define REFUSE(call) { ENTER(call); (void)c; return fmi2Error; }

fmi2Status fmi2GetFMUstate(fmi2Component comp, fmi2FMUstate *state) REFUSE("fmi2GetFMUstate")
fmi2Status fmi2SetFMUstate(fmi2Component comp, fmi2FMUstate state) REFUSE("fmi2SetFMUstate")
fmi2Status fmi2FreeFMUstate(fmi2Component comp, fmi2FMUstate *state) REFUSE("fmi2FreeFMUstate")
fmi2Status fmi2SerializedFMUstateSize(fmi2Component comp, fmi2FMUstate state, size_t *size)
    REFUSE("fmi2SerializedFMUstateSize")
fmi2Status fmi2SerializeFMUstate(fmi2Component comp, fmi2FMUstate state, fmi2Byte bytes[], size_t size)
    REFUSE("fmi2SerializeFMUstate")
fmi2Status fmi2DeSerializeFMUstate(fmi2Component comp, const fmi2Byte bytes[], size_t size, fmi2FMUstate *state)
    REFUSE("fmi2DeSerializeFMUstate")
fmi2Status fmi2GetDirectionalDerivative(fmi2Component comp, const fmi2ValueReference vUnknown_ref[], size_t nUnknown,
                                        const fmi2ValueReference vKnown_ref[], size_t nKnown, const fmi2Real dvKnown[],
                                        fmi2Real dvUnknown[]) REFUSE("fmi2GetDirectionalDerivative")
fmi2Status fmi2SetRealInputDerivatives(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[])
    REFUSE("fmi2SetRealInputDerivatives")
fmi2Status fmi2GetRealOutputDerivatives(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Integer order[], fmi2Real value[])
    REFUSE("fmi2GetRealOutputDerivatives")
fmi2Status fmi2CancelStep(fmi2Component comp) REFUSE("fmi2CancelStep")
fmi2Status fmi2GetStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Status *value) REFUSE("fmi2GetStatus")
fmi2Status fmi2GetIntegerStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Integer *value)
    REFUSE("fmi2GetIntegerStatus")
fmi2Status fmi2GetStringStatus(fmi2Component comp, const fmi2StatusKind s, fmi2String *value)
    REFUSE("fmi2GetStringStatus")
