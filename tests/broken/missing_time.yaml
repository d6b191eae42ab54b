# broken on purpose: tests/test_broken_scenarios.py
# key: time
# expect: is required
slaves:   # <- error
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
