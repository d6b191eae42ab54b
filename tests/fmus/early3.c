/*
 * Early3: an FMI 3.0 Co-Simulation test FMU whose input clocks tick between communication points.
 *
 *   sample (input clock, fixed, no intervalDecimal): the FMU gives its interval (sample_interval) and
 *          shift (sample_shift) in Initialization Mode; at a tick held = u, sample_count += 1,
 *          sample_time = the FMU's own time
 *   burst  (input clock, countdown): the first tick burst_first after the start, each next one
 *          (burst_count + 1) * burst_first after the previous tick (a new interval after every tick);
 *          burst_count, burst_time as for sample
 *   pulse  (input clock, changing): the first tick pulse_first after the start; after its k-th tick
 *          the next is (1 + k / 2) * pulse_first later (integer division: the interval changes after
 *          every other tick, fmi3IntervalUnchanged in between); its interval may only be asked in
 *          Initialization Mode and in an Event Mode where it ticked
 *   beat   (input clock, tunable, no intervalDecimal): interval the tunable parameter beat_interval;
 *          a change is reported (fmi3IntervalChanged) in the next Event Mode
 *
 * Early return: with an intermediateUpdate callback the FMU calls it once at the start of every
 * fmi3DoStep with canReturnEarly; if the importer asks, it computes up to earlyReturnTime and returns
 * there (early_returns counts them). Without a callback (the Split3 build of this source, which
 * declares canHandleVariableCommunicationStepSize) the importer shortens its steps instead.
 * With the callback every step must end on the grid of the first step (the FMU declares no variable
 * communication step size), a clock may only be set in Event Mode, and a clock set more than 1e-12 s
 * from its tick (as the FMU computes it) is an error: the importer stopped at the wrong time.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi3Functions.h"

#define TOKEN "{early3-slfm-test-0001}"
#define TICK_TOLERANCE 1e-12

enum {
    VR_TIME = 0, VR_SAMPLE, VR_BURST, VR_U, VR_HELD, VR_SAMPLE_COUNT, VR_SAMPLE_TIME, VR_BURST_COUNT,
    VR_BURST_TIME, VR_SAMPLE_INTERVAL, VR_SAMPLE_SHIFT, VR_BURST_FIRST, VR_EARLY_RETURNS, VR_STEPS,
    VR_PULSE, VR_BEAT, VR_PULSE_COUNT, VR_PULSE_TIME, VR_BEAT_COUNT, VR_BEAT_TIME, VR_PULSE_FIRST, VR_BEAT_INTERVAL
};

typedef enum { INSTANTIATED, INITIALIZATION, EVENT, STEP, TERMINATED } State;

typedef struct {
    fmi3LogMessageCallback log;
    fmi3IntermediateUpdateCallback intermediate;
    fmi3InstanceEnvironment env;
    State state;
    double start, time, u, held, sample_time, burst_time, sample_interval, sample_shift, burst_first;
    double grid_h, next_burst, burst_interval;
    double pulse_first, pulse_interval, next_pulse, pulse_time, beat_interval, beat_reported, beat_last, beat_time;
    int sample_active, burst_active, burst_qualifier, sample_qualifier, pulse_active, pulse_ticked, beat_active;
    fmi3Int32 sample_count, burst_count, early_returns, steps, pulse_count, beat_count;
} Instance;

static fmi3Status fail(Instance *c, const char *message) {
    if (c->log) c->log(c->env, fmi3Error, "logStatusError", message);
    return fmi3Error;
}

static void defaults(Instance *c) {
    c->state = INSTANTIATED;
    c->start = c->time = c->u = c->held = c->sample_time = c->burst_time = 0.0;
    c->sample_interval = 0.025;
    c->sample_shift = 0.0;
    c->burst_first = 0.013;
    c->grid_h = 0.0;
    c->next_burst = c->burst_interval = 0.0;
    c->sample_active = c->burst_active = 0;
    c->burst_qualifier = c->sample_qualifier = fmi3IntervalChanged;
    c->sample_count = c->burst_count = c->early_returns = c->steps = 0;
    c->pulse_first = 1e300;  /* pulse and beat tick only when a test asks */
    c->pulse_interval = c->next_pulse = c->pulse_time = c->beat_time = c->beat_last = 0.0;
    c->beat_interval = c->beat_reported = 1e300;
    c->pulse_active = c->pulse_ticked = c->beat_active = 0;
    c->pulse_count = c->beat_count = 0;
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
    if (!eventModeUsed) {
        if (logMessage) logMessage(instanceEnvironment, fmi3Error, "logStatusError", "Early3 needs eventModeUsed");
        return NULL;
    }
    Instance *c = (Instance *)calloc(1, sizeof(Instance));
    if (!c) return NULL;
    c->log = logMessage;
    c->env = instanceEnvironment;
    c->intermediate = earlyReturnAllowed ? intermediateUpdate : NULL;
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
    c->start = c->time = startTime;
    c->state = INITIALIZATION;
    return fmi3OK;
}

fmi3Status fmi3ExitInitializationMode(fmi3Instance instance) {
    Instance *c = (Instance *)instance;
    c->state = EVENT;
    c->burst_interval = c->burst_first;
    c->next_burst = c->start + c->burst_first;
    c->pulse_interval = c->pulse_first;
    c->next_pulse = c->start + c->pulse_first;
    c->beat_reported = c->beat_interval;
    c->beat_last = c->start;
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
    c->pulse_ticked = 0;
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
        c->sample_time = c->time;
    }
    if (c->burst_active) {
        c->burst_count++;
        c->burst_time = c->time;
        c->burst_interval = (c->burst_count + 1) * c->burst_first;  /* a new interval after every tick */
        c->next_burst = c->time + c->burst_interval;
        c->burst_qualifier = fmi3IntervalChanged;
    }
    if (c->pulse_active) {
        double before = c->pulse_interval;
        c->pulse_count++;
        c->pulse_time = c->time;
        c->pulse_interval = (1 + c->pulse_count / 2) * c->pulse_first;
        c->next_pulse = c->time + c->pulse_interval;
        c->pulse_ticked = c->pulse_interval != before ? 2 : 1; /* the qualifier to report */
    }
    if (c->beat_active) {
        c->beat_count++;
        c->beat_time = c->time;
        c->beat_last = c->time;
    }
    c->sample_active = c->burst_active = c->pulse_active = c->beat_active = 0;
    *discreteStatesNeedUpdate = fmi3False;
    *terminateSimulation = fmi3False;
    *nominalsOfContinuousStatesChanged = fmi3False;
    *valuesOfContinuousStatesChanged = fmi3False;
    *nextEventTimeDefined = fmi3False;
    *nextEventTime = 0.0;
    return fmi3OK;
}

fmi3Status fmi3DoStep(fmi3Instance instance, fmi3Float64 currentCommunicationPoint,
                      fmi3Float64 communicationStepSize, fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                      fmi3Boolean *eventHandlingNeeded, fmi3Boolean *terminateSimulation, fmi3Boolean *earlyReturn,
                      fmi3Float64 *lastSuccessfulTime) {
    Instance *c = (Instance *)instance;
    char message[200];
    double end = currentCommunicationPoint + communicationStepSize;
    *eventHandlingNeeded = fmi3False;
    *terminateSimulation = fmi3False;
    *earlyReturn = fmi3False;
    *lastSuccessfulTime = currentCommunicationPoint;
    if (c->state != STEP) return fail(c, "fmi3DoStep outside Step Mode");
    if (fabs(currentCommunicationPoint - c->time) > 1e-9) return fail(c, "fmi3DoStep from another time than the last step's end");
    if (c->intermediate) {  /* no variable communication step: every step ends on the first step's grid */
        if (c->grid_h == 0.0) c->grid_h = communicationStepSize;
        double k = (end - c->start) / c->grid_h;
        if (fabs(k - round(k)) > 1e-9 * (k > 1.0 ? k : 1.0)) {
            snprintf(message, sizeof message, "fmi3DoStep to t = %.17g: not on the communication grid of %.17g s",
                     end, c->grid_h);
            return fail(c, message);
        }
    }
    c->steps++;
    c->time = currentCommunicationPoint;
    if (c->intermediate) {
        fmi3Boolean requested = fmi3False;
        fmi3Float64 at = end;
        c->intermediate(c->env, currentCommunicationPoint, fmi3False, fmi3False, fmi3True, fmi3True, &requested, &at);
        if (requested && at >= currentCommunicationPoint && at < end) {
            c->time = at;
            c->early_returns++;
            *earlyReturn = fmi3True;
            *lastSuccessfulTime = at;
            return fmi3OK;
        }
    }
    c->time = end;
    *lastSuccessfulTime = end;
    return fmi3OK;
}

static double sample_tick(const Instance *c) {
    return c->start + c->sample_shift + c->sample_count * c->sample_interval;
}

fmi3Status fmi3SetClock(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, const fmi3Clock values[]) {
    Instance *c = (Instance *)instance;
    char message[200];
    if (c->state != EVENT) return fail(c, "fmi3SetClock outside Event Mode");
    for (size_t i = 0; i < nvr; i++) {
        double due;
        const char *name;
        int *active;
        switch (vr[i]) {
            case VR_SAMPLE: due = sample_tick(c); name = "sample"; active = &c->sample_active; break;
            case VR_BURST: due = c->next_burst; name = "burst"; active = &c->burst_active; break;
            case VR_PULSE: due = c->next_pulse; name = "pulse"; active = &c->pulse_active; break;
            case VR_BEAT: due = c->beat_last + c->beat_reported; name = "beat"; active = &c->beat_active;
                if (c->beat_count == 0) due = c->start;  /* a periodic clock ticks at the start */
                break;
            default: return fail(c, "fmi3SetClock of a variable that is no input clock");
        }
        if (values[i] && fabs(c->time - due) > TICK_TOLERANCE) {
            snprintf(message, sizeof message, "clock %s set at t = %.17g, its tick is at t = %.17g", name, c->time,
                     due);
            return fail(c, message);
        }
        *active = values[i];
    }
    return fmi3OK;
}

fmi3Status fmi3GetClock(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, fmi3Clock values[]) {
    return fail((Instance *)instance, "fmi3GetClock: Early3 has no output clock");
}

fmi3Status fmi3GetIntervalDecimal(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                                  fmi3Float64 intervals[], fmi3IntervalQualifier qualifiers[]) {
    Instance *c = (Instance *)instance;
    for (size_t i = 0; i < nvr; i++) {
        if (vr[i] == VR_SAMPLE) {
            if (c->state != INITIALIZATION) return fail(c, "fmi3GetIntervalDecimal(sample) outside Initialization Mode");
            intervals[i] = c->sample_interval;
            qualifiers[i] = c->sample_qualifier;
            c->sample_qualifier = fmi3IntervalUnchanged;
        } else if (vr[i] == VR_PULSE) {
            if (c->state == INITIALIZATION) {
                intervals[i] = c->pulse_first;
                qualifiers[i] = fmi3IntervalChanged;
            } else if (c->state == EVENT && c->pulse_ticked) {
                intervals[i] = c->pulse_interval;
                qualifiers[i] = c->pulse_ticked == 2 ? fmi3IntervalChanged : fmi3IntervalUnchanged;
            } else {
                return fail(c, "fmi3GetIntervalDecimal(pulse): a changing clock's interval only where it ticked");
            }
        } else if (vr[i] == VR_BEAT) {
            intervals[i] = c->beat_interval;
            qualifiers[i] = c->state == INITIALIZATION || c->beat_interval != c->beat_reported ? fmi3IntervalChanged
                                                                                               : fmi3IntervalUnchanged;
            c->beat_reported = c->beat_interval;
        } else if (vr[i] == VR_BURST) {
            intervals[i] = c->state == INITIALIZATION ? c->burst_first : c->burst_interval;
            qualifiers[i] = c->burst_qualifier;
            c->burst_qualifier = fmi3IntervalUnchanged;
        } else {
            return fail(c, "fmi3GetIntervalDecimal of a variable that is no input clock");
        }
    }
    return fmi3OK;
}

fmi3Status fmi3GetShiftDecimal(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                               fmi3Float64 shifts[]) {
    Instance *c = (Instance *)instance;
    for (size_t i = 0; i < nvr; i++) {
        if ((vr[i] != VR_SAMPLE && vr[i] != VR_BEAT) || c->state != INITIALIZATION)
            return fail(c, "fmi3GetShiftDecimal: sample and beat only, in Initialization Mode");
        shifts[i] = vr[i] == VR_SAMPLE ? c->sample_shift : 0.0;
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
            case VR_SAMPLE_TIME: values[i] = c->sample_time; break;
            case VR_BURST_TIME: values[i] = c->burst_time; break;
            case VR_SAMPLE_INTERVAL: values[i] = c->sample_interval; break;
            case VR_SAMPLE_SHIFT: values[i] = c->sample_shift; break;
            case VR_BURST_FIRST: values[i] = c->burst_first; break;
            case VR_PULSE_TIME: values[i] = c->pulse_time; break;
            case VR_BEAT_TIME: values[i] = c->beat_time; break;
            case VR_PULSE_FIRST: values[i] = c->pulse_first; break;
            case VR_BEAT_INTERVAL: values[i] = c->beat_interval; break;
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
        else if (vr[i] == VR_SAMPLE_INTERVAL && c->state <= INITIALIZATION) c->sample_interval = values[i];
        else if (vr[i] == VR_SAMPLE_SHIFT && c->state <= INITIALIZATION) c->sample_shift = values[i];
        else if (vr[i] == VR_BURST_FIRST && c->state <= INITIALIZATION) c->burst_first = values[i];
        else if (vr[i] == VR_PULSE_FIRST && c->state <= INITIALIZATION) c->pulse_first = values[i];
        else if (vr[i] == VR_BEAT_INTERVAL && values[i] > 0.0) c->beat_interval = values[i];  /* tunable */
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
            case VR_BURST_COUNT: values[i] = c->burst_count; break;
            case VR_EARLY_RETURNS: values[i] = c->early_returns; break;
            case VR_STEPS: values[i] = c->steps; break;
            case VR_PULSE_COUNT: values[i] = c->pulse_count; break;
            case VR_BEAT_COUNT: values[i] = c->beat_count; break;
            default: return fmi3Error;
        }
    }
    return fmi3OK;
}

fmi3Status fmi3SetInt32(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, const fmi3Int32 values[],
                        size_t nValues) {
    return fail((Instance *)instance, "fmi3SetInt32: Early3 has no Int32 input or parameter");
}

fmi3Status fmi3GetBoolean(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, fmi3Boolean values[],
                          size_t nValues) {
    return fmi3Error;
}

fmi3Status fmi3SetBoolean(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                          const fmi3Boolean values[], size_t nValues) {
    return fmi3Error;
}

#define PROVIDES_SHIFT_DECIMAL
#include "fmi3_refused.h"
