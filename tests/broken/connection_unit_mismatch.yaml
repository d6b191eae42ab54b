# broken on purpose: tests/test_broken_scenarios.py
# key: connections[0]
# expect: unit mismatch: plant.theta_t is in rad but controller.dtheta expects rad/s
time: {start: 0.0, stop: 1.0, step: 0.001}
model: {preset: paper}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
  observer: {type: python, class: "controllers.observer:FixedTimeObserver"}
  controller: {type: python, class: "controllers.nntsm:NestedTerminalSMC"}
signals:
  theta_d: {type: constant, value: 0.5}
connections:
  - plant.theta_t -> controller.dtheta   # <- error
