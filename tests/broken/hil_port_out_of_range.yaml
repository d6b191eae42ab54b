# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.plant.hil.address
# expect: expected HOST:PORT with a port from 0 to 65535, found '127\.0\.0\.1:99999'
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant:
    type: hil
    fmu: builtin:SLFMPlant
    hil:
      address: 127.0.0.1:99999   # <- error
