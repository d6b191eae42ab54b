# broken on purpose: tests/test_broken_scenarios.py
# key: time.step
# expect: expected a number > 0, found str '2020-01-01'
time:
  stop: 1.0
  step: 2020-01-01   # <- error
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
