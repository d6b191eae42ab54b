/*
 * Value references of QuanserRFL. fmus/quanser.py builds modelDescription.xml from this file.
 */
#ifndef QUANSER_VR_H
#define QUANSER_VR_H

#define VR_V 1
#define VR_TAU_D 2
#define VR_THETA_T 3
#define VR_THETA_C 4
#define VR_V_APPLIED 5
#define VR_TAU_MOTOR 6
#define VR_TAU_CMD 7
#define VR_THETA 20
#define VR_ALPHA 21
#define VR_DTHETA 22
#define VR_DALPHA 23
#define VR_DER_THETA 24
#define VR_DER_ALPHA 25
#define VR_DER_DTHETA 26
#define VR_DER_DALPHA 27
#define VR_J_EQ 40
#define VR_J_L 41
#define VR_K_S 42
#define VR_B_EQ 43
#define VR_R_M 44
#define VR_K_T 45
#define VR_K_M 46
#define VR_K_G 47
#define VR_ETA_G 48
#define VR_ETA_M 49
#define VR_V_MAX 50
#define VR_ENCODER_COUNTS 51

#endif
