# What sampling and the discretization of sgn do to sliding-mode control (the chattering lab).
#
# The paper's loop at its operating point (theta_d = pi/4, two-mode plant, observer), with a small
# matched disturbance so that the switching term has work to do: a 1 Hz sine of 2e-5 N m on the
# hub, 0.05 in the controller's scaled units, below the switching gain eta = 0.1 (Theorem 1).
# Swept: the step h from 0.1 to 5 ms and the discretization of sgn:
#
# - sign: explicit sgn, the textbook discrete-time chattering;
# - sat, tanh: boundary layers of half-width `width` (the paper's choice, which hides it);
# - implicit: the reaching law solved at the end of the step (Acary & Brogliato), no boundary layer.
#
# for the proposed controller and the canonical linear SMC. Chattering is measured from t = 5 s (the
# loop settles by 3.5 s) on the sliding variable, the torque and the tip error (metrics.chattering;
# docs/chattering.md); scaling.png draws them against h with fitted slopes.
extends: paper_regulation.yaml
name: discretization_sweep
description: Chattering against the step h for sign, sat, tanh and implicit switching, proposed and linear SMC.

time: {start: 0.0, stop: 10.0, step: 0.001}

signals:
  disturbance: {type: sine, amplitude: 2.0e-5, frequency: 1.0}

connections:
  - plant.theta_t -> observer.y1
  - plant.theta_c -> observer.y2
  - plant.tau_cmd -> observer.u
  - observer.theta_hat -> controller.theta
  - observer.dtheta_hat -> controller.dtheta
  - observer.p1_hat -> controller.p1
  - observer.dp1_hat -> controller.dp1
  - theta_d -> controller.theta_d
  - controller.tau -> plant.tau
  - disturbance -> plant.tau_d

record: {signals: [plant.theta_t, controller.tau, controller.s3]}

metrics:
  step:
    tip: {signal: plant.theta_t, target: theta_d}
  control: {signal: controller.tau}
  observer: null
  chattering:
    surface: {signal: controller.s3, highpass: 20.0, start: 5.0}
    torque: {signal: controller.tau, highpass: 20.0, start: 5.0}
    tip: {signal: plant.theta_t, target: theta_d, highpass: 20.0, start: 5.0}

plots: []

variants:
  proposed:
    slaves.controller.parameters.eta: 0.1
  smc_canonical:
    slaves.controller:
      type: python
      class: controllers.smc:LinearSMC
      parameters: {surface: canonical, poles: [-2.0, -2.5, -3.0], k: 0.5, lam: 5.0, switching: sign}
    record: {signals: [plant.theta_t, controller.tau, controller.s]}
    metrics.chattering.surface.signal: controller.s

sweep:
  mode: grid
  parameters:
    time.step: {values: [1.0e-4, 2.0e-4, 5.0e-4, 1.0e-3, 2.0e-3, 5.0e-3]}
    slaves.controller.parameters.switching: {values: [sign, sat, tanh, implicit]}
  plots:
    metrics: [chattering.surface.amplitude, chattering.torque.tv_rate]
    scaling:
      x: time.step
      group: [slaves.controller.parameters.switching]
      fit: [chattering.surface.amplitude, chattering.torque.tv_rate, chattering.tip.ptp]
      plain: [tip.settling_time]
