/*
 * FMI-version-independent instance logic; see fmu_instance.h.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "fmu_instance.h"

typedef struct {
    ModelState state;
    double time;
    /* ModelData follows */
} Snapshot;

static const char *state_name(const Instance *inst, ModelState s) {
    switch (s) {
    case StartAndEnd: return "StartAndEnd";
    case Instantiated: return "Instantiated";
    case InitializationMode: return "InitializationMode";
    case StepMode: return inst->fmi_version == 2 ? "StepComplete" : "StepMode";
    case EventMode: return "EventMode";
    case ContinuousTimeMode: return "ContinuousTimeMode";
    case Terminated: return "Terminated";
    case Error: return "Error";
    case Fatal: return "Fatal";
    }
    return "unknown";
}

static void vlog(const Instance *inst, int status, const char *category, const char *fmt, va_list args) {
    if (!inst || !inst->host.log) return;
    if (!inst->logging_on && status < ST_WARNING) return;
    char buf[512];
    vsnprintf(buf, sizeof(buf), fmt, args);
    inst->host.log(inst, status, category, buf);
}

void instance_log(const Instance *inst, int status, const char *category, const char *fmt, ...) {
    va_list args;
    va_start(args, fmt);
    vlog(inst, status, category, fmt, args);
    va_end(args);
}

int instance_fail(Instance *inst, const char *fmt, ...) {
    va_list args;
    va_start(args, fmt);
    vlog(inst, ST_ERROR, "logStatusError", fmt, args);
    va_end(args);
    inst->state = Error;
    return ST_ERROR;
}

int instance_bad_state(Instance *inst, const char *function, int allowed) {
    if (!inst) return 1;
    if (inst->state & allowed) return 0;
    char expected[256] = "";
    for (int bit = 1; bit <= Fatal; bit <<= 1) {
        if (allowed & bit) {
            if (expected[0]) strncat(expected, " or ", sizeof(expected) - strlen(expected) - 1);
            strncat(expected, state_name(inst, (ModelState)bit), sizeof(expected) - strlen(expected) - 1);
        }
    }
    instance_log(inst, ST_ERROR, "logStatusError", "%s: expected state %s but was %s", function, expected,
                 state_name(inst, inst->state));
    return 1;
}

Instance *instance_new(const Instance *probe) {
    Instance *inst = (Instance *)probe->host.alloc(probe, sizeof(Instance));
    if (!inst) return NULL;
    *inst = *probe;
    size_t len = strlen(probe->name) + 1;
    inst->name = (char *)probe->host.alloc(probe, len);
    inst->data = (ModelData *)probe->host.alloc(probe, model_data_size());
    if (!inst->name || !inst->data) {
        instance_free(inst);
        return NULL;
    }
    memcpy(inst->name, probe->name, len);
    inst->state = Instantiated;
    model_set_start_values(inst->data);
    return inst;
}

void instance_free(Instance *inst) {
    if (!inst) return;
    Instance copy = *inst; /* the host's functions outlive the memory they free */
    if (inst->data) copy.host.release(&copy, inst->data);
    if (inst->name) copy.host.release(&copy, inst->name);
    copy.host.release(&copy, inst);
}

int instance_set_start_time(Instance *inst, const char *function, double start_time) {
    if (!isfinite(start_time)) return instance_fail(inst, "%s: startTime = %g is not finite", function, start_time);
    inst->time = start_time;
    return ST_OK;
}

int instance_exit_initialization(Instance *inst, const char *function) {
    char msg[256];
    if (model_validate(inst->data, msg, sizeof(msg))) return instance_fail(inst, "%s: %s", function, msg);
    inst->state = inst->co_simulation ? StepMode : EventMode;
    return ST_OK;
}

void instance_reset(Instance *inst) {
    inst->state = Instantiated;
    inst->time = 0.0;
    model_set_start_values(inst->data);
}

int instance_get_reals(Instance *inst, const char *function, const unsigned int vr[], size_t n, double value[]) {
    for (size_t i = 0; i < n; i++) {
        if (inst->time_vr >= 0 && vr[i] == (unsigned long)inst->time_vr) value[i] = inst->time;
        else if (model_get_real(inst->data, vr[i], &value[i]))
            return instance_fail(inst, "%s: unknown value reference %u", function, vr[i]);
    }
    return ST_OK;
}

static int settable(VariableKind kind, ModelState state) {
    switch (kind) {
    case VAR_INPUT: return (state & SETTABLE) != 0;
    case VAR_PARAMETER: return (state & (Instantiated | InitializationMode | StepMode | EventMode)) != 0;
    case VAR_FIXED:
    case VAR_STATE: return (state & (Instantiated | InitializationMode)) != 0;
    default: return 0;
    }
}

int instance_set_reals(Instance *inst, const char *function, const unsigned int vr[], size_t n, const double value[]) {
    int running = (inst->state & RUNNING) != 0;
    for (size_t i = 0; i < n; i++) {
        VariableKind kind = model_variable_kind(vr[i]);
        if (kind == VAR_UNKNOWN) return instance_fail(inst, "%s: unknown value reference %u", function, vr[i]);
        if (!settable(kind, inst->state))
            return instance_fail(inst, "%s: value reference %u cannot be set in state %s", function, vr[i],
                                 state_name(inst, inst->state));
        double old = 0.0;
        model_get_real(inst->data, vr[i], &old);
        model_set_real(inst->data, vr[i], value[i]);
        char msg[256];
        /* Before initialization a bad value may still be corrected; once running it is refused
         * at once, and the previous value is kept. */
        if (running && model_validate(inst->data, msg, sizeof(msg))) {
            model_set_real(inst->data, vr[i], old);
            return instance_fail(inst, "%s at t = %g: %s", function, inst->time, msg);
        }
    }
    return ST_OK;
}

int instance_no_such_type(Instance *inst, const char *function, const unsigned int vr[], size_t n, const char *type) {
    if (n > 0)
        return instance_fail(inst, "%s: unknown value reference %u (the model has no %s variables)", function, vr[0],
                             type);
    return ST_OK;
}

static int advance(Instance *inst, const char *function, double t, double h, int step_model) {
    if (!(h > 0.0) || !isfinite(h))
        return instance_fail(inst, "%s: communicationStepSize = %g is invalid: expected a finite value > 0", function,
                             h);
    double tol = 1e-9 * (1.0 + fabs(inst->time));
    if (fabs(t - inst->time) > tol)
        return instance_fail(inst, "%s: currentCommunicationPoint = %.17g but the FMU is at t = %.17g", function, t,
                             inst->time);
    char msg[256];
    if (model_validate(inst->data, msg, sizeof(msg))) return instance_fail(inst, "%s at t = %g: %s", function, t, msg);
    if (step_model) model_step(inst->data, h);
    /* Time follows the master's communication points, so it cannot drift from them. */
    inst->time = t + h;
    return ST_OK;
}

int instance_do_step(Instance *inst, const char *function, double t, double h) {
    return advance(inst, function, t, h, 1);
}

int instance_hold_step(Instance *inst, const char *function, double t, double h) {
    return advance(inst, function, t, h, 0);
}

static int bad_nx(Instance *inst, const char *function, size_t nx) {
    if (nx == model_n_states()) return 0;
    instance_fail(inst, "%s: expected %u continuous states but got %u", function, (unsigned)model_n_states(),
                  (unsigned)nx);
    return 1;
}

int instance_get_states(Instance *inst, const char *function, double x[], size_t nx) {
    if (bad_nx(inst, function, nx)) return ST_ERROR;
    model_get_states(inst->data, x);
    return ST_OK;
}

int instance_set_states(Instance *inst, const char *function, const double x[], size_t nx) {
    if (bad_nx(inst, function, nx)) return ST_ERROR;
    model_set_states(inst->data, x);
    return ST_OK;
}

int instance_get_derivatives(Instance *inst, const char *function, double dx[], size_t nx) {
    if (bad_nx(inst, function, nx)) return ST_ERROR;
    model_get_derivatives(inst->data, dx);
    return ST_OK;
}

int instance_get_nominals(Instance *inst, const char *function, double nominals[], size_t nx) {
    if (bad_nx(inst, function, nx)) return ST_ERROR;
    for (size_t i = 0; i < nx; i++) nominals[i] = 1.0;
    return ST_OK;
}

int instance_get_event_indicators(Instance *inst, const char *function, double indicators[], size_t ni) {
    (void)indicators;
    if (ni != 0) return instance_fail(inst, "%s: expected 0 event indicators but got %u", function, (unsigned)ni);
    return ST_OK;
}

size_t instance_snapshot_size(void) { return sizeof(Snapshot) + model_data_size(); }

int instance_get_snapshot(Instance *inst, const char *function, void **snapshot) {
    Snapshot *s = (Snapshot *)*snapshot;
    if (!s) s = (Snapshot *)inst->host.alloc(inst, instance_snapshot_size());
    if (!s) return instance_fail(inst, "%s: out of memory", function);
    s->state = inst->state;
    s->time = inst->time;
    memcpy(s + 1, inst->data, model_data_size());
    *snapshot = s;
    return ST_OK;
}

int instance_set_snapshot(Instance *inst, const char *function, const void *snapshot) {
    const Snapshot *s = (const Snapshot *)snapshot;
    if (!s) return instance_fail(inst, "%s: FMUstate is NULL", function);
    inst->state = s->state;
    inst->time = s->time;
    memcpy(inst->data, s + 1, model_data_size());
    return ST_OK;
}

void instance_free_snapshot(Instance *inst, void **snapshot) {
    if (snapshot && *snapshot) {
        inst->host.release(inst, *snapshot);
        *snapshot = NULL;
    }
}

int instance_serialize(Instance *inst, const char *function, const void *snapshot, unsigned char out[], size_t size) {
    if (!snapshot || size != instance_snapshot_size())
        return instance_fail(inst, "%s: expected a buffer of %u bytes but got %u", function,
                             (unsigned)instance_snapshot_size(), (unsigned)size);
    memcpy(out, snapshot, size);
    return ST_OK;
}

int instance_deserialize(Instance *inst, const char *function, const unsigned char in[], size_t size, void **snapshot) {
    if (size != instance_snapshot_size())
        return instance_fail(inst, "%s: expected %u bytes but got %u", function, (unsigned)instance_snapshot_size(),
                             (unsigned)size);
    void *s = inst->host.alloc(inst, size);
    if (!s) return instance_fail(inst, "%s: out of memory", function);
    memcpy(s, in, size);
    *snapshot = s;
    return ST_OK;
}
