# The paper's central claim, tested the right way. Fixed-time stability means a settling time bounded
# independently of the initial error (not a constant time): the time may grow with the error, but
# must level off. The initial tip error is theta_d (the link starts at rest at 0), from 1e-2 to 1e5
# rad in half decades, measured is the time until |theta_t - theta_d| stays below 1 mrad, in three
# settings that separate the controller from what surrounds it:
#
# - design_states: the controller on its own design model (one flexible mode), fed the true states;
# - plant_states: the two-mode plant (the unmodelled second mode), fed the true states;
# - plant_observer: the paper's loop, the two-mode plant with the observer;
# - smc_design_states: a linear sliding surface on the design model, for comparison.
#
# Each at h = 1 ms and h = 0.1 ms: no fixed-step implementation is fixed-time for every initial
# error (the super-linear terms are only conditionally stable under a step), and the figure marks
# where the step size ends it.
extends: paper_regulation.yaml
name: fixed_time_sweep
description: Time to a 1 mrad tip band from 1e-2 to 1e5 rad, with true states and with the observer, at two steps.

time: {start: 0.0, stop: 60.0, step: 0.001}

record: {signals: [plant.theta_t, controller.tau, controller.s3]}

metrics:
  step:
    tip: {signal: plant.theta_t, target: theta_d}
  control: {signal: controller.tau}
  observer: null
  abs_band: 0.001
  band: 0.02
  steady_window: 1.0
  # The steady state the 1 mrad band cannot see: RMS, peak-to-peak and a sustained cycle over the last 10 s.
  chattering: &steady
    tip: {signal: plant.theta_t, target: theta_d, start: 50.0, highpass: 1.0}
    torque: {signal: controller.tau, start: 50.0, highpass: 1.0}
    surface: {signal: controller.s3, start: 50.0, highpass: 1.0}

plots: []

variants:
  design_states:
    model.modes: 1
    slaves.observer: null
    connections: &states
      - plant.theta -> controller.theta
      - plant.dtheta -> controller.dtheta
      - plant.p1 -> controller.p1
      - plant.dp1 -> controller.dp1
      - theta_d -> controller.theta_d
      - controller.tau -> plant.tau
  plant_states:
    slaves.observer: null
    connections: *states
  plant_observer: {}
  smc_design_states:
    model.modes: 1
    slaves.observer: null
    connections: *states
    slaves.controller:
      type: python
      class: controllers.smc:LinearSMC
      parameters: {surface: canonical, poles: [-2.0, -2.5, -3.0], k: 0.5, lam: 5.0, switching: sign}
    record: {signals: [plant.theta_t, controller.tau, controller.s]}
    metrics.chattering.surface.signal: controller.s

sweep:
  mode: grid
  parameters:
    signals.theta_d.value: {logspace: [-2, 5, 15]}
    time.step: {values: [1.0e-3, 1.0e-4]}
  plots:
    metrics: [tip.abs_band_time, control.peak_abs]
    fixed_time:
      x: signals.theta_d.value
      y: tip.abs_band_time
      group: [time.step]
      bound: {columns: [bounds.T_ctrl, bounds.T_ftsmo], label: "T_ctrl (+ T_FTSMO with the observer), the paper's bounds"}
