# The paper's observer and controller attached to a plant system imported from SSP, by the names of
# its root connectors (bench.torque, bench.tip, ...): what a user does with a system another tool
# built. scenarios/arm_system.ssd holds the flexible link inside a sub-system "arm"; its component
# becomes the slave arm_link. The package's FMU file is not shipped, so system.fmus runs the
# built-in plant in its place (a path to any FMU works the same way).
extends: paper_regulation.yaml
name: ssp_plant_system
description: The paper's controller and observer on a plant system imported from SSP, by connector names.

system:
  ssp: arm_system.ssd
  fmus: {arm_link: "builtin:SLFMPlant"}

slaves:
  plant: null          # the paper's own plant: the SSP system replaces it

connections:
  - bench.tip -> observer.y1
  - bench.joint -> observer.y2
  - bench.command -> observer.u
  - observer.theta_hat -> controller.theta
  - observer.dtheta_hat -> controller.dtheta
  - observer.p1_hat -> controller.p1
  - observer.dp1_hat -> controller.dp1
  - theta_d -> controller.theta_d
  - controller.tau -> bench.torque

metrics:
  step:
    tip: {signal: arm_link.theta_t, target: 0.7853981633974483}
    joint: {signal: arm_link.theta_c, target: 0.7853981633974483}
  observer:
    estimate: [observer.theta_hat, observer.dtheta_hat, observer.p1_hat, observer.dp1_hat]
    truth: [arm_link.theta, arm_link.dtheta, arm_link.p1, arm_link.dp1]

plots:
  - {name: outputs, title: "Tip and joint angle of the imported plant", signals: [arm_link.theta_t, arm_link.theta_c]}
  - {name: control, title: "Control input", signals: [controller.tau]}
