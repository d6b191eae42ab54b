# broken on purpose: tests/test_broken_scenarios.py
# key: signals.sp.file
# expect: cannot read table .*data: not a regular file
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
signals:
  sp:
    type: table
    file: data   # <- error
