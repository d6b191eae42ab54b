# The paper regulation against a rig over the HIL protocol. The only change from
# paper_regulation.yaml is the plant's type (fmu -> hil) and its hil section. Here the rig is the
# emulator (`slfm hil-emulator`), which the bridge starts on a free loopback port and stops at the
# end; for a real rig, drop `emulator:` and give its real-time target's address instead:
#     hil: {address: 192.168.1.20:9001, bind: 192.168.1.10:0}
# Real-time pacing switches on by itself when a slave is hil.
extends: paper_regulation.yaml
name: hil_loopback
description: Paper regulation at 1 kHz against the HIL emulator over UDP on loopback.

slaves:
  plant:
    type: hil
    fmu: builtin:SLFMPlant   # the interface the rig offers: the plant FMU's variables
    hil:
      emulator: {rate: 1000}
      configure_timeout: 2.0
      watchdog: {misses: 20, timeout: 0.1}

realtime:
  overrun: skip
  busy_wait_us: 300

record:
  signals: [plant.theta_t, plant.theta_c, plant.theta, plant.p1, plant.tau_applied, controller.tau,
            observer.theta_hat]
plots:
  - {name: outputs, title: "Tip and joint angle over the HIL link", signals: [plant.theta_t, plant.theta_c]}
  - {name: control, title: "Control input", signals: [controller.tau]}
