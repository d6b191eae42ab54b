# broken on purpose: tests/test_broken_scenarios.py
# key: metrics.settled_by
# expect: expected the name of a step metric \(hub\), found str 'tip'
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
metrics:
  step:
    hub: {signal: plant.theta, target: 0.5}
  settled_by: tip   # <- error
