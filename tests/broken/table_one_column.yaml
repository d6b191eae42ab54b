# broken on purpose: tests/test_broken_scenarios.py
# key: signals.sp.file
# expect: one_column\.csv has one column \(time\); expected time and a column of values
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
signals:
  sp:
    type: table
    file: data/one_column.csv   # <- error
