# broken on purpose: tests/test_broken_scenarios.py
# key: time.step
# expect: expected a number > 0, found float -0.001
time:
  stop: 1.0
  step: -0.001   # <- error
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
