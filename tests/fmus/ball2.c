/*
 * Ball2: an FMI 2.0 Model Exchange test FMU, a ball bouncing on the floor (state events).
 *
 *   h' = v, v' = -g; when h falls through 0: v := -e v (the ball rests once v < v_min)
 *   outputs h, v and the number of bounces; parameters g, e, v_min; starts h0 = 1, v0 = 0
 */
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"

#define GUID "{ball2-slfm-test-0001}"

enum { VR_H = 1, VR_DER_H, VR_V, VR_DER_V, VR_G, VR_E, VR_VMIN, VR_BOUNCES = 1 };

typedef struct {
    double time, h, v, g, e, v_min;
    int bounces, resting;
} Instance;

#define ENTER Instance *c = (Instance *)comp

static void defaults(Instance *c) {
    c->time = 0.0; c->h = 1.0; c->v = 0.0; c->g = 9.81; c->e = 0.7; c->v_min = 0.1; c->bounces = 0; c->resting = 0;
}

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }
fmi2Status fmi2SetDebugLogging(fmi2Component comp, fmi2Boolean on, size_t n, const fmi2String cats[]) { return fmi2OK; }

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String guid, fmi2String location,
                              const fmi2CallbackFunctions *functions, fmi2Boolean visible, fmi2Boolean loggingOn) {
    if (fmuType != fmi2ModelExchange || !guid || strcmp(guid, GUID) != 0) return NULL;
    Instance *c = (Instance *)calloc(1, sizeof(Instance));
    if (c) defaults(c);
    return c;
}

void fmi2FreeInstance(fmi2Component comp) { free(comp); }

fmi2Status fmi2SetupExperiment(fmi2Component comp, fmi2Boolean tolDefined, fmi2Real tol, fmi2Real startTime,
                               fmi2Boolean stopDefined, fmi2Real stopTime) {
    ENTER;
    c->time = startTime;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component comp) { return fmi2OK; }
fmi2Status fmi2ExitInitializationMode(fmi2Component comp) { return fmi2OK; }
fmi2Status fmi2Terminate(fmi2Component comp) { return fmi2OK; }

fmi2Status fmi2Reset(fmi2Component comp) {
    ENTER;
    defaults(c);
    return fmi2OK;
}

static double der_v(const Instance *c) { return c->resting ? 0.0 : -c->g; }

fmi2Status fmi2GetReal(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[]) {
    ENTER;
    for (size_t i = 0; i < nvr; i++) {
        switch (vr[i]) {
            case VR_H: value[i] = c->h; break;
            case VR_DER_H: value[i] = c->v; break;
            case VR_V: value[i] = c->v; break;
            case VR_DER_V: value[i] = der_v(c); break;
            case VR_G: value[i] = c->g; break;
            case VR_E: value[i] = c->e; break;
            case VR_VMIN: value[i] = c->v_min; break;
            default: return fmi2Error;
        }
    }
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[]) {
    ENTER;
    for (size_t i = 0; i < nvr; i++) {
        switch (vr[i]) {
            case VR_H: c->h = value[i]; break;
            case VR_V: c->v = value[i]; break;
            case VR_G: c->g = value[i]; break;
            case VR_E: c->e = value[i]; break;
            case VR_VMIN: c->v_min = value[i]; break;
            default: return fmi2Error;
        }
    }
    return fmi2OK;
}

fmi2Status fmi2GetInteger(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[]) {
    ENTER;
    for (size_t i = 0; i < nvr; i++) {
        if (vr[i] != VR_BOUNCES) return fmi2Error;
        value[i] = c->bounces;
    }
    return fmi2OK;
}

fmi2Status fmi2SetInteger(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer value[]) {
    return nvr ? fmi2Error : fmi2OK;
}
fmi2Status fmi2GetBoolean(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[]) {
    return nvr ? fmi2Error : fmi2OK;
}
fmi2Status fmi2SetBoolean(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, const fmi2Boolean value[]) {
    return nvr ? fmi2Error : fmi2OK;
}
fmi2Status fmi2GetString(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, fmi2String value[]) {
    return nvr ? fmi2Error : fmi2OK;
}
fmi2Status fmi2SetString(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[]) {
    return nvr ? fmi2Error : fmi2OK;
}

fmi2Status fmi2EnterEventMode(fmi2Component comp) { return fmi2OK; }

fmi2Status fmi2NewDiscreteStates(fmi2Component comp, fmi2EventInfo *info) {
    ENTER;
    info->newDiscreteStatesNeeded = fmi2False;
    info->terminateSimulation = fmi2False;
    info->nominalsOfContinuousStatesChanged = fmi2False;
    info->valuesOfContinuousStatesChanged = fmi2False;
    info->nextEventTimeDefined = fmi2False;
    info->nextEventTime = 0.0;
    if (!c->resting && c->h <= 0.0 && c->v < 0.0) {
        c->h = 0.0;
        c->v = -c->e * c->v;
        c->bounces += 1;
        if (c->v < c->v_min) {
            c->v = 0.0;
            c->resting = 1;
        }
        info->valuesOfContinuousStatesChanged = fmi2True;
    }
    return fmi2OK;
}

fmi2Status fmi2EnterContinuousTimeMode(fmi2Component comp) { return fmi2OK; }

fmi2Status fmi2CompletedIntegratorStep(fmi2Component comp, fmi2Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi2Boolean *enterEventMode, fmi2Boolean *terminateSimulation) {
    *enterEventMode = fmi2False;
    *terminateSimulation = fmi2False;
    return fmi2OK;
}

fmi2Status fmi2SetTime(fmi2Component comp, fmi2Real time) {
    ENTER;
    c->time = time;
    return fmi2OK;
}

fmi2Status fmi2SetContinuousStates(fmi2Component comp, const fmi2Real x[], size_t nx) {
    ENTER;
    if (nx != 2) return fmi2Error;
    c->h = x[0];
    c->v = x[1];
    return fmi2OK;
}

fmi2Status fmi2GetDerivatives(fmi2Component comp, fmi2Real dx[], size_t nx) {
    ENTER;
    if (nx != 2) return fmi2Error;
    dx[0] = c->v;
    dx[1] = der_v(c);
    return fmi2OK;
}

fmi2Status fmi2GetEventIndicators(fmi2Component comp, fmi2Real z[], size_t nz) {
    ENTER;
    if (nz != 1) return fmi2Error;
    z[0] = c->resting ? 1.0 : c->h;
    return fmi2OK;
}

fmi2Status fmi2GetContinuousStates(fmi2Component comp, fmi2Real x[], size_t nx) {
    ENTER;
    if (nx != 2) return fmi2Error;
    x[0] = c->h;
    x[1] = c->v;
    return fmi2OK;
}

fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component comp, fmi2Real x_nominal[], size_t nx) {
    for (size_t i = 0; i < nx; i++) x_nominal[i] = 1.0;
    return fmi2OK;
}

fmi2Status fmi2GetFMUstate(fmi2Component comp, fmi2FMUstate *state) { return fmi2Error; }
fmi2Status fmi2SetFMUstate(fmi2Component comp, fmi2FMUstate state) { return fmi2Error; }
fmi2Status fmi2FreeFMUstate(fmi2Component comp, fmi2FMUstate *state) { return fmi2Error; }
fmi2Status fmi2SerializedFMUstateSize(fmi2Component comp, fmi2FMUstate state, size_t *size) { return fmi2Error; }
fmi2Status fmi2SerializeFMUstate(fmi2Component comp, fmi2FMUstate state, fmi2Byte b[], size_t size) { return fmi2Error; }
fmi2Status fmi2DeSerializeFMUstate(fmi2Component comp, const fmi2Byte b[], size_t size, fmi2FMUstate *state) {
    return fmi2Error;
}
fmi2Status fmi2GetDirectionalDerivative(fmi2Component comp, const fmi2ValueReference u[], size_t nu,
                                        const fmi2ValueReference k[], size_t nk, const fmi2Real dk[], fmi2Real du[]) {
    return fmi2Error;
}
