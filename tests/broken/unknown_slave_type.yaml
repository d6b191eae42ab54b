# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.plant.type
# expect: expected one of fmu, python, hil, dcp, found str 'fmi'; did you mean 'fmu'\?
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant:
    type: fmi   # <- error
