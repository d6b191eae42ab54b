/*
 * The nested non-singular terminal sliding-mode controller (controllers/nntsm.py, paper eq. 14 and
 * 33) as a compiled law: the same surfaces, jets and reaching law, operation for operation.
 *
 *   e = T_bar psi - T_bar[:, 0] theta_d,  s0..s3 and Phi from controllers/surfaces.py,
 *   v = -fbar - Phi - c1 |s3|^p sgn(s3) - c2 |s3|^q sgn(s3) - eta sw(s3),   tau = sat(T00 v, tau_max)
 *
 * T_bar, f and T00 (scale) come from the design model, computed once in Python.
 */
#include <math.h>
#include <stdio.h>

#include "model_config.h"
#include "sliding.h"
#include "table_model.h"

enum { W_H = 0 }; /* the step implicit switching assumes: sample_time, then the last step taken */

/* Jets of x (x^2 + eps^2)^a of lengths 2, 3 and 4 (controllers/surfaces.py _p2, _p3, _p4). */
static void p2(double x0, double x1, double a, double eps2, double *y) {
    double r = x0 * x0 + eps2, q0 = pow(r, a), g1 = a * q0 / r;
    y[0] = x0 * q0;
    y[1] = x1 * q0 + x0 * g1 * 2.0 * x0 * x1;
}

static void p3(double x0, double x1, double x2, double a, double eps2, double *y) {
    double r = x0 * x0 + eps2, q0 = pow(r, a), g1 = a * q0 / r, g2 = (a - 1.0) * g1 / r;
    double r1 = 2.0 * x0 * x1, q1 = g1 * r1, q2 = g2 * r1 * r1 + g1 * 2.0 * (x1 * x1 + x0 * x2);
    y[0] = x0 * q0;
    y[1] = x1 * q0 + x0 * q1;
    y[2] = x2 * q0 + 2.0 * x1 * q1 + x0 * q2;
}

static void p4(const double *x, double a, double eps2, double *y) {
    double x0 = x[0], x1 = x[1], x2 = x[2], x3 = x[3];
    double r = x0 * x0 + eps2, q0 = pow(r, a), g1 = a * q0 / r, g2 = (a - 1.0) * g1 / r, g3 = (a - 2.0) * g2 / r;
    double r1 = 2.0 * x0 * x1, r2 = 2.0 * (x1 * x1 + x0 * x2), r3 = 2.0 * (3.0 * x1 * x2 + x0 * x3);
    double q1 = g1 * r1, q2 = g2 * r1 * r1 + g1 * r2, q3 = g3 * r1 * r1 * r1 + 3.0 * g2 * r1 * r2 + g1 * r3;
    y[0] = x0 * q0;
    y[1] = x1 * q0 + x0 * q1;
    y[2] = x2 * q0 + 2.0 * x1 * q1 + x0 * q2;
    y[3] = x3 * q0 + 3.0 * x2 * q1 + 3.0 * x1 * q2 + x0 * q3;
}

/* Jet of |x|^g sgn(x) itself, n = 2..4 (controllers/jets.py signed_power with compose). */
static void exact_power(const double *x, int n, double g, double *y) {
    double x0 = x[0], a = fabs(x0), s = x0 > 0 ? 1.0 : x0 < 0 ? -1.0 : 0.0, f[4], coef = g;
    f[0] = s * pow(a, g);
    for (int k = 1; k < n; k++) {
        f[k] = coef * (g - k > 0 ? pow(a, g - k) : 1.0) * (k % 2 == 0 ? s : 1.0);
        coef *= g - k;
    }
    y[0] = f[0];
    y[1] = f[1] * x[1];
    if (n > 2) y[2] = f[2] * x[1] * x[1] + f[1] * x[2];
    if (n > 3) y[3] = f[3] * x[1] * x[1] * x[1] + 3.0 * f[2] * x[1] * x[2] + f[1] * x[3];
}

/* s0..s3 and Phi (controllers/surfaces.py surfaces). */
static double surfaces(const double *v, const double *e, double *s) {
    const double *al = &v[VR_ALPHA], *k1 = &v[VR_KAPPA1], *k2 = &v[VR_KAPPA2];
    double a1 = 0.5 * (v[VR_GAMMA1] - 1.0), a2 = 0.5 * (v[VR_GAMMA2] - 1.0), eps2 = v[VR_EPS] * v[VR_EPS];
    double g2 = v[VR_GAMMA2], p[4], q[4];
    int exact = v[VR_HIGH_POWER] == 1.0;
    p4(e, a1, eps2, p);
    if (exact) exact_power(e, 4, g2, q);
    else p4(e, a2, eps2, q);
    double s1[4];
    s1[0] = e[1] + al[0] * e[0] + k1[0] * p[0] + k2[0] * q[0];
    s1[1] = e[2] + al[0] * e[1] + k1[0] * p[1] + k2[0] * q[1];
    s1[2] = e[3] + al[0] * e[2] + k1[0] * p[2] + k2[0] * q[2];
    s1[3] = al[0] * e[3] + k1[0] * p[3] + k2[0] * q[3];
    p3(s1[0], s1[1], s1[2], a1, eps2, p);
    if (exact) exact_power(s1, 3, g2, q);
    else p3(s1[0], s1[1], s1[2], a2, eps2, q);
    double s2[3];
    s2[0] = s1[1] + al[1] * s1[0] + k1[1] * p[0] + k2[1] * q[0];
    s2[1] = s1[2] + al[1] * s1[1] + k1[1] * p[1] + k2[1] * q[1];
    s2[2] = s1[3] + al[1] * s1[2] + k1[1] * p[2] + k2[1] * q[2];
    p2(s2[0], s2[1], a1, eps2, p);
    if (exact) exact_power(s2, 2, g2, q);
    else p2(s2[0], s2[1], a2, eps2, q);
    s[0] = e[0];
    s[1] = s1[0];
    s[2] = s2[0];
    s[3] = s2[1] + al[2] * s2[0] + k1[2] * p[0] + k2[2] * q[0];
    return s2[2] + al[2] * s2[1] + k1[2] * p[1] + k2[2] * q[1];
}

void law_begin(double *v, double *w) { w[W_H] = v[VR_SAMPLE_TIME]; }

void law_outputs(double *v, const double *w) {
    const double *T = &v[VR_T_BAR], *f = &v[VR_F], *x = &v[VR_THETA];
    double theta_d = v[VR_THETA_D], e[4], s[4];
    for (int i = 0; i < 4; i++)
        e[i] = T[4 * i] * x[0] + T[4 * i + 1] * x[1] + T[4 * i + 2] * x[2] + T[4 * i + 3] * x[3] - T[4 * i] * theta_d;
    double Phi = surfaces(v, e, s), s3 = s[3];
    double c1 = v[VR_C1], p = v[VR_P], c2 = v[VR_C2], q = v[VR_Q], eta = v[VR_ETA], reach, sw;
    /* zbar4' = -f . zbar + v and e = zbar - zbar_d with f0 = f1 = 0, so -f . zbar = -f . e here */
    double fbar = -(f[0] * (e[0] + T[0] * theta_d) + f[1] * e[1] + f[2] * e[2] + f[3] * e[3]);
    if (v[VR_SWITCHING] == SW_IMPLICIT) {
        double xs = implicit_reaching(s3, w[W_H], eta, 0.0, c1, p, c2, q, &sw);
        reach = c1 * signed_pow(xs, p) + c2 * signed_pow(xs, q);
    } else {
        reach = c1 * signed_pow(s3, p) + c2 * signed_pow(s3, q);
        sw = switch_value((int)v[VR_SWITCHING], s3, v[VR_WIDTH]);
    }
    double u = -fbar - Phi - reach - eta * sw;
    v[VR_TAU] = limit(v[VR_SCALE] * u, v[VR_TAU_MAX]);
    v[VR_S0] = s[0];
    v[VR_S1] = s[1];
    v[VR_S2] = s[2];
    v[VR_S3] = s3;
    v[VR_PHI] = Phi;
}

void law_step(double *v, double *w, double h) {
    (void)v;
    w[W_H] = h;
}

int law_validate(const double *v, char *msg, size_t size) {
    if (law_check_finite(v, msg, size)) return 1;
    if (check_switching(v[VR_SWITCHING], v[VR_WIDTH], v[VR_SAMPLE_TIME], v[VR_TAU_MAX], msg, size)) return 1;
    for (int i = 0; i < 3; i++) {
        if (!(v[VR_ALPHA + i] > 0.0) || !(v[VR_KAPPA1 + i] > 0.0) || !(v[VR_KAPPA2 + i] > 0.0)) {
            snprintf(msg, size, "parameters alpha[%d], kappa1[%d], kappa2[%d] = %g, %g, %g are invalid: expected > 0",
                     i + 1, i + 1, i + 1, v[VR_ALPHA + i], v[VR_KAPPA1 + i], v[VR_KAPPA2 + i]);
            return 1;
        }
    }
    double g1 = v[VR_GAMMA1], g2 = v[VR_GAMMA2], hp = v[VR_HIGH_POWER];
    if (!(g1 > 0.0 && g1 < 1.0) || !(g2 > 1.0) || !(hp == 0.0 || hp == 1.0) || (hp == 1.0 && g2 < 3.0) ||
        !(v[VR_EPS] > 0.0)) {
        snprintf(msg, size,
                 "parameters gamma1 = %g, gamma2 = %g, high_power = %g, eps = %g are invalid: expected 0 < gamma1 < 1, "
                 "gamma2 > 1 (>= 3 with high_power 1, exact), high_power 0 (smooth) or 1, eps > 0",
                 g1, g2, hp, v[VR_EPS]);
        return 1;
    }
    if (!(v[VR_P] > 0.0 && v[VR_P] < 1.0) || !(v[VR_Q] > 1.0) || !(v[VR_C1] > 0.0) || !(v[VR_C2] > 0.0)) {
        snprintf(msg, size, "parameters c1 = %g, c2 = %g, p = %g, q = %g are invalid: expected c1, c2 > 0, 0 < p < 1, q > 1",
                 v[VR_C1], v[VR_C2], v[VR_P], v[VR_Q]);
        return 1;
    }
    if (!(v[VR_ETA] > v[VR_DISTURBANCE_BOUND]) || !(v[VR_DISTURBANCE_BOUND] >= 0.0)) {
        snprintf(msg, size, "parameter eta = %g is invalid: expected eta > disturbance_bound = %g >= 0 (Theorem 1)",
                 v[VR_ETA], v[VR_DISTURBANCE_BOUND]);
        return 1;
    }
    if (!(v[VR_SCALE] != 0.0)) {
        snprintf(msg, size, "parameter scale = %g is invalid: expected T00 != 0", v[VR_SCALE]);
        return 1;
    }
    return 0;
}
