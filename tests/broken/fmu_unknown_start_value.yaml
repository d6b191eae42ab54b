# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.plant.initial.theta0
# expect: no variable with a start value 'theta0'; did you mean 'theta'\?
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant:
    type: fmu
    fmu: builtin:SLFMPlant
    initial:
      theta0: 0.1   # <- error
