# robust_design_study.yaml with the box 15 % wide instead of 20 %: every modal value drawn +-15 %,
# and the robust design made for that box (docs/sweeps.md, box widths).
extends: robust_design_study.yaml
name: robust_box_15
description: Compiled Monte Carlo, modal box +-15 %, nominal and robust design.

model:
  uncertainty: {J_t: 0.15, omega1: 0.15, dphi1_0: 0.15, phi1_l: 0.15}

sweep:
  parameters:
    slaves.plant.parameters.J_t: {percent: 15}
    slaves.plant.parameters.omega1: {percent: 15}
    slaves.plant.parameters.omega2: {percent: 15}
    slaves.plant.parameters.dphi1_0: {percent: 15}
    slaves.plant.parameters.phi1_l: {percent: 15}
    slaves.plant.parameters.dphi2_0: {percent: 15}
    slaves.plant.parameters.phi2_l: {percent: 15}
