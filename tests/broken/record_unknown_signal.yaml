# broken on purpose: tests/test_broken_scenarios.py
# key: record.signals[1]
# expect: plant has no input or output 'tip'
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
record:
  signals:
    - plant.theta_t
    - plant.tip   # <- error
