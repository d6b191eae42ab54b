# What the second mode's damping does to the cost of a decade of initial error on the two-mode plant
# with true states (fixed_time_sweep.yaml's plant_states): the controller never sees mode 2, so
# after the tip enters the band's neighbourhood the remaining time is mode 2's open-loop ring-down,
# exp(-zeta2 omega2 t), and a tenfold larger excitation costs ln(10) / (zeta2 omega2) more.
extends: fixed_time_sweep.yaml
name: damping_sweep
description: Mode-2 damping against the time to a 1 mrad tip band, two-mode plant, true states, h = 1 ms.

sweep:
  mode: grid
  variants: [plant_states]
  parameters:
    signals.theta_d.value: {logspace: [2, 3, 2]}   # 100 and 1000 rad
    time.step: {values: [1.0e-3]}
    slaves.plant.parameters.zeta2: {values: [0.005, 0.01, 0.02, 0.04]}
  plots:
    metrics: [tip.abs_band_time]
