# The observer runs beside a state-feedback loop: the controller uses the plant's own states, so the
# plant trajectory does not depend on the observer, and its initial error can be set freely.
extends: ../../scenarios/paper_regulation.yaml
name: observer_alongside
time: {stop: 6.0, step: 0.001}
connections:
  - plant.theta_t -> observer.y1
  - plant.theta_c -> observer.y2
  - plant.tau_cmd -> observer.u
  - plant.theta -> controller.theta
  - plant.dtheta -> controller.dtheta
  - plant.p1 -> controller.p1
  - plant.dp1 -> controller.dp1
  - theta_d -> controller.theta_d
  - controller.tau -> plant.tau
plots: []
