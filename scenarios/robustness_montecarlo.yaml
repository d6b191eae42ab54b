# Robustness: the controllers keep their nominal design model while the plant's parameters vary by
# +-20 % (J_t, frequencies, mode shapes), the damping is anywhere in [0.005, 0.05], and a matched
# sinusoidal disturbance torque of random amplitude and frequency acts on the hub.
extends: paper_comparison.yaml
name: robustness_montecarlo
description: Monte Carlo over plant parameters, damping and a matched disturbance.

signals:
  theta_d: {type: constant, value: 0.7853981633974483}
  disturbance: {type: sine, amplitude: 0.0, frequency: 1.0}

connections:
  - plant.theta_t -> observer.y1
  - plant.theta_c -> observer.y2
  - plant.tau_applied -> observer.u
  - observer.theta_hat -> controller.theta
  - observer.dtheta_hat -> controller.dtheta
  - observer.p1_hat -> controller.p1
  - observer.dp1_hat -> controller.dp1
  - theta_d -> controller.theta_d
  - controller.tau -> plant.tau
  - disturbance -> plant.tau_d

plots: []

variants:
  proposed: {}
  smc_canonical:
    slaves.controller:
      type: python
      class: controllers.smc:LinearSMC
      parameters: {surface: canonical, poles: [-2.0, -2.5, -3.0], k: 0.5, lam: 5.0, switching: sign}

sweep:
  mode: random
  samples: 100
  seed: 2026
  parameters:
    slaves.plant.parameters.J_t: {percent: 20}
    slaves.plant.parameters.omega1: {percent: 20}
    slaves.plant.parameters.omega2: {percent: 20}
    slaves.plant.parameters.dphi1_0: {percent: 20}
    slaves.plant.parameters.phi1_l: {percent: 20}
    slaves.plant.parameters.dphi2_0: {percent: 20}
    slaves.plant.parameters.phi2_l: {percent: 20}
    slaves.plant.parameters.zeta1: {uniform: [0.005, 0.05], also: [slaves.plant.parameters.zeta2]}
    signals.disturbance.amplitude: {uniform: [0.0, 0.01]}
    signals.disturbance.frequency: {uniform: [0.2, 5.0]}
  plots:
    metrics: [tip.settling_time, tip.overshoot_pct, tip.steady_state_rms, tip.ise, control.peak_abs]
