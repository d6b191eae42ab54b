# broken on purpose: tests/test_broken_scenarios.py
# key: time.stop
# expect: is required \(end time in s\)
time: {step: 0.001}   # <- error
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
