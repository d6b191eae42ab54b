# broken on purpose: tests/test_broken_scenarios.py
# key: signals.sp.after
# expect: is required
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
signals:
  sp:   # <- error
    type: step
    time: 0.5
