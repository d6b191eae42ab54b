/*
 * Lag2: an FMI 2.0 Co-Simulation test FMU as other exporters write them: no output dependencies
 * declared, variable names with dots (Modelica's), and a Discard whose status query fails.
 *
 *   do_step:  x += h (u - Spring_Joint.k x)         y = x (valid after the step: no feedthrough in fact)
 *   aux.y = 2 aux.u + x                              (depends on aux.u at once)
 *   discard_time: a step that starts at or after it returns Discard, and fmi2GetBooleanStatus then
 *   returns Discard without touching its flag (the FMU asks for no stop)
 */
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"

#define GUID "{lag2-slfm-test-0001}"

enum { VR_U = 1, VR_AUX_U, VR_Y, VR_AUX_Y, VR_K, VR_X0, VR_DISCARD };

typedef struct {
    double time, u, aux_u, x, k, x0, discard_time;
} Instance;

static void defaults(Instance *c) {
    c->time = 0.0; c->u = 0.0; c->aux_u = 0.0; c->k = 1.0; c->x0 = 0.0; c->x = 0.0; c->discard_time = 1e300;
}

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component comp, fmi2Boolean on, size_t n, const fmi2String categories[]) {
    return fmi2OK;
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String guid, fmi2String location,
                              const fmi2CallbackFunctions *functions, fmi2Boolean visible, fmi2Boolean loggingOn) {
    if (fmuType != fmi2CoSimulation || !guid || strcmp(guid, GUID) != 0) return NULL;
    Instance *c = (Instance *)calloc(1, sizeof(Instance));
    if (c) defaults(c);
    return c;
}

void fmi2FreeInstance(fmi2Component comp) { free(comp); }

fmi2Status fmi2SetupExperiment(fmi2Component comp, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
    ((Instance *)comp)->time = startTime;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component comp) { return fmi2OK; }

fmi2Status fmi2ExitInitializationMode(fmi2Component comp) {
    Instance *c = (Instance *)comp;
    c->x = c->x0;
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component comp) { return fmi2OK; }

fmi2Status fmi2Reset(fmi2Component comp) {
    defaults((Instance *)comp);
    return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[]) {
    Instance *c = (Instance *)comp;
    for (size_t i = 0; i < nvr; i++) {
        switch (vr[i]) {
            case VR_U: value[i] = c->u; break;
            case VR_AUX_U: value[i] = c->aux_u; break;
            case VR_Y: value[i] = c->x; break;
            case VR_AUX_Y: value[i] = 2.0 * c->aux_u + c->x; break;
            case VR_K: value[i] = c->k; break;
            case VR_X0: value[i] = c->x0; break;
            case VR_DISCARD: value[i] = c->discard_time; break;
            default: return fmi2Error;
        }
    }
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[]) {
    Instance *c = (Instance *)comp;
    for (size_t i = 0; i < nvr; i++) {
        switch (vr[i]) {
            case VR_U: c->u = value[i]; break;
            case VR_AUX_U: c->aux_u = value[i]; break;
            case VR_K: c->k = value[i]; break;
            case VR_X0: c->x0 = value[i]; break;
            case VR_DISCARD: c->discard_time = value[i]; break;
            default: return fmi2Error;
        }
    }
    return fmi2OK;
}

fmi2Status fmi2DoStep(fmi2Component comp, fmi2Real t, fmi2Real h, fmi2Boolean noSetFMUStatePriorToCurrentPoint) {
    Instance *c = (Instance *)comp;
    if (t >= c->discard_time) return fmi2Discard;
    c->x += h * (c->u - c->k * c->x);
    c->time = t + h;
    return fmi2OK;
}

fmi2Status fmi2GetBooleanStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Boolean *value) {
    return fmi2Discard;
}

fmi2Status fmi2GetRealStatus(fmi2Component comp, const fmi2StatusKind s, fmi2Real *value) {
    if (s != fmi2LastSuccessfulTime) return fmi2Discard;
    *value = ((Instance *)comp)->time;
    return fmi2OK;
}

/* The rest of the interface: nothing of it is offered (the model description says so). */
fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Integer v[]) {
    return n ? fmi2Error : fmi2OK;
}
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2Boolean v[]) {
    return n ? fmi2Error : fmi2OK;
}
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, fmi2String v[]) {
    return n ? fmi2Error : fmi2OK;
}
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Integer v[]) {
    return n ? fmi2Error : fmi2OK;
}
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2Boolean v[]) {
    return n ? fmi2Error : fmi2OK;
}
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t n, const fmi2String v[]) {
    return n ? fmi2Error : fmi2OK;
}
fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *s) { return fmi2Error; }
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate s) { return fmi2Error; }
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *s) { return fmi2Error; }
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t *n) { return fmi2Error; }
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte b[], size_t n) { return fmi2Error; }
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte b[], size_t n, fmi2FMUstate *s) {
    return fmi2Error;
}
fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference u[], size_t nu,
                                        const fmi2ValueReference z[], size_t nz, const fmi2Real dv[], fmi2Real dz[]) {
    return fmi2Error;
}
fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                       const fmi2Integer order[], const fmi2Real v[]) {
    return fmi2Error;
}
fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                        const fmi2Integer order[], fmi2Real v[]) {
    return fmi2Error;
}
fmi2Status fmi2CancelStep(fmi2Component c) { return fmi2Error; }
fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *v) { return fmi2Discard; }
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *v) { return fmi2Discard; }
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *v) { return fmi2Discard; }
