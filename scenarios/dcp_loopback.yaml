# The paper regulation against a DCP 1.0 slave over UDP/IPv4 on loopback. The only change from
# paper_regulation.yaml is the plant's type (fmu -> dcp) and its dcp section. Here the slave is our
# own (`slfm hil-emulator --protocol dcp`), serving the plant FMU; the master starts it on a free
# loopback port, reads the .dcpx it writes, and stops it at the end. For another DCP slave, drop
# `emulator:` (and `fmu:`) and name its description instead:
#     dcp: {description: rig.dcpx, address: 192.168.1.20:8080, bind: 192.168.1.10:0}
# SRT (the default): the slave runs on its own clock, real-time pacing switches on by itself.
# Variant nrt: lock-step (one STC_do_step per communication step), unpaced and deterministic.
extends: paper_regulation.yaml
name: dcp_loopback
description: Paper regulation at 1 kHz against a DCP slave (SRT) over UDP on loopback.

slaves:
  plant:
    type: dcp
    fmu: builtin:SLFMPlant   # the FMU the slave serves (and the interface it offers)
    dcp:
      emulator: {}
      mode: SRT
      configure_timeout: 2.0
      heartbeat: 0.01
      watchdog: {misses: 20, timeout: 0.1}

realtime:
  overrun: skip
  busy_wait_us: 300

record:
  signals: [plant.theta_t, plant.theta_c, plant.theta, plant.p1, controller.tau, observer.theta_hat]
plots:
  - {name: outputs, title: "Tip and joint angle over DCP", signals: [plant.theta_t, plant.theta_c]}
  - {name: control, title: "Control input", signals: [controller.tau]}

variants:
  srt: {}
  nrt:
    slaves.plant.dcp.mode: NRT
  # The pure simulation NRT reproduces byte for byte: the plant as an FMU, with the one connection from
  # a direct-feedthrough output (tau_cmd) delayed by a step, as DCP delivers it (outputs only after a step).
  simulation:
    slaves.plant: {type: fmu, fmu: builtin:SLFMPlant}
    connections:
      - plant.theta_t -> observer.y1
      - plant.theta_c -> observer.y2
      - {from: plant.tau_cmd, to: observer.u, delayed: true}
      - observer.theta_hat -> controller.theta
      - observer.dtheta_hat -> controller.dtheta
      - observer.p1_hat -> controller.p1
      - observer.dp1_hat -> controller.dp1
      - theta_d -> controller.theta_d
      - controller.tau -> plant.tau
