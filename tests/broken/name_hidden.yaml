# broken on purpose: tests/test_broken_scenarios.py
# key: name
# expect: not starting with '\.' or '-'\), found str '\.hidden'
name: .hidden   # <- error
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
