# broken on purpose: tests/test_broken_scenarios.py
# key: signals.sp.type
# expect: expected one of constant, step, ramp, sine, table, found str 'stepp'; did you mean 'step'\?
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
signals:
  sp:
    type: stepp   # <- error
