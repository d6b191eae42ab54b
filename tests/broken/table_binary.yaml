# broken on purpose: tests/test_broken_scenarios.py
# key: signals.sp.file
# expect: binary\.csv is not a text file \(byte \d+ is not UTF-8\): expected CSV
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
signals:
  sp:
    type: table
    file: data/binary.csv   # <- error
