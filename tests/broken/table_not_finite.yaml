# broken on purpose: tests/test_broken_scenarios.py
# key: signals.sp.file
# expect: not_finite\.csv:3: expected finite numbers, found \['0\.1', 'nan'\]
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
signals:
  sp:
    type: table
    file: data/not_finite.csv   # <- error
