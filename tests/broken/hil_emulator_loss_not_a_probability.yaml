# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.plant.hil.emulator.loss
# expect: --loss: expected a probability from 0 to 1, found 1\.5
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant:
    type: hil
    fmu: builtin:SLFMPlant
    hil:
      emulator:
        loss: 1.5   # <- error
