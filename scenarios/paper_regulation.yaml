# The paper's main simulation (section 5): tip regulation of the two-mode flexible link to pi/4
# with the observer-based nested non-singular terminal sliding-mode controller.
#
# Assumptions (the paper does not state them): mode 2 from the beam physics of Table 1
# (omega2 = 55.88 rad/s, dphi2(0) = 14.68, phi2(l) = 2.327); damping zeta = 0.01 on both modes;
# sgn(s3) replaced by a saturation with a 0.05 boundary layer; the high-power term smoothed like
# phi_eps; gains in scaled canonical units (rad, s), see docs/controllers.md.
name: paper_regulation
description: Observer-based fixed-time nested SMC, paper preset, theta_d = pi/4, h = 1 ms, 10 s.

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
    type: python
    class: controllers.observer:FixedTimeObserver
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
    type: python
    class: controllers.nntsm:NestedTerminalSMC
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
