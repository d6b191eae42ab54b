/*
 * controllers/switching.py and controllers/common.py's limit in C; comparisons are written the
 * way Python's min, max and chained comparisons evaluate them, so ties and zeros agree too.
 */
#include <math.h>
#include <stddef.h>
#include <stdio.h>

#include "sliding.h"

double signed_pow(double x, double a) { return x != 0.0 ? copysign(pow(fabs(x), a), x) : 0.0; }

static double py_min(double a, double b) { return b < a ? b : a; }
static double py_max(double a, double b) { return b > a ? b : a; }

double switch_value(int kind, double s, double width) {
    switch (kind) {
    case SW_SIGN: return s > 0.0 ? 1.0 : s < 0.0 ? -1.0 : 0.0;
    case SW_SAT: return py_max(-1.0, py_min(1.0, s / width));
    default: return tanh(s / width);
    }
}

double implicit_reaching(double s, double h, double K, double lam, double c1, double p, double c2, double q,
                         double *sigma) {
    double hK = h * K;
    if (fabs(s) <= hK) {
        *sigma = hK > 0.0 ? s / hK : 0.0;
        return 0.0;
    }
    double r = fabs(s) - hK; /* x > 0 solves g(x) = r, g(x) = x (1 + h lam) + h c1 x^p + h c2 x^q */
    double a = 1.0 + h * lam, hc1 = h * c1, hc2 = h * c2;
    double lo = 0.0, hi = r / a, x = hi;
    for (int i = 0; i < 200; i++) {
        double g = a * x + hc1 * pow(x, p) + hc2 * pow(x, q) - r;
        if (g > 0.0) hi = x;
        else lo = x;
        double slope = a + (x > 0.0 ? hc1 * p * pow(x, p - 1.0) : INFINITY) + hc2 * q * pow(x, q - 1.0);
        double b = x - g / slope;
        if (!(lo < b && b < hi)) b = 0.5 * (lo + hi); /* Newton left the bracket: bisect */
        if (fabs(b - x) <= 1e-15 * py_max(x, 1e-300) || hi - lo <= 1e-15 * hi) {
            x = b;
            break;
        }
        x = b;
    }
    *sigma = copysign(1.0, s);
    return copysign(x, s);
}

double limit(double tau, double tau_max) {
    if (tau_max > 0.0) return py_max(-tau_max, py_min(tau_max, tau));
    return tau;
}

int check_switching(double code, double width, double sample_time, double tau_max, char *msg, size_t size) {
    if (!(code == SW_SIGN || code == SW_SAT || code == SW_TANH || code == SW_IMPLICIT)) {
        snprintf(msg, size, "parameter switching = %g is invalid: expected 0 (sign), 1 (sat), 2 (tanh) or 3 (implicit)",
                 code);
        return 1;
    }
    if (!(width > 0.0) || !(sample_time > 0.0) || !(tau_max >= 0.0)) {
        snprintf(msg, size, "parameters width = %g, sample_time = %g, tau_max = %g are invalid: expected > 0, > 0, >= 0",
                 width, sample_time, tau_max);
        return 1;
    }
    return 0;
}
