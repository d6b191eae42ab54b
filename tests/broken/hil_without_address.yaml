# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.plant.hil
# expect: a slave of type hil needs hil.address \(HOST:PORT of the rig\) or hil.emulator
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant:   # <- error
    type: hil
