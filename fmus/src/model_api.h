/*
 * Interface between the generic FMU instance (fmu_instance.c) and a model's physics.
 *
 * A model file implements these functions and nothing FMI-specific. fmu_instance.c owns the
 * call-order state machine, logging, validation and state snapshots; fmi2_wrapper.c and
 * fmi3_wrapper.c map each standard's entry points onto it.
 */
#ifndef MODEL_API_H
#define MODEL_API_H

#include <stddef.h>

/* What kind of variable a value reference names; the wrapper derives from it when a
 * variable may be set (inputs always, tunable parameters always, start values only before
 * the end of initialization). */
typedef enum {
    VAR_UNKNOWN = 0,
    VAR_INPUT,
    VAR_PARAMETER,  /* tunable: settable until the end and between steps */
    VAR_FIXED,      /* fixed parameter: settable only before the end of initialization */
    VAR_STATE,      /* continuous state, settable as a start value */
    VAR_OUTPUT,     /* calculated output, never settable */
    VAR_DERIVATIVE  /* state derivative, never settable */
} VariableKind;

typedef struct ModelData ModelData;

/* Size of ModelData, so the wrapper can allocate and copy it (FMU state save/restore). */
size_t model_data_size(void);

/* Fills every variable with its start value. */
void model_set_start_values(ModelData *m);

/* Checks parameters and inputs; on a problem writes a message naming the variable and its value
 * into msg and returns nonzero. */
int model_validate(const ModelData *m, char *msg, size_t msg_size);

VariableKind model_variable_kind(unsigned int vr);

/* Returns 0 on success, nonzero for an unknown value reference. */
int model_get_real(const ModelData *m, unsigned int vr, double *value);
int model_set_real(ModelData *m, unsigned int vr, double value);

size_t model_n_states(void);
void model_get_states(const ModelData *m, double *x);
void model_set_states(ModelData *m, const double *x);
void model_get_derivatives(const ModelData *m, double *dx);

/* Advances the states by h with every input held constant over the step (exact solution). */
void model_step(ModelData *m, double h);

#endif
