# broken on purpose: tests/test_broken_scenarios.py
# key: model.beam
# expect: a beam is only used with preset: physical
time: {start: 0.0, stop: 1.0, step: 0.001}
model:
  preset: paper
  beam: {EI: 2.0}   # <- error
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
