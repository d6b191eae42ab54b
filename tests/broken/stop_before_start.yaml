# broken on purpose: tests/test_broken_scenarios.py
# key: time.stop
# expect: expected a stop time after start = 2, found 1
time:
  start: 2.0
  stop: 1.0   # <- error
  step: 0.001
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
