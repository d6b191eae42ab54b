# The observer (eq. 24) tested from real initial estimation errors. The paper's bundled scenario
# starts the observer at the truth, so its Fig. 4 (estimates converging) had no counterpart here.
#
# - in_loop_10x: the paper's loop with the observer started 10x the set-point off in theta
#   (estimates.png is Fig. 4 with a real initial error; metrics.json has the convergence time);
# - alongside_linear: the observer beside a state-feedback loop (the controller gets the plant's own
#   states, so the plant's motion does not depend on the observer), with the default gains: the
#   nonlinear injection K_i = k_i L / ||L|| is then 1.9e-5 L, and the observer is in effect linear;
# - alongside_nonlinear: the same with k1 = k2 = ||L|| = 5.1e4, where the nonlinear injection
#   dominates as Theorem 2 asks (sub-steps keep its explicit hold stable).
#
# The sweep starts the two alongside variants from 0.1x to 1e10x the set-point and compares the
# measured convergence time (2 % band) with T_FTSMO of eq. (32).
extends: paper_regulation.yaml
name: observer_study
description: Observer convergence from 0.1x to 1e10x initial estimation error, linear and nonlinear injection.

time: {start: 0.0, stop: 15.0, step: 0.001}

# The steady state over the last 5 s: RMS, peak-to-peak and a sustained cycle of the tip, the torque,
# the sliding variable and the estimate of mode 1 (docs/chattering.md).
metrics:
  chattering:
    tip: {signal: plant.theta_t, target: 0.7853981633974483, start: 10.0, highpass: 1.0}
    torque: {signal: controller.tau, start: 10.0, highpass: 1.0}
    surface: {signal: controller.s3, start: 10.0, highpass: 1.0}
    p1_hat: {signal: observer.p1_hat, start: 10.0, highpass: 1.0}

variants:
  in_loop_10x:
    slaves.observer.parameters.initial: [7.853981633974483, 0.0, 0.0, 0.0]
  alongside_linear:
    slaves.observer.parameters.initial: [0.0, 0.0, 0.0, 0.0]
    connections: &alongside
      - plant.theta_t -> observer.y1
      - plant.theta_c -> observer.y2
      - plant.tau_cmd -> observer.u
      - plant.theta -> controller.theta
      - plant.dtheta -> controller.dtheta
      - plant.p1 -> controller.p1
      - plant.dp1 -> controller.dp1
      - theta_d -> controller.theta_d
      - controller.tau -> plant.tau
  alongside_nonlinear:
    slaves.observer.parameters.initial: [0.0, 0.0, 0.0, 0.0]
    slaves.observer.parameters.k1: 5.15e+4
    slaves.observer.parameters.k2: 5.15e+4
    slaves.observer.parameters.substeps: 20
    connections: *alongside

plots:
  - name: estimates
    title: "States against observer estimates, observer started 10x the set-point off (paper Fig. 4)"
    signals:
      - [plant.theta, observer.theta_hat]
      - [plant.dtheta, observer.dtheta_hat]
      - [plant.p1, observer.p1_hat]
      - [plant.dp1, observer.dp1_hat]
  - {name: outputs, title: "Tip and joint angle", signals: [plant.theta_t, plant.theta_c]}
  - {name: control, title: "Control input", signals: [controller.tau]}

sweep:
  mode: grid
  variants: [alongside_linear, alongside_nonlinear]
  parameters:
    slaves.observer.parameters.initial.0:
      values: [0.0785, 0.785, 7.85, 78.5, 785.0, 7854.0, 7.854e+4, 7.854e+5, 7.854e+6, 7.854e+7, 7.854e+8]
  plots:
    metrics: [observer.convergence_time, observer.rms_error]
    fixed_time:
      x: slaves.observer.parameters.initial.0
      y: observer.convergence_time
      bound: {columns: [bounds.T_ftsmo], label: "T_FTSMO of eq. (32), from each variant's gains"}
