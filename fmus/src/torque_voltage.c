/*
 * The torque-to-voltage stage of the Quanser rig (controllers/quanser.py) as a compiled law:
 *
 *   V = sat((tau + d rate) / k_tau, V_max),  tau_eff = k_tau V - d rate,  rate = dtheta + dphi1(0) dp1
 *
 * with k_tau = eta_g K_g eta_m k_t / R_m and d = B_eq + k_tau K_g k_m; dphi1(0) comes from the
 * design model.
 */
#include <math.h>
#include <stdio.h>

#include "model_config.h"
#include "sliding.h"
#include "table_model.h"

void law_begin(double *v, double *w) {
    (void)v;
    (void)w;
}

void law_outputs(double *v, const double *w) {
    (void)w;
    double k_tau = v[VR_ETA_G] * v[VR_K_G] * v[VR_ETA_M] * v[VR_K_T] / v[VR_R_M];
    double d = v[VR_B_EQ] + k_tau * v[VR_K_G] * v[VR_K_M];
    double rate = v[VR_DTHETA] + v[VR_DPHI0] * v[VR_DP1];
    double volts = limit((v[VR_TAU] + d * rate) / k_tau, v[VR_V_MAX]);
    v[VR_V] = volts;
    v[VR_TAU_EFF] = k_tau * volts - d * rate;
}

void law_step(double *v, double *w, double h) {
    (void)v;
    (void)w;
    (void)h;
}

int law_validate(const double *v, char *msg, size_t size) {
    static const int positive[] = {VR_R_M, VR_K_T, VR_K_M, VR_K_G, VR_ETA_G, VR_ETA_M};
    static const char *names[] = {"R_m", "k_t", "k_m", "K_g", "eta_g", "eta_m"};
    if (law_check_finite(v, msg, size)) return 1;
    for (int i = 0; i < 6; i++) {
        if (!(v[positive[i]] > 0.0)) {
            snprintf(msg, size, "parameter %s = %g is invalid: expected > 0", names[i], v[positive[i]]);
            return 1;
        }
    }
    if (!(v[VR_B_EQ] >= 0.0) || !(v[VR_V_MAX] >= 0.0)) {
        snprintf(msg, size, "parameters B_eq = %g, V_max = %g are invalid: expected >= 0", v[VR_B_EQ], v[VR_V_MAX]);
        return 1;
    }
    return 0;
}
