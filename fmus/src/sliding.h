/*
 * What the sliding-mode laws share (controllers/switching.py in C, operation for operation, so that
 * the compiled laws give the Python slaves' numbers): |x|^a sgn(x), the explicit replacements of
 * sgn and the implicit reaching law.
 */
#ifndef SLIDING_H
#define SLIDING_H

/* Codes of the fixed parameter `switching` (controllers.switching.SWITCHING order). */
enum { SW_SIGN = 0, SW_SAT = 1, SW_TANH = 2, SW_IMPLICIT = 3 };

double signed_pow(double x, double a);

/* sign, sat(s / width) or tanh(s / width). */
double switch_value(int kind, double s, double width);

/* x = s_{k+1} of x + h (lam x + c1 |x|^p sgn x + c2 |x|^q sgn x) + h K Sgn(x) containing s; the
 * selected value of Sgn in *sigma. */
double implicit_reaching(double s, double h, double K, double lam, double c1, double p, double c2, double q,
                         double *sigma);

/* The actuator limit; 0 means none. */
double limit(double tau, double tau_max);

/* Range checks shared by the laws' validation: a message naming the parameter, nonzero if bad. */
int check_switching(double code, double width, double sample_time, double tau_max, char *msg, size_t size);

#endif
