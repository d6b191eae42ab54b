# broken on purpose: tests/test_broken_scenarios.py
# key: limits.max_step
# expect: unknown key 'max_step'; did you mean 'max_steps'\?
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
limits:
  max_step: 10   # <- error
