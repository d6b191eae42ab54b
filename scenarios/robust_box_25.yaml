# robust_design_study.yaml with the box 25 % wide instead of 20 %: every modal value drawn +-25 %,
# and the robust design made for that box (docs/sweeps.md, box widths).
extends: robust_design_study.yaml
name: robust_box_25
description: Compiled Monte Carlo, modal box +-25 %, nominal and robust design.

model:
  uncertainty: {J_t: 0.25, omega1: 0.25, dphi1_0: 0.25, phi1_l: 0.25}

sweep:
  parameters:
    slaves.plant.parameters.J_t: {percent: 25}
    slaves.plant.parameters.omega1: {percent: 25}
    slaves.plant.parameters.omega2: {percent: 25}
    slaves.plant.parameters.dphi1_0: {percent: 25}
    slaves.plant.parameters.phi1_l: {percent: 25}
    slaves.plant.parameters.dphi2_0: {percent: 25}
    slaves.plant.parameters.phi2_l: {percent: 25}
