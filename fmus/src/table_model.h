/*
 * A discrete-time control law whose variables are one array of doubles indexed by value reference.
 *
 * table_model.c implements model_api.h over that array for every compiled controller; a law's own
 * file (nntsm.c, observer.c, ...) supplies only the four functions below. model_config.h, generated
 * by fmus/compiled.py, gives the array's size (MODEL_N_VARS), each entry's kind and start value,
 * the size of the law's work array (MODEL_N_WORK, its private state) and a VR_* macro per variable
 * (the first entry of an array parameter; matrices are stored row by row).
 *
 * Outputs are computed from the inputs when first read after a change, so reading all of them
 * costs one evaluation of the law. Nothing here allocates.
 */
#ifndef TABLE_MODEL_H
#define TABLE_MODEL_H

#include <stddef.h>

/* Once the parameters are final (before the first evaluation after any was set): the law's
 * initial state, in v (state outputs) and w. */
void law_begin(double *v, double *w);

/* Every output in v from the inputs, parameters and the work array. */
void law_outputs(double *v, const double *w);

/* Advance the law's state over one communication step of h with the inputs held. */
void law_step(double *v, double *w, double h);

/* Nonzero, with a message naming the variable, if a parameter or input is out of range. It reads the
 * inputs only through law_check_finite: model_validate relies on that to check only the inputs
 * while the parameters stay as they were when it last passed. */
int law_validate(const double *v, char *msg, size_t size);

/* Shared checks for law_validate: the first non-finite entry of v (name from the model's table). */
int law_check_finite(const double *v, char *msg, size_t size);

#endif
