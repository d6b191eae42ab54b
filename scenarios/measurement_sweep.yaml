# What a real sensor does to the paper's loop: white noise, encoder quantization and a measurement
# delay on both measured angles (theta_t and theta_c), at h = 1 ms, with the paper's boundary layer
# (sat) and with implicit switching. Measured: the tip error in steady state (RMS over the last
# second, and its peak-to-peak from t = 5 s) and the torque's chattering. The Quanser rig's encoder
# has 4096 counts per revolution (1.53 mrad); its tip comes from a strain gauge, here modelled as
# noise plus the same quantization.
extends: paper_regulation.yaml
name: measurement_sweep
description: Noise x encoder quantization x measurement delay at h = 1 ms; steady-state tip error and chattering.

slaves:
  tip_sensor:
    type: python
    class: orchestrator.slaves.effects:Sensor
    parameters: {noise_std: 0.0, counts: 0, delay_steps: 0, seed: 1}
  joint_sensor:
    type: python
    class: orchestrator.slaves.effects:Sensor
    parameters: {noise_std: 0.0, counts: 0, delay_steps: 0, seed: 2}

connections:
  - plant.theta_t -> tip_sensor.u
  - plant.theta_c -> joint_sensor.u
  - tip_sensor.y -> observer.y1
  - joint_sensor.y -> observer.y2
  - plant.tau_cmd -> observer.u
  - observer.theta_hat -> controller.theta
  - observer.dtheta_hat -> controller.dtheta
  - observer.p1_hat -> controller.p1
  - observer.dp1_hat -> controller.dp1
  - theta_d -> controller.theta_d
  - controller.tau -> plant.tau

record: {signals: [plant.theta_t, controller.tau, tip_sensor.y]}

metrics:
  step:
    tip: {signal: plant.theta_t, target: theta_d}
  control: {signal: controller.tau}
  observer: null
  chattering:
    torque: {signal: controller.tau, highpass: 20.0, start: 5.0}
    tip: {signal: plant.theta_t, target: theta_d, highpass: 20.0, start: 5.0}

plots: []

variants:
  sat: {}
  implicit:
    slaves.controller.parameters.switching: implicit

sweep:
  mode: grid
  parameters:
    slaves.tip_sensor.parameters.noise_std:
      values: [0.0, 1.0e-5, 1.0e-4, 1.0e-3]
      also: [slaves.joint_sensor.parameters.noise_std]
    slaves.tip_sensor.parameters.counts:
      values: [0, 16384, 4096, 1024]
      also: [slaves.joint_sensor.parameters.counts]
    slaves.tip_sensor.parameters.delay_steps:
      values: [0, 1, 2]
      also: [slaves.joint_sensor.parameters.delay_steps]
  plots:
    metrics: [tip.steady_state_rms, chattering.tip.ptp, chattering.torque.hp_rms]
