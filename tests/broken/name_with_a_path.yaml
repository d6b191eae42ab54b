# broken on purpose: tests/test_broken_scenarios.py
# key: name
# expect: expected a name of letters, digits, '_', '\.', '\+' and '-' .*found str '\.\./\.\./escape'
name: ../../escape   # <- error
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
