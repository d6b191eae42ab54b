# broken on purpose: tests/test_broken_scenarios.py
# key: time.stop
# expect: expected a number \(finite\), found float inf
time:
  stop: .inf   # <- error
  step: 0.001
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
