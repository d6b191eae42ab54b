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
    int begun;     /* law_begin ran for the present parameters */
    int current;   /* the outputs in v match the inputs and the state */
    int params_ok; /* law_validate passed for the present parameters (see model_validate) */
};

static const unsigned char KINDS[MODEL_N_VARS] = MODEL_KINDS;
static const double STARTS[MODEL_N_VARS] = MODEL_STARTS;
static const char *const NAMES[MODEL_N_VARS] = MODEL_NAMES;
static const unsigned int INPUTS[] = MODEL_INPUTS;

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

static int not_finite(const double *v, unsigned int vr, char *msg, size_t size) {
    snprintf(msg, size, "%s %s = %g is invalid: expected a finite value", KINDS[vr] == VAR_INPUT ? "input" : "parameter",
             NAMES[vr], v[vr]);
    return 1;
}

int law_check_finite(const double *v, char *msg, size_t size) {
    for (unsigned int vr = 1; vr < MODEL_N_VARS; vr++) {
        if ((KINDS[vr] == VAR_INPUT || KINDS[vr] == VAR_FIXED) && !isfinite(v[vr])) return not_finite(v, vr, msg, size);
    }
    return 0;
}

/* A law reads its inputs only through law_check_finite (its own checks are on parameters), and
 * parameters change only through model_set_real. So once law_validate has passed, its verdict until
 * a parameter changes is the inputs' finiteness, with the message of the first input that is not
 * finite: what law_check_finite finds first when every parameter is finite. The wrapper validates
 * after every value set while running and before every step; this keeps that to a few compares. */
int model_validate(const ModelData *cm, char *msg, size_t msg_size) {
    if (cm->params_ok) {
        for (int i = 0; i < MODEL_N_INPUTS; i++) {
            if (!isfinite(cm->v[INPUTS[i]])) return not_finite(cm->v, INPUTS[i], msg, msg_size);
        }
        return 0;
    }
    if (law_validate(cm->v, msg, msg_size)) return 1;
    ((ModelData *)cm)->params_ok = 1; /* a cache of a verdict, not part of the model's observable state */
    return 0;
}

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
    case VAR_FIXED: m->begun = 0; m->params_ok = 0; /* fall through */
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
