# broken on purpose: tests/test_broken_scenarios.py
# key: signals.sp.file
# expect: header_only\.csv needs a header line and at least one row of numbers; it has only a header
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
signals:
  sp:
    type: table
    file: data/header_only.csv   # <- error
