# broken on purpose: tests/test_broken_scenarios.py
# key: time.step
# expect: \(stop - start\) / step = 500000\.4 is not a whole number of steps
time:
  stop: 500.0004
  step: 0.001   # <- error
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
