# broken on purpose: tests/test_broken_scenarios.py
# key: time.step
# expect: expected a number > 0, found str 'fast'
time:
  stop: 1.0
  step: fast   # <- error
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
