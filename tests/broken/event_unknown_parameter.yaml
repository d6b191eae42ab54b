# broken on purpose: tests/test_broken_scenarios.py
# key: events[0].set.plant.Jt
# expect: no parameter 'plant.Jt'; did you mean 'plant.J_t'\?
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
events:
  - time: 0.5
    set:
      plant.Jt: 0.2   # <- error
