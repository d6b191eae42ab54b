# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.plant.type
# expect: a slave of type fmu needs a key 'fmu'
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant:
    type: fmu   # <- error
