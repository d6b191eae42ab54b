# broken on purpose: tests/test_broken_scenarios.py
# key: signals.sp.amplitud
# expect: Sine has no parameter 'amplitud'; did you mean 'amplitude'\?
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
signals:
  sp:
    type: sine
    amplitude: 1.0
    frequency: 2.0
    amplitud: 2.0   # <- error
