# The paper's experiment (section 6) in simulation: the Quanser Rotary Flexible Link on the SRV02
# servo, driven by voltage (+-10 V clamp, 4096-count encoder). The controller and the observer are
# the paper's, designed on the rig in modal form (preset: quanser, fmus/quanser.py); a torque-to-
# voltage slave inverts the motor model and compensates friction and back-EMF.
extends: paper_regulation.yaml
name: quanser_regulation
description: Proposed controller on the Quanser Rotary Flexible Link (voltage input), simulation.

model: {preset: quanser, modes: 1, zeta: 0.01}

slaves:
  plant:
    type: fmu
    fmu: builtin:QuanserRFL
  voltage:
    type: python
    class: controllers.quanser:TorqueToVoltage

connections:
  - plant.theta_t -> observer.y1          # encoder + strain gauge
  - plant.theta_c -> observer.y2          # encoder
  - voltage.tau_eff -> observer.u
  - observer.theta_hat -> controller.theta
  - observer.dtheta_hat -> controller.dtheta
  - observer.p1_hat -> controller.p1
  - observer.dp1_hat -> controller.dp1
  - theta_d -> controller.theta_d
  - controller.tau -> voltage.tau
  - observer.dtheta_hat -> voltage.dtheta
  - observer.dp1_hat -> voltage.dp1
  - voltage.V -> plant.V

metrics:
  step:
    tip: {signal: plant.theta_t, target: 0.7853981633974483}
    joint: {signal: plant.theta_c, target: 0.7853981633974483}
  control: {signal: plant.V_applied, limit: 10.0}
  observer: null        # the rig has no modal coordinate to compare the estimate with
  band: 0.02
  abs_band: 0.01
  steady_window: 1.0

plots:
  - {name: outputs, title: "Servo and tip angle", signals: [plant.theta_t, plant.theta_c]}
  - {name: deflection, title: "Link deflection", signals: [plant.alpha, plant.dalpha]}
  - {name: estimates, title: "Tip position, measured and estimated (paper Fig. 10a)", signals: [[plant.theta_t, observer.y1_hat]]}
  - {name: voltage, title: "Motor voltage applied to the SRV02 (paper Fig. 10b)", signals: [plant.V_applied, controller.tau]}
