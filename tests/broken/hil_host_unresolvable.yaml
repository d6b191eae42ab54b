# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.plant.hil.address
# expect: cannot resolve host 'no-such-rig\.invalid'
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant:
    type: hil
    fmu: builtin:SLFMPlant
    hil:
      address: no-such-rig.invalid:9000   # <- error
