# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.my-plant
# expect: expected a name of letters, digits and '_'
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  my-plant:   # <- error
    type: fmu
    fmu: builtin:SLFMPlant
