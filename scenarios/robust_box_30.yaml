# robust_design_study.yaml with the box 30 % wide instead of 20 %: every modal value drawn +-30 %,
# and the robust design made for that box (docs/sweeps.md, box widths).
extends: robust_design_study.yaml
name: robust_box_30
description: Compiled Monte Carlo, modal box +-30 %, nominal and robust design.

model:
  uncertainty: {J_t: 0.3, omega1: 0.3, dphi1_0: 0.3, phi1_l: 0.3}

sweep:
  parameters:
    slaves.plant.parameters.J_t: {percent: 30}
    slaves.plant.parameters.omega1: {percent: 30}
    slaves.plant.parameters.omega2: {percent: 30}
    slaves.plant.parameters.dphi1_0: {percent: 30}
    slaves.plant.parameters.phi1_l: {percent: 30}
    slaves.plant.parameters.dphi2_0: {percent: 30}
    slaves.plant.parameters.phi2_l: {percent: 30}
