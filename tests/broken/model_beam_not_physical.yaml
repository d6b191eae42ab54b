# broken on purpose: tests/test_broken_scenarios.py
# key: model
# expect: beam parameter EI = -1.0 is invalid: expected a finite value > 0
time: {start: 0.0, stop: 1.0, step: 0.001}
model:   # <- error
  preset: physical
  beam: {EI: -1.0}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
