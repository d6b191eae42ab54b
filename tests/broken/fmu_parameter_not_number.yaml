# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.plant.parameters.J_t
# expect: expected a number, found str 'heavy'
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant:
    type: fmu
    fmu: builtin:SLFMPlant
    parameters:
      J_t: heavy   # <- error
