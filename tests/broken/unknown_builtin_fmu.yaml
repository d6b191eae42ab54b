# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.plant.fmu
# expect: unknown built-in FMU 'builtin:Plant'
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant:
    type: fmu
    fmu: builtin:Plant   # <- error
