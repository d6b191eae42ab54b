/*
 * The FMI-version-independent part of an FMU instance: the call-order state machine, logging,
 * value access with validation, stepping and state snapshots, on top of model_api.h.
 *
 * fmi2_wrapper.c and fmi3_wrapper.c map their standard's entry points onto these functions; the
 * rules (which call is allowed in which state, what is settable when, how a bad value is refused)
 * live here once. Status codes are FMI's: 0 OK, 1 Warning, 2 Discard, 3 Error, 4 Fatal, the same
 * numbers in FMI 2.0 and 3.0.
 */
#ifndef FMU_INSTANCE_H
#define FMU_INSTANCE_H

#include <stddef.h>

#include "model_api.h"

enum { ST_OK = 0, ST_WARNING = 1, ST_DISCARD = 2, ST_ERROR = 3, ST_FATAL = 4 };

typedef enum {
    StartAndEnd = 1 << 0,
    Instantiated = 1 << 1,
    InitializationMode = 1 << 2,
    StepMode = 1 << 3, /* FMI 2.0's stepComplete */
    EventMode = 1 << 4,
    ContinuousTimeMode = 1 << 5,
    Terminated = 1 << 6,
    Error = 1 << 7,
    Fatal = 1 << 8
} ModelState;

#define ANY_STATE (~0)
#define ALIVE (Instantiated | InitializationMode | StepMode | EventMode | ContinuousTimeMode | Terminated | Error)
#define RUNNING (StepMode | EventMode | ContinuousTimeMode)
#define READABLE (InitializationMode | RUNNING | Terminated | Error)
#define SETTABLE (Instantiated | InitializationMode | RUNNING)

typedef struct Instance Instance;

/* What the importer provides, adapted by the wrapper to one signature. */
typedef struct {
    void (*log)(const Instance *inst, int status, const char *category, const char *message);
    void *(*alloc)(const Instance *inst, size_t n); /* zeroed memory */
    void (*release)(const Instance *inst, void *p);
} Host;

struct Instance {
    char *name;
    int fmi_version;   /* 2 or 3: only for the names of states in messages */
    int co_simulation; /* 0: Model Exchange */
    int logging_on;
    ModelState state;
    double time;
    long time_vr; /* value reference reading the time, or -1 (FMI 2.0 declares none) */
    ModelData *data;
    Host host;
    void *host_data; /* the wrapper's copy of the importer's callbacks */
};

/* Allocates an instance with start values (state Instantiated); NULL if memory runs out. */
Instance *instance_new(const Instance *probe);
void instance_free(Instance *inst);

void instance_log(const Instance *inst, int status, const char *category, const char *fmt, ...);
/* Logs an error, moves the instance to Error and returns ST_ERROR. */
int instance_fail(Instance *inst, const char *fmt, ...);
/* Nonzero (after logging) when `function` is not allowed in the instance's state. */
int instance_bad_state(Instance *inst, const char *function, int allowed);

int instance_set_start_time(Instance *inst, const char *function, double start_time);
int instance_exit_initialization(Instance *inst, const char *function);
void instance_reset(Instance *inst);

int instance_get_reals(Instance *inst, const char *function, const unsigned int vr[], size_t n, double value[]);
int instance_set_reals(Instance *inst, const char *function, const unsigned int vr[], size_t n, const double value[]);
/* For the value types the model has none of: an error naming the first reference, if any. */
int instance_no_such_type(Instance *inst, const char *function, const unsigned int vr[], size_t n, const char *type);

int instance_do_step(Instance *inst, const char *function, double t, double h);
/* The same checks and the same time, but the model is not stepped (a sampled law between its ticks). */
int instance_hold_step(Instance *inst, const char *function, double t, double h);

/* Model Exchange arrays, each checking the length the importer passed. */
int instance_get_states(Instance *inst, const char *function, double x[], size_t nx);
int instance_set_states(Instance *inst, const char *function, const double x[], size_t nx);
int instance_get_derivatives(Instance *inst, const char *function, double dx[], size_t nx);
int instance_get_nominals(Instance *inst, const char *function, double nominals[], size_t nx);
int instance_get_event_indicators(Instance *inst, const char *function, double indicators[], size_t ni);

/* FMU state snapshots: the model data is plain values, so a snapshot is a copy. */
size_t instance_snapshot_size(void);
int instance_get_snapshot(Instance *inst, const char *function, void **snapshot);
int instance_set_snapshot(Instance *inst, const char *function, const void *snapshot);
void instance_free_snapshot(Instance *inst, void **snapshot);
int instance_serialize(Instance *inst, const char *function, const void *snapshot, unsigned char out[], size_t size);
int instance_deserialize(Instance *inst, const char *function, const unsigned char in[], size_t size, void **snapshot);

#endif
