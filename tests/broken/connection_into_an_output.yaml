# broken on purpose: tests/test_broken_scenarios.py
# key: connections[0]
# expect: plant has no input 'theta_t'
time: {start: 0.0, stop: 1.0, step: 0.001}
model: {preset: paper}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
  observer: {type: python, class: "controllers.observer:FixedTimeObserver"}
  controller: {type: python, class: "controllers.nntsm:NestedTerminalSMC"}
signals:
  theta_d: {type: constant, value: 0.5}
connections:
  - controller.tau -> plant.theta_t   # <- error
