# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.plant.fmu
# expect: FMU file .*no_such\.fmu does not exist
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant:
    type: fmu
    fmu: no_such.fmu   # <- error
