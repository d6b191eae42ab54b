# The robustness Monte Carlo on the physical beam (every mode from the Euler-Bernoulli solver), with
# the plants drawn physically: EI, rho and the hub inertia each +-20 %, a tip mass of 0 to 25 g
# (5 % of the link's), each plant's modes solved from its beam (model.plant_beam), while the
# controllers keep the design model of the nominal beam (the paper's Table 1). Damping and the
# disturbance are drawn as in robust_design_study.yaml. The same nominal plant with independent
# modal factors: robust_physical_modal.yaml.
#
# - robust: designed for the +-20 % modal box (dphi1(0) x 1.44), as in robust_design_study.yaml;
# - robust_narrow: designed for what this physical box spans: over its 16 corners J_t dphi1(0)
#   ranges from x 0.894 to x 1.170 of the nominal (tests/test_robust_study.py), so dphi1(0) x 1.17.
extends: paper_regulation_compiled.yaml
name: robust_physical_study
description: Compiled Monte Carlo over physically drawn beams (EI, rho, hub inertia, tip mass) through the beam solver.

model:
  preset: physical
  plant_beam: {EI: 1.0, rho: 0.5, J_h: 0.002, m_p: 0.0}   # the nominal beam; the sweep draws around it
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
  robust_narrow:
    model.design: robust
    model.uncertainty: {J_t: 0.17, dphi1_0: 0.0}
    slaves.controller.parameters.eta: 30.0

sweep:
  mode: random
  samples: 250
  seeds: [51, 52]
  parameters:
    model.plant_beam.EI: {percent: 20}
    model.plant_beam.rho: {percent: 20}
    model.plant_beam.J_h: {percent: 20}
    model.plant_beam.m_p: {uniform: [0.0, 0.025]}
    slaves.plant.parameters.zeta1: {uniform: [0.005, 0.05], also: [slaves.plant.parameters.zeta2]}
    signals.disturbance.amplitude: {uniform: [0.0, 0.01]}
    signals.disturbance.frequency: {uniform: [0.2, 5.0]}
