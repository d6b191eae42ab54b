/*
 * model_api.h for the compiled control laws: see table_model.h.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "model_api.h"
#include "model_config.h"
#include "table_model.h"

struct ModelData {
    double v[MODEL_N_VARS];
    double w[MODEL_N_WORK];
    int begun;   /* law_begin ran for the present parameters */
    int current; /* the outputs in v match the inputs and the state */
};

static const unsigned char KINDS[MODEL_N_VARS] = MODEL_KINDS;
static const double STARTS[MODEL_N_VARS] = MODEL_STARTS;
static const char *const NAMES[MODEL_N_VARS] = MODEL_NAMES;

size_t model_data_size(void) { return sizeof(ModelData); }

void model_set_start_values(ModelData *m) {
    memset(m, 0, sizeof(*m));
    memcpy(m->v, STARTS, sizeof(STARTS));
}

static void begin(ModelData *m) {
    if (!m->begun) {
        law_begin(m->v, m->w);
        m->begun = 1;
        m->current = 0;
    }
}

int law_check_finite(const double *v, char *msg, size_t size) {
    for (int vr = 1; vr < MODEL_N_VARS; vr++) {
        if ((KINDS[vr] == VAR_INPUT || KINDS[vr] == VAR_FIXED) && !isfinite(v[vr])) {
            snprintf(msg, size, "%s %s = %g is invalid: expected a finite value",
                     KINDS[vr] == VAR_INPUT ? "input" : "parameter", NAMES[vr], v[vr]);
            return 1;
        }
    }
    return 0;
}

int model_validate(const ModelData *m, char *msg, size_t msg_size) { return law_validate(m->v, msg, msg_size); }

VariableKind model_variable_kind(unsigned int vr) {
    return vr < MODEL_N_VARS ? (VariableKind)KINDS[vr] : VAR_UNKNOWN;
}

int model_get_real(const ModelData *cm, unsigned int vr, double *value) {
    if (vr >= MODEL_N_VARS || KINDS[vr] == VAR_UNKNOWN) return 1;
    if (KINDS[vr] == VAR_OUTPUT) {
        /* reading evaluates the law once for the present inputs: the cache is not part of the
         * model's observable state, so the const of the API holds for the caller */
        ModelData *m = (ModelData *)cm;
        begin(m);
        if (!m->current) {
            law_outputs(m->v, m->w);
            m->current = 1;
        }
    }
    *value = cm->v[vr];
    return 0;
}

int model_set_real(ModelData *m, unsigned int vr, double value) {
    if (vr >= MODEL_N_VARS) return 1;
    switch (KINDS[vr]) {
    case VAR_FIXED: m->begun = 0; /* fall through */
    case VAR_INPUT: m->v[vr] = value; m->current = 0; return 0;
    default: return 1;
    }
}

size_t model_n_states(void) { return 0; }
void model_get_states(const ModelData *m, double *x) { (void)m; (void)x; }
void model_set_states(ModelData *m, const double *x) { (void)m; (void)x; }
void model_get_derivatives(const ModelData *m, double *dx) { (void)m; (void)dx; }

void model_step(ModelData *m, double h) {
    begin(m);
    law_step(m->v, m->w, h);
    m->current = 0;
}
