# The paper's main simulation (scenarios/paper_regulation.yaml) with the observer and the controller
# compiled from C: builtin:FixedTimeObserver and builtin:NestedTerminalSMC take the Python slaves'
# parameters and give their numbers (docs/compiled.md). All three slaves are FMUs.
name: paper_regulation_compiled
description: Observer-based fixed-time nested SMC compiled from C, paper preset, theta_d = pi/4, h = 1 ms, 10 s.

time: {start: 0.0, stop: 10.0, step: 0.001}

model:              # resolved into the plant FMU's parameters and the controllers' design model
  preset: paper
  modes: 2
  zeta: 0.01

slaves:
  plant:
    type: fmu
    fmu: builtin:SLFMPlant
  observer:
    type: fmu
    fmu: builtin:FixedTimeObserver
    parameters:
      gain_design: kalman
      process_noise: [1.0e+2, 1.0e+2, 1.0e+2, 1.0e+10]
      measurement_noise: [1.0, 1.0e+4]   # trust theta_c less: the second mode pollutes it most
      k1: 1.0
      k2: 1.0
      mu1: 0.5
      mu2: 1.5
      e_clip: 1000.0
      substeps: 1          # the linear part is exact: more sub-steps change nothing measurable
  controller:
    type: fmu
    fmu: builtin:NestedTerminalSMC
    parameters:
      alpha: [1.0, 1.0, 1.0]
      kappa1: [1.0, 1.0, 1.0]
      kappa2: [0.5, 0.5, 0.5]
      gamma1: 0.6
      gamma2: 1.3
      eps: 0.01
      high_power: smooth
      c1: 3.0
      c2: 0.5
      p: 0.5
      q: 1.5
      eta: 0.05
      switching: sat
      width: 0.05

signals:
  theta_d: {type: constant, value: 0.7853981633974483}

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

record:
  signals: all

metrics:
  step:
    tip: {signal: plant.theta_t, target: 0.7853981633974483}
    joint: {signal: plant.theta_c, target: 0.7853981633974483}
  control: {signal: controller.tau}
  observer:
    estimate: [observer.theta_hat, observer.dtheta_hat, observer.p1_hat, observer.dp1_hat]
    truth: [plant.theta, plant.dtheta, plant.p1, plant.dp1]
    band: 0.02
  band: 0.02          # settling band, fraction of the step
  abs_band: 0.01      # absolute band (rad) for abs_band_time
  steady_window: 1.0  # steady state: RMS error over the last second

plots:
  - {name: outputs, title: "Tip and joint angle (paper Fig. 2)", signals: [plant.theta_t, plant.theta_c]}
  - name: states
    title: "States of the system, first mode (paper Fig. 3)"
    signals: [plant.theta, plant.dtheta, plant.p1, plant.dp1]
  - name: estimates
    title: "States against observer estimates (paper Fig. 4)"
    signals:
      - [plant.theta, observer.theta_hat]
      - [plant.dtheta, observer.dtheta_hat]
      - [plant.p1, observer.p1_hat]
      - [plant.dp1, observer.dp1_hat]
  - name: sliding
    title: "Sliding variables (paper Fig. 5)"
    signals: [controller.s0, controller.s1, controller.s2, controller.s3]
  - name: two_mode_states
    title: "Two-mode plant states (paper Fig. 6)"
    signals: [plant.theta, plant.dtheta, plant.p1, plant.dp1, plant.p2, plant.dp2]
  - {name: control, title: "Control input (paper Fig. 8)", signals: [controller.tau]}
