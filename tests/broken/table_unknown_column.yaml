# broken on purpose: tests/test_broken_scenarios.py
# key: signals.sp.column
# expect: decreasing\.csv has no column 'tip' \(columns: time, theta\)
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
signals:
  sp:
    type: table
    file: data/decreasing.csv
    column: tip   # <- error
