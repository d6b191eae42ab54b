# broken on purpose: tests/test_broken_scenarios.py
# key: signals.plant
# expect: a signal cannot have the name of slave 'plant'
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
signals:
  plant:   # <- error
    type: constant
    value: 1.0
