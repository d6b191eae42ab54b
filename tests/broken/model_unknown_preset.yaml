# broken on purpose: tests/test_broken_scenarios.py
# key: model.preset
# expect: expected one of paper, physical, quanser, found str 'papr'; did you mean 'paper'\?
time: {start: 0.0, stop: 1.0, step: 0.001}
model:
  preset: papr   # <- error
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
