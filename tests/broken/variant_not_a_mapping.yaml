# broken on purpose: tests/test_broken_scenarios.py
# key: variants.fast
# expect: expected a mapping of overrides, found str 'quick'
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
variants:
  fast: quick   # <- error
