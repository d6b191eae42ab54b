# broken on purpose: tests/test_broken_scenarios.py
# key: limits.max_steps
# expect: expected a number > 0, found int 0
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
limits:
  max_steps: 0   # <- error
