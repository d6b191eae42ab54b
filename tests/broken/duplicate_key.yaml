# broken on purpose: tests/test_broken_scenarios.py
# key: 
# expect: duplicate key 'time' \(first given on line 4\)
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
time: {stop: 2.0, step: 0.01}   # <- error
