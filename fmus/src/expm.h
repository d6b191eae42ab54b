/*
 * The exact zero-order-hold step of a linear model: e^M for a small square matrix, computed with
 * nothing but arithmetic (no libm), so that a binary rebuilt elsewhere from these sources needs no
 * library at all (FMPy's cmake build links none).
 */
#ifndef EXPM_H
#define EXPM_H

#define EXPM_MAX 8

/* E = e^M for an n x n matrix (row-major, n <= EXPM_MAX). */
void expm_small(int n, const double *M, double *E);

/* The nearest integer to x, halves away from zero, as a double (floor(x + 0.5) without libm). */
double round_half_away(double x);

#endif
