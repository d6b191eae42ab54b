# The paper's central claim: the tip reaches the set-point in a time bounded independently of the
# initial error. Initial tip error = theta_d (the link starts at rest at 0) over four decades,
# 0.01 rad to 100 rad, with and without a torque limit, for the proposed controller and the linear
# SMC baselines. Measured: time until |theta_t - theta_d| stays below 1 mrad.
extends: paper_comparison.yaml
name: fixed_time_sweep
description: Time to a 1 mrad tip band against the initial error, with and without a torque limit.

time: {start: 0.0, stop: 15.0, step: 0.001}

metrics:
  tip: {signal: plant.theta_t, target: theta_d}
  joint: {signal: plant.theta_c, target: theta_d}
  control: {signal: controller.tau}
  abs_band: 0.001
  band: 0.02
  steady_window: 1.0

plots: []

sweep:
  mode: grid
  variants: [proposed, smc, smc_canonical]
  parameters:
    signals.theta_d.value: {logspace: [-2, 2, 9]}
    slaves.plant.parameters.tau_max: {values: [0.0, 0.5]}   # 0: no limit
  plots:
    metrics: [tip.abs_band_time, tip.settling_time, tip.overshoot_pct, control.peak_abs]
    fixed_time:
      x: signals.theta_d.value
      y: tip.abs_band_time
      group: [slaves.plant.parameters.tau_max]
      bound: {columns: [bounds.T_ctrl, bounds.T_ftsmo], label: "T_ctrl + T_FTSMO (paper)"}
