# broken on purpose: tests/test_broken_scenarios.py
# key: signals.sp.file
# expect: decreasing\.csv:4: the time column must increase strictly; 0\.1 follows 0\.2
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
signals:
  sp:
    type: table
    file: data/decreasing.csv   # <- error
