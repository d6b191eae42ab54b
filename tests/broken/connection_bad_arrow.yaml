# broken on purpose: tests/test_broken_scenarios.py
# key: connections[0]
# expect: expected 'slave.output -> slave.input', found 'plant.theta_t => observer.y1'
time: {start: 0.0, stop: 1.0, step: 0.001}
model: {preset: paper}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
  observer: {type: python, class: "controllers.observer:FixedTimeObserver"}
  controller: {type: python, class: "controllers.nntsm:NestedTerminalSMC"}
signals:
  theta_d: {type: constant, value: 0.5}
connections:
  - plant.theta_t => observer.y1   # <- error
