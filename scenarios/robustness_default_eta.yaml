# robustness_montecarlo.yaml's nominal design with the controller's default switching gain
# (eta = 0.05, 2e-5 N m) on the seed the design was tried on (2026): Theorem 1's eta > d-bar does
# not hold (the disturbance is up to 25 in scaled units), so disturbance_bound is given as 0 to let
# the study run; against the variant proposed (eta = 30) of robustness_montecarlo.yaml on the
# same seed (docs/sweeps.md, robustness).
extends: robustness_montecarlo.yaml
name: robustness_default_eta
description: Monte Carlo of the nominal design with the default switching gain, seed 2026.

variants:
  default_eta:
    slaves.controller.parameters.eta: 0.05
    slaves.controller.parameters.disturbance_bound: 0.0

sweep:
  variants: [default_eta]
  seeds: [2026]
