# broken on purpose: tests/test_broken_scenarios.py
# key: metrics.step.control
# expect: expected a name other than control, observer, chattering, run
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
metrics:
  step:
    control: {signal: plant.theta, target: 0.5}   # <- error
