# The robustness Monte Carlo of robustness_montecarlo.yaml with the observer and the controllers
# compiled from C (builtin: twins, docs/compiled.md): every slave is an FMU, so the runs go on the
# native engine and thousands of plants are affordable. Same plant box, damping, disturbance,
# connections and variants; the draws are those robustness_montecarlo.yaml makes for the same seeds.
#
# The box is +-20 % here; robust_box_10/15/25/30.yaml draw from and design for other widths, and
# robust_physical_modal.yaml takes the same draws around the physical beam.
extends: paper_regulation_compiled.yaml
name: robust_design_study
description: Compiled Monte Carlo over plant parameters, damping and a matched disturbance; nominal and robust design.

model:
  uncertainty: {J_t: 0.2, omega1: 0.2, dphi1_0: 0.2, phi1_l: 0.2}   # the box the robust design is made for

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
      type: fmu
      fmu: builtin:LinearSMC
      parameters: {surface: canonical, poles: [-2.0, -2.5, -3.0], k: 0.5, lam: 5.0, switching: sign}

sweep:
  mode: random
  samples: 100
  seeds: [11, 12, 13]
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
