# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.plant.fmu
# expect: is not a readable FMU
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant:
    type: fmu
    fmu: fmu_not_an_fmu.yaml   # <- error
