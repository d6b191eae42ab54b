/*
 * Value references of SLFMPlant. fmus/model_description.py builds modelDescription.xml from
 * this file, and tests/test_fmu_description.py checks that the two agree.
 */
#ifndef SLFM_VR_H
#define SLFM_VR_H

#define VR_TAU 1
#define VR_TAU_D 2
#define VR_THETA_T 3
#define VR_THETA_C 4
#define VR_TAU_APPLIED 5
#define VR_TAU_CMD 6
#define VR_J_T 10
#define VR_L 11
#define VR_TAU_MAX 12
#define VR_THETA 20
#define VR_DTHETA 21
#define VR_DER_THETA 22
#define VR_DER_DTHETA 23

/* Mode j (1-based) owns VR_MODE_BASE + (j - 1) * VR_MODE_STRIDE + offset. */
#define VR_MODE_BASE 100
#define VR_MODE_STRIDE 10
#define VR_MODE_P 0
#define VR_MODE_DP 1
#define VR_MODE_DER_P 2
#define VR_MODE_DER_DP 3
#define VR_MODE_OMEGA 4
#define VR_MODE_ZETA 5
#define VR_MODE_DPHI0 6
#define VR_MODE_PHIL 7

#endif
