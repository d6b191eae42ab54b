# broken on purpose: tests/test_broken_scenarios.py
# key: signals.sp.file
# expect: text\.csv:3: expected numbers in columns 1 and 2, found \['0\.2', 'high'\]
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
signals:
  sp:
    type: table
    file: data/text.csv   # <- error
