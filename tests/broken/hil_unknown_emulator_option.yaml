# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.plant.hil.emulator.los
# expect: unknown emulator option 'los'; did you mean 'loss'\?
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant:
    type: hil
    hil:
      emulator:
        los: 0.1   # <- error
