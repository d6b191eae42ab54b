# robust_design_study.yaml's independent modal draws (every modal value +-20 %) around the physical
# beam of robust_physical_study.yaml, with the same designs: the comparison of modal and physical
# draws on one nominal plant.
extends: robust_design_study.yaml
name: robust_physical_modal
description: Compiled Monte Carlo, independent modal factors +-20 % around the physical beam.

model:
  preset: physical

variants:           # robust_physical_study.yaml's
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
  samples: 250
  seeds: [51, 52]
