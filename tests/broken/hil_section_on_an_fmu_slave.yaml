# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.plant.hil
# expect: has no effect on a slave of type fmu; only on type hil
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant:
    type: fmu
    fmu: builtin:SLFMPlant
    hil: {address: '127.0.0.1:9000'}   # <- error
