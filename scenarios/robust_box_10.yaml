# robust_design_study.yaml with the box 10 % wide instead of 20 %: every modal value drawn +-10 %,
# and the robust design made for that box (docs/sweeps.md, box widths).
extends: robust_design_study.yaml
name: robust_box_10
description: Compiled Monte Carlo, modal box +-10 %, nominal and robust design.

model:
  uncertainty: {J_t: 0.1, omega1: 0.1, dphi1_0: 0.1, phi1_l: 0.1}

sweep:
  parameters:
    slaves.plant.parameters.J_t: {percent: 10}
    slaves.plant.parameters.omega1: {percent: 10}
    slaves.plant.parameters.omega2: {percent: 10}
    slaves.plant.parameters.dphi1_0: {percent: 10}
    slaves.plant.parameters.phi1_l: {percent: 10}
    slaves.plant.parameters.dphi2_0: {percent: 10}
    slaves.plant.parameters.phi2_l: {percent: 10}
