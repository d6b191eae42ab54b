# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.plant.hil.emulator.latency_ms
# expect: expected a number, found str 'short'
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant:
    type: hil
    fmu: builtin:SLFMPlant
    hil:
      emulator:
        latency_ms: short   # <- error
