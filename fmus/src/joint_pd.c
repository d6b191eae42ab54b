/*
 * The collocated joint PD controller (controllers/pd.py) as a compiled law:
 *
 *   tau = sat(K_P (theta_d - theta_c) - K_D rate, tau_max),  rate = (theta_c - x) / tau_f
 *
 * with x the first-order filter of theta_c, started at the first measurement (the rate starts at
 * zero) and stepped exactly for the step taken.
 */
#include <math.h>
#include <stdio.h>

#include "model_config.h"
#include "sliding.h"
#include "table_model.h"

enum { W_STARTED = 0, W_X = 1 }; /* the filter state, once the first measurement set it */

void law_begin(double *v, double *w) {
    (void)v;
    w[W_STARTED] = 0.0;
    w[W_X] = 0.0;
}

void law_outputs(double *v, const double *w) {
    double theta_c = v[VR_THETA_C], x = w[W_STARTED] != 0.0 ? w[W_X] : theta_c;
    double rate = (theta_c - x) / v[VR_TAU_F];
    v[VR_TAU] = limit(v[VR_KP] * (v[VR_THETA_D] - theta_c) - v[VR_KD] * rate, v[VR_TAU_MAX]);
    v[VR_RATE] = rate;
}

void law_step(double *v, double *w, double h) {
    double y = v[VR_THETA_C], x = w[W_STARTED] != 0.0 ? w[W_X] : y;
    w[W_X] = x + (1.0 - exp(-h / v[VR_TAU_F])) * (y - x);
    w[W_STARTED] = 1.0;
}

int law_validate(const double *v, char *msg, size_t size) {
    if (law_check_finite(v, msg, size)) return 1;
    if (!(v[VR_KP] > 0.0) || !(v[VR_KD] >= 0.0) || !(v[VR_TAU_F] > 0.0) || !(v[VR_TAU_MAX] >= 0.0)) {
        snprintf(msg, size, "parameters kp = %g, kd = %g, tau_f = %g, tau_max = %g are invalid: expected > 0, >= 0, > 0, >= 0",
                 v[VR_KP], v[VR_KD], v[VR_TAU_F], v[VR_TAU_MAX]);
        return 1;
    }
    return 0;
}
