# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.plant.hil.emulator.rate
# expect: --rate: expected a rate in Hz from 0\.001 to 100000, found 1e-300
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant:
    type: hil
    fmu: builtin:SLFMPlant
    hil:
      emulator:
        rate: 1.0e-300   # <- error
