# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.plant.step_multiple
# expect: expected an integer >= 1, found int 0
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant:
    type: fmu
    fmu: builtin:SLFMPlant
    step_multiple: 0   # <- error
