/*
 * Sliding-mode control on a linear surface (controllers/smc.py) as a compiled law:
 *
 *   s = c . (psi - psi_d),  tau = sat(-(c A psi + lam s + k sw(s)) / (c B), tau_max)
 *
 * c, c A and c B (the surface on the design model) and the first row of T_bar (for the flat-output
 * error s0) are computed once in Python.
 */
#include <math.h>
#include <stdio.h>

#include "model_config.h"
#include "sliding.h"
#include "table_model.h"

enum { W_H = 0 }; /* the step implicit switching assumes: sample_time, then the last step taken */

void law_begin(double *v, double *w) { w[W_H] = v[VR_SAMPLE_TIME]; }

void law_outputs(double *v, const double *w) {
    const double *c = &v[VR_C], *cA = &v[VR_CA], *r = &v[VR_FLAT_ROW], *u = &v[VR_THETA];
    double theta_d = v[VR_THETA_D], lam = v[VR_LAM], k = v[VR_K], linear, sw;
    double err0 = u[0] - theta_d; /* psi - psi_d with psi_d = [theta_d, 0, 0, 0] */
    double s = c[0] * err0 + c[1] * u[1] + c[2] * u[2] + c[3] * u[3];
    double drift = cA[0] * u[0] + cA[1] * u[1] + cA[2] * u[2] + cA[3] * u[3]; /* c A psi (A psi_d = 0) */
    if (v[VR_SWITCHING] == SW_IMPLICIT) {
        linear = lam * implicit_reaching(s, w[W_H], k, lam, 0.0, 0.5, 0.0, 1.5, &sw);
    } else {
        linear = lam * s;
        sw = switch_value((int)v[VR_SWITCHING], s, v[VR_WIDTH]);
    }
    double tau = -(drift + linear + k * sw) / v[VR_CB];
    v[VR_TAU] = limit(tau, v[VR_TAU_MAX]);
    v[VR_S] = s;
    v[VR_S0] = r[0] * u[0] + r[1] * u[1] + r[2] * u[2] + r[3] * u[3] - r[0] * theta_d;
}

void law_step(double *v, double *w, double h) {
    (void)v;
    w[W_H] = h;
}

int law_validate(const double *v, char *msg, size_t size) {
    if (law_check_finite(v, msg, size)) return 1;
    if (check_switching(v[VR_SWITCHING], v[VR_WIDTH], v[VR_SAMPLE_TIME], v[VR_TAU_MAX], msg, size)) return 1;
    if (!(v[VR_K] > 0.0) || !(v[VR_LAM] >= 0.0)) {
        snprintf(msg, size, "parameters k = %g, lam = %g are invalid: expected k > 0, lam >= 0", v[VR_K], v[VR_LAM]);
        return 1;
    }
    if (!(fabs(v[VR_CB]) >= 1e-12)) {
        snprintf(msg, size, "parameter cB = %g is invalid: c B = 0, the torque does not act on this surface", v[VR_CB]);
        return 1;
    }
    return 0;
}
