# Robustness: the plant's parameters vary by +-20 % (J_t, frequencies, mode shapes), the damping is
# anywhere in [0.005, 0.05], and a matched sinusoidal disturbance torque of random amplitude and
# frequency acts on the hub, while the controllers keep their design model. Three seeds of 100
# plants each; the summary gives the settled fraction per variant with its 95 % interval and the
# cause of every run that did not settle (those are run again at h = 0.1 ms to tell the step size
# apart).
#
# - proposed: the paper's design on the nominal model. Its switching gain must exceed the
#   disturbance bound (Theorem 1): 0.01 N m is 25 in the scaled units (T00 = 4.0e-4), so eta = 30.
# - robust: the same, designed for the uncertainty box below (model.design: robust): dphi1(0) of the
#   design model is raised to the box's worst J_t dphi1(0), so that no plant of the box makes the
#   flat output the controller slides on non-minimum phase.
# - smc_canonical: the best linear surface, for comparison.
extends: paper_comparison.yaml
name: robustness_montecarlo
description: Monte Carlo over plant parameters, damping and a matched disturbance; nominal and robust design.

model:
  uncertainty: {J_t: 0.2, omega1: 0.2, dphi1_0: 0.2, phi1_l: 0.2}   # the box the sweep samples

signals:
  theta_d: {type: constant, value: 0.7853981633974483}
  disturbance: {type: sine, amplitude: 0.01, frequency: 1.0}   # the largest amplitude sampled

connections:
  - plant.theta_t -> observer.y1
  - plant.theta_c -> observer.y2
  - plant.tau_cmd -> observer.u        # the limited command: the disturbance is not measured
  - observer.theta_hat -> controller.theta
  - observer.dtheta_hat -> controller.dtheta
  - observer.p1_hat -> controller.p1
  - observer.dp1_hat -> controller.dp1
  - theta_d -> controller.theta_d
  - controller.tau -> plant.tau
  - disturbance -> plant.tau_d

plots: []

variants:
  proposed:
    slaves.controller.parameters.eta: 30.0
  robust:
    model.design: robust
    slaves.controller.parameters.eta: 30.0
  smc_canonical:
    slaves.controller:
      type: python
      class: controllers.smc:LinearSMC
      parameters: {surface: canonical, poles: [-2.0, -2.5, -3.0], k: 0.5, lam: 5.0, switching: sign}

sweep:
  mode: random
  samples: 100
  seeds: [11, 12, 13]   # not the seed the design was tried on (2026)
  recheck: {time.step: 1.0e-4}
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
