# broken on purpose: tests/test_broken_scenarios.py
# key: record.decimation
# expect: expected an integer >= 1 \(of magnitude at most 2\^63\), found int 9{30}
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
record:
  decimation: 999999999999999999999999999999   # <- error
