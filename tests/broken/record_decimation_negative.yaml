# broken on purpose: tests/test_broken_scenarios.py
# key: record.decimation
# expect: expected an integer >= 1, found int -2
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
record:
  decimation: -2   # <- error
