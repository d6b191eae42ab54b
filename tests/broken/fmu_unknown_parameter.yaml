# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.plant.parameters.Jt
# expect: the FMU has no parameter 'Jt'; did you mean 'J_t'\?
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant:
    type: fmu
    fmu: builtin:SLFMPlant
    parameters:
      Jt: 0.2   # <- error
