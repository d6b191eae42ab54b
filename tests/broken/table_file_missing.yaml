# broken on purpose: tests/test_broken_scenarios.py
# key: signals.sp.file
# expect: table file .*missing\.csv does not exist
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
signals:
  sp:
    type: table
    file: missing.csv   # <- error
