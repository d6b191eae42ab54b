# What a real sensor does to the paper's loop: white noise, encoder quantization and a measurement
# delay, at h = 1 ms, with the paper's boundary layer (sat) and with implicit switching, under two
# measurement models:
# - sat, implicit: each measured angle (theta_t and theta_c) through its own Sensor, noise and
#   quantization on both, independently;
# - rig_sat, rig_implicit: as the Quanser rig measures: the hub angle theta_c by the encoder (counts,
#   no noise), the deflection theta_t - theta_c by a strain gauge (the grid's noise, a converter
#   resolution of 1e-5 rad, assumed: 16 bits over about +-0.33 rad), and the tip angle the observer
#   gets as encoder + gauge (orchestrator.slaves.effects:OffsetSensor, the tip_sensor of these
#   variants). Their joint_sensor still reads theta_c (the grid sets it in every variant) but feeds
#   nothing.
# Measured: the tip error in steady state (RMS over the last second, and its peak-to-peak from
# t = 5 s) and the torque's chattering. The Quanser rig's encoder has 4096 counts per revolution
# (1.53 mrad).
extends: paper_regulation.yaml
name: measurement_sweep
description: Noise x encoder quantization x measurement delay at h = 1 ms, independent quantizers and rig-like sensing; steady-state tip error and chattering.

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
  rig_sat: &rig
    slaves.tip_sensor:
      type: python
      class: orchestrator.slaves.effects:OffsetSensor
      parameters: {noise_std: 0.0, counts: 0, offset_quantum: 1.0e-5, delay_steps: 0, seed: 1}
    connections:
      - plant.theta_t -> tip_sensor.u
      - plant.theta_c -> tip_sensor.base
      - plant.theta_c -> joint_sensor.u
      - tip_sensor.y -> observer.y1
      - tip_sensor.y_base -> observer.y2
      - plant.tau_cmd -> observer.u
      - observer.theta_hat -> controller.theta
      - observer.dtheta_hat -> controller.dtheta
      - observer.p1_hat -> controller.p1
      - observer.dp1_hat -> controller.dp1
      - theta_d -> controller.theta_d
      - controller.tau -> plant.tau
  rig_implicit:
    <<: *rig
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
