/*
 * The fixed-time sliding-mode observer of eq. (24) (controllers/observer.py) as a compiled law:
 *
 *   zbar' = F zbar + B_c v + L y + D m,  m_j = k1 |ey_j|^mu1 sgn(ey_j) + k2 |clip(ey_j)|^mu2 sgn(.),
 *   F = A_c - L C_bar,  ey = y - C_bar zbar,  v = u / T00,  D = L / ||L||
 *
 * over `substeps` sub-steps, the linear part solved exactly with v, y and m held (e^[F I; 0 0] h:
 * the discrete matrices follow from it), m held at its value at the start of each sub-step. F, L, D,
 * C_bar, T_bar, its inverse and T00 come from the design model, computed once in Python, and so do
 * the discrete matrices of the run's sub-step (h_design, step_*: the Python slave's own, bit for bit).
 * For any other sub-step the matrix exponential is computed here, once per sub-step length.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "expm.h"
#include "model_config.h"
#include "sliding.h"
#include "table_model.h"

/* The work array: the sub-step the matrices below are for (0: none yet), then per state i the row
 * [Ad_i (4), (Gw D)_i (2)], Gv (4) and Gy (4 x 2). */
enum { W_HSUB = 0, W_ROWS = 1, W_GV = W_ROWS + 24, W_GY = W_GV + 4 };

static void discretize(const double *v, double *w, double h) {
    double M[64], E[64];
    memset(M, 0, sizeof(M));
    for (int i = 0; i < 4; i++) {
        for (int j = 0; j < 4; j++) M[8 * i + j] = v[VR_F + 4 * i + j] * h;
        M[8 * i + 4 + i] = h;
    }
    expm_small(8, M, E); /* [e^(F h), Gamma; 0, I] with Gamma = int_0^h e^(F s) ds */
    for (int i = 0; i < 4; i++) {
        const double *Gamma = &E[8 * i + 4];
        double *row = &w[W_ROWS + 6 * i];
        for (int j = 0; j < 4; j++) row[j] = E[8 * i + j];
        for (int k = 0; k < 2; k++) {
            double gd = 0.0, gl = 0.0;
            for (int j = 0; j < 4; j++) {
                gd += Gamma[j] * v[VR_D + 2 * j + k];
                gl += Gamma[j] * v[VR_L + 2 * j + k];
            }
            row[4 + k] = gd;
            w[W_GY + 2 * i + k] = gl;
        }
        w[W_GV + i] = Gamma[3]; /* B_c = e4 */
    }
    w[W_HSUB] = h;
}

void law_begin(double *v, double *w) {
    const double *T = &v[VR_T_BAR], *x = &v[VR_INITIAL];
    for (int i = 0; i < 4; i++)
        v[VR_Z1_HAT + i] = T[4 * i] * x[0] + T[4 * i + 1] * x[1] + T[4 * i + 2] * x[2] + T[4 * i + 3] * x[3];
    /* the sub-step's matrices as Python computed them for the run's step, if given */
    w[W_HSUB] = v[VR_H_DESIGN];
    memcpy(&w[W_ROWS], &v[VR_STEP_ROWS], 24 * sizeof(double));
    memcpy(&w[W_GV], &v[VR_STEP_GV], 4 * sizeof(double));
    memcpy(&w[W_GY], &v[VR_STEP_GY], 8 * sizeof(double));
}

static double row(const double *c, const double *z) { return c[0] * z[0] + c[1] * z[1] + c[2] * z[2] + c[3] * z[3]; }

void law_outputs(double *v, const double *w) {
    (void)w;
    const double *z = &v[VR_Z1_HAT];
    for (int i = 0; i < 4; i++) v[VR_THETA_HAT + i] = row(&v[VR_T_BAR_INV + 4 * i], z);
    double y0 = row(&v[VR_C_BAR], z), y1 = row(&v[VR_C_BAR + 4], z);
    v[VR_EY1] = v[VR_Y1] - y0;
    v[VR_EY2] = v[VR_Y2] - y1;
    v[VR_Y1_HAT] = y0;
    v[VR_Y2_HAT] = y1;
}

static double clip(double e, double c) {
    double lo = e < c ? e : c; /* max(-c, min(c, e)) as Python evaluates it */
    return lo > -c ? lo : -c;
}

void law_step(double *v, double *w, double h) {
    int n = (int)v[VR_SUBSTEPS];
    double mu1 = v[VR_MU1], mu2 = v[VR_MU2], c = v[VR_E_CLIP], k1 = v[VR_K1], k2 = v[VR_K2];
    if (w[W_HSUB] == 0.0 || fabs(w[W_HSUB] - h / n) > 1e-15) discretize(v, w, h / n);
    double y0 = v[VR_Y1], y1 = v[VR_Y2], u = v[VR_U] / v[VR_SCALE], drive[4];
    for (int i = 0; i < 4; i++) drive[i] = w[W_GV + i] * u + w[W_GY + 2 * i] * y0 + w[W_GY + 2 * i + 1] * y1;
    double *z = &v[VR_Z1_HAT];
    for (int s = 0; s < n; s++) {
        double ey0 = y0 - row(&v[VR_C_BAR], z), ey1 = y1 - row(&v[VR_C_BAR + 4], z);
        double m0 = k1 * signed_pow(ey0, mu1) + k2 * signed_pow(clip(ey0, c), mu2);
        double m1 = k1 * signed_pow(ey1, mu1) + k2 * signed_pow(clip(ey1, c), mu2);
        double next[4];
        for (int i = 0; i < 4; i++) {
            const double *r = &w[W_ROWS + 6 * i];
            next[i] = r[0] * z[0] + r[1] * z[1] + r[2] * z[2] + r[3] * z[3] + r[4] * m0 + r[5] * m1 + drive[i];
        }
        memcpy(z, next, sizeof(next));
    }
}

int law_validate(const double *v, char *msg, size_t size) {
    if (law_check_finite(v, msg, size)) return 1;
    double n = v[VR_SUBSTEPS];
    if (!(n >= 1.0 && n <= 1e6 && n == floor(n))) {
        snprintf(msg, size, "parameter substeps = %g is invalid: expected an integer in [1, 1e6]", n);
        return 1;
    }
    if (!(v[VR_MU1] > 0.0 && v[VR_MU1] < 1.0) || !(v[VR_MU2] > 1.0)) {
        snprintf(msg, size, "parameters mu1 = %g, mu2 = %g are invalid: expected 0 < mu1 < 1 < mu2 (eq. 24)", v[VR_MU1],
                 v[VR_MU2]);
        return 1;
    }
    if (!(v[VR_H_DESIGN] >= 0.0)) {
        snprintf(msg, size, "parameter h_design = %g is invalid: expected >= 0 (0: none)", v[VR_H_DESIGN]);
        return 1;
    }
    if (!(v[VR_K1] > 0.0) || !(v[VR_K2] > 0.0) || !(v[VR_E_CLIP] > 0.0) || !(v[VR_SCALE] != 0.0)) {
        snprintf(msg, size, "parameters k1 = %g, k2 = %g, e_clip = %g, scale = %g are invalid: expected > 0 (scale != 0)",
                 v[VR_K1], v[VR_K2], v[VR_E_CLIP], v[VR_SCALE]);
        return 1;
    }
    return 0;
}
