# broken on purpose: tests/test_broken_scenarios.py
# key: time.step
# expect: \(stop - start\) / step = 333.333333333 is not a whole number of steps
time:
  stop: 1.0
  step: 0.003   # <- error
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
