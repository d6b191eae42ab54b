# broken on purpose: tests/test_broken_scenarios.py
# key: variants.other.variants.third.time.stop
# expect: has no effect here
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
variants:
  other:
    variants.third.time.stop: 2.0   # <- error
