/*
 * Clocked3: an FMI 3.0 Co-Simulation test FMU with event mode and clocks.
 *
 *   sample  (input clock, periodic, interval 0.03 s): held = u, sample_count += 1; every alarm_every-th
 *           sample tick the output clock alarm ticks
 *   trigger (input clock, triggered): trigger_count += 1, trigger_time = the FMU's time
 *   alarm   (output clock): see sample
 *   mode    (discrete input): may only change in Event Mode (a set in Step Mode is an error);
 *           mode_changes counts the changes
 *   event_time: a time event of the FMU's own; the step that reaches it asks for event handling,
 *           events counts the events handled
 *   loop_forever: fmi3UpdateDiscreteStates always asks for another iteration
 *
 * Clocks are set in Event Mode only; fmi3DoStep refuses a communication point that is not where the
 * previous step ended.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi3Functions.h"

#define TOKEN "{clocked3-slfm-test-0001}"
#define INTERVAL 0.03

enum {
    VR_TIME = 0, VR_SAMPLE, VR_TRIGGER, VR_ALARM, VR_U, VR_HELD, VR_SAMPLE_COUNT, VR_TRIGGER_COUNT, VR_MODE,
    VR_MODE_CHANGES, VR_ALARM_EVERY, VR_LOOP_FOREVER, VR_EVENT_TIME, VR_EVENTS, VR_TRIGGER_TIME
};

typedef enum { INSTANTIATED, INITIALIZATION, EVENT, STEP, TERMINATED } State;

typedef struct {
    fmi3LogMessageCallback log;
    fmi3InstanceEnvironment env;
    State state;
    double time, u, held, event_time, trigger_time;
    int sample_active, trigger_active, alarm_pending, event_done, loop_forever;
    fmi3Int32 sample_count, trigger_count, mode, last_mode, mode_changes, alarm_every, events;
} Instance;

static fmi3Status fail(Instance *c, const char *message) {
    if (c->log) c->log(c->env, fmi3Error, "logStatusError", message);
    return fmi3Error;
}

static void defaults(Instance *c) {
    c->state = INSTANTIATED;
    c->time = c->u = c->held = c->trigger_time = 0.0;
    c->event_time = 1e300;
    c->sample_active = c->trigger_active = c->alarm_pending = c->event_done = c->loop_forever = 0;
    c->sample_count = c->trigger_count = c->mode = c->last_mode = c->mode_changes = c->events = 0;
    c->alarm_every = 4;
}

const char *fmi3GetVersion(void) { return fmi3Version; }

fmi3Status fmi3SetDebugLogging(fmi3Instance instance, fmi3Boolean loggingOn, size_t nCategories,
                               const fmi3String categories[]) {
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
    if (!eventModeUsed) {  /* its clocks need Event Mode */
        if (logMessage) logMessage(instanceEnvironment, fmi3Error, "logStatusError", "Clocked3 needs eventModeUsed");
        return NULL;
    }
    Instance *c = (Instance *)calloc(1, sizeof(Instance));
    if (!c) return NULL;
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

void fmi3FreeInstance(fmi3Instance instance) { free(instance); }

fmi3Status fmi3EnterInitializationMode(fmi3Instance instance, fmi3Boolean toleranceDefined, fmi3Float64 tolerance,
                                       fmi3Float64 startTime, fmi3Boolean stopTimeDefined, fmi3Float64 stopTime) {
    Instance *c = (Instance *)instance;
    c->time = startTime;
    c->state = INITIALIZATION;
    return fmi3OK;
}

fmi3Status fmi3ExitInitializationMode(fmi3Instance instance) {
    Instance *c = (Instance *)instance;
    c->state = EVENT;
    c->last_mode = c->mode;
    return fmi3OK;
}

fmi3Status fmi3EnterEventMode(fmi3Instance instance) {
    Instance *c = (Instance *)instance;
    if (c->state != STEP) return fail(c, "fmi3EnterEventMode outside Step Mode");
    c->state = EVENT;
    return fmi3OK;
}

fmi3Status fmi3EnterStepMode(fmi3Instance instance) {
    Instance *c = (Instance *)instance;
    if (c->state != EVENT) return fail(c, "fmi3EnterStepMode outside Event Mode");
    c->state = STEP;
    return fmi3OK;
}

fmi3Status fmi3Terminate(fmi3Instance instance) {
    ((Instance *)instance)->state = TERMINATED;
    return fmi3OK;
}

fmi3Status fmi3Reset(fmi3Instance instance) {
    defaults((Instance *)instance);
    return fmi3OK;
}

fmi3Status fmi3UpdateDiscreteStates(fmi3Instance instance, fmi3Boolean *discreteStatesNeedUpdate,
                                    fmi3Boolean *terminateSimulation, fmi3Boolean *nominalsOfContinuousStatesChanged,
                                    fmi3Boolean *valuesOfContinuousStatesChanged, fmi3Boolean *nextEventTimeDefined,
                                    fmi3Float64 *nextEventTime) {
    Instance *c = (Instance *)instance;
    if (c->state != EVENT) return fail(c, "fmi3UpdateDiscreteStates outside Event Mode");
    if (c->sample_active) {
        c->sample_count++;
        c->held = c->u;
        if (c->alarm_every > 0 && c->sample_count % c->alarm_every == 0) c->alarm_pending = 1;
    }
    if (c->trigger_active) {
        c->trigger_count++;
        c->trigger_time = c->time;
    }
    if (c->mode != c->last_mode) {
        c->mode_changes++;
        c->last_mode = c->mode;
    }
    if (!c->event_done && c->time >= c->event_time) {
        c->events++;
        c->event_done = 1;
    }
    c->sample_active = c->trigger_active = 0;
    *discreteStatesNeedUpdate = c->loop_forever ? fmi3True : fmi3False;
    *terminateSimulation = fmi3False;
    *nominalsOfContinuousStatesChanged = fmi3False;
    *valuesOfContinuousStatesChanged = fmi3False;
    *nextEventTimeDefined = (!c->event_done && c->event_time < 1e300) ? fmi3True : fmi3False;
    *nextEventTime = c->event_time;
    return fmi3OK;
}

fmi3Status fmi3DoStep(fmi3Instance instance, fmi3Float64 currentCommunicationPoint,
                      fmi3Float64 communicationStepSize, fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                      fmi3Boolean *eventHandlingNeeded, fmi3Boolean *terminateSimulation, fmi3Boolean *earlyReturn,
                      fmi3Float64 *lastSuccessfulTime) {
    Instance *c = (Instance *)instance;
    *eventHandlingNeeded = fmi3False;
    *terminateSimulation = fmi3False;
    *earlyReturn = fmi3False;
    *lastSuccessfulTime = currentCommunicationPoint;
    if (c->state != STEP) return fail(c, "fmi3DoStep outside Step Mode");
    double gap = currentCommunicationPoint - c->time;
    if (gap > 1e-9 || gap < -1e-9) return fail(c, "fmi3DoStep from another time than the last step's end");
    c->time = currentCommunicationPoint + communicationStepSize;
    *lastSuccessfulTime = c->time;
    if (!c->event_done && c->time >= c->event_time) *eventHandlingNeeded = fmi3True;
    return fmi3OK;
}

fmi3Status fmi3SetClock(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, const fmi3Clock values[]) {
    Instance *c = (Instance *)instance;
    if (c->state != EVENT) return fail(c, "fmi3SetClock outside Event Mode");
    for (size_t i = 0; i < nvr; i++) {
        if (vr[i] == VR_SAMPLE) c->sample_active = values[i];
        else if (vr[i] == VR_TRIGGER) c->trigger_active = values[i];
        else return fail(c, "fmi3SetClock of a variable that is no input clock");
    }
    return fmi3OK;
}

fmi3Status fmi3GetClock(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, fmi3Clock values[]) {
    Instance *c = (Instance *)instance;
    for (size_t i = 0; i < nvr; i++) {
        if (vr[i] != VR_ALARM) return fail(c, "fmi3GetClock of a variable that is no output clock");
        values[i] = c->alarm_pending ? fmi3ClockActive : fmi3ClockInactive;
        c->alarm_pending = 0;
    }
    return fmi3OK;
}

fmi3Status fmi3GetIntervalDecimal(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                                  fmi3Float64 intervals[], fmi3IntervalQualifier qualifiers[]) {
    Instance *c = (Instance *)instance;
    for (size_t i = 0; i < nvr; i++) {
        if (vr[i] != VR_SAMPLE) return fail(c, "fmi3GetIntervalDecimal of a clock without an interval");
        intervals[i] = INTERVAL;
        qualifiers[i] = fmi3IntervalUnchanged;
    }
    return fmi3OK;
}

fmi3Status fmi3GetFloat64(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, fmi3Float64 values[],
                          size_t nValues) {
    Instance *c = (Instance *)instance;
    if (nvr != nValues) return fmi3Error;
    for (size_t i = 0; i < nvr; i++) {
        switch (vr[i]) {
            case VR_TIME: values[i] = c->time; break;
            case VR_U: values[i] = c->u; break;
            case VR_HELD: values[i] = c->held; break;
            case VR_EVENT_TIME: values[i] = c->event_time; break;
            case VR_TRIGGER_TIME: values[i] = c->trigger_time; break;
            default: return fmi3Error;
        }
    }
    return fmi3OK;
}

fmi3Status fmi3SetFloat64(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                          const fmi3Float64 values[], size_t nValues) {
    Instance *c = (Instance *)instance;
    if (nvr != nValues) return fmi3Error;
    for (size_t i = 0; i < nvr; i++) {
        if (vr[i] == VR_U) c->u = values[i];
        else if (vr[i] == VR_EVENT_TIME && c->state <= INITIALIZATION) c->event_time = values[i];
        else return fail(c, "fmi3SetFloat64 of a variable that cannot be set now");
    }
    return fmi3OK;
}

fmi3Status fmi3GetInt32(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, fmi3Int32 values[],
                        size_t nValues) {
    Instance *c = (Instance *)instance;
    if (nvr != nValues) return fmi3Error;
    for (size_t i = 0; i < nvr; i++) {
        switch (vr[i]) {
            case VR_SAMPLE_COUNT: values[i] = c->sample_count; break;
            case VR_TRIGGER_COUNT: values[i] = c->trigger_count; break;
            case VR_MODE: values[i] = c->mode; break;
            case VR_MODE_CHANGES: values[i] = c->mode_changes; break;
            case VR_ALARM_EVERY: values[i] = c->alarm_every; break;
            case VR_EVENTS: values[i] = c->events; break;
            default: return fmi3Error;
        }
    }
    return fmi3OK;
}

fmi3Status fmi3SetInt32(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, const fmi3Int32 values[],
                        size_t nValues) {
    Instance *c = (Instance *)instance;
    if (nvr != nValues) return fmi3Error;
    for (size_t i = 0; i < nvr; i++) {
        if (vr[i] == VR_MODE) {
            /* a discrete-time input changes in Event Mode only (or before the run) */
            if (c->state == STEP && values[i] != c->mode) return fail(c, "discrete input mode changed in Step Mode");
            c->mode = values[i];
        } else if (vr[i] == VR_ALARM_EVERY && c->state <= INITIALIZATION) {
            c->alarm_every = values[i];
        } else {
            return fail(c, "fmi3SetInt32 of a variable that cannot be set now");
        }
    }
    return fmi3OK;
}

fmi3Status fmi3GetBoolean(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, fmi3Boolean values[],
                          size_t nValues) {
    Instance *c = (Instance *)instance;
    for (size_t i = 0; i < nvr; i++) {
        if (vr[i] != VR_LOOP_FOREVER) return fmi3Error;
        values[i] = c->loop_forever ? fmi3True : fmi3False;
    }
    return fmi3OK;
}

fmi3Status fmi3SetBoolean(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                          const fmi3Boolean values[], size_t nValues) {
    Instance *c = (Instance *)instance;
    for (size_t i = 0; i < nvr; i++) {
        if (vr[i] != VR_LOOP_FOREVER || c->state > INITIALIZATION) return fmi3Error;
        c->loop_forever = values[i];
    }
    return fmi3OK;
}

#include "fmi3_refused.h"
