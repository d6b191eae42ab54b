/*
 * e^M by scaling and squaring: M / 2^s has a row-sum norm of at most 1/4, where its Taylor series
 * to degree 18 is exact to rounding (remainder below 1e-25), then the result is squared s times.
 * The scale 2^-s is exact in floating point, so no libm function is needed.
 */
#include <string.h>

#include "expm.h"

static double magnitude(double x) { return x < 0.0 ? -x : x; }

static void multiply(int n, const double *a, const double *b, double *out) {
    double t[EXPM_MAX * EXPM_MAX];
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            double s = 0.0;
            for (int k = 0; k < n; k++) s += a[i * n + k] * b[k * n + j];
            t[i * n + j] = s;
        }
    memcpy(out, t, sizeof(double) * (size_t)(n * n));
}

void expm_small(int n, const double *M, double *E) {
    double norm = 0.0;
    for (int i = 0; i < n; i++) {
        double row = 0.0;
        for (int j = 0; j < n; j++) row += magnitude(M[i * n + j]);
        if (row > norm) norm = row;
    }
    int s = 0;
    double scale = 1.0;
    while (norm * scale > 0.25 && s < 1100) {
        scale *= 0.5;
        s++;
    }
    double X[EXPM_MAX * EXPM_MAX], term[EXPM_MAX * EXPM_MAX];
    for (int i = 0; i < n * n; i++) {
        X[i] = M[i] * scale;
        E[i] = (i / n == i % n) ? 1.0 : 0.0;
        term[i] = E[i];
    }
    for (int k = 1; k <= 18; k++) {
        multiply(n, term, X, term);
        for (int i = 0; i < n * n; i++) {
            term[i] /= k;
            E[i] += term[i];
        }
    }
    for (int i = 0; i < s; i++) multiply(n, E, E, E);
}

double round_half_away(double x) {
    const double big = 4503599627370496.0; /* 2^52: from here on every double is an integer */
    if (!(magnitude(x) < big)) return x;
    double r = (double)(long long)(magnitude(x) + 0.5);
    return x < 0.0 ? -r : r;
}
