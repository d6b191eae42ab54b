# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.plant.hil.bind
# expect: 192\.0\.2\.1 \(192\.0\.2\.1\) is not an address of this machine
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant:
    type: hil
    fmu: builtin:SLFMPlant
    hil:
      address: 127.0.0.1:9000
      bind: 192.0.2.1:0   # <- error
