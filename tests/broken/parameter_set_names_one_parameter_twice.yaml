# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.plant.parameters_from
# expect: twice\.ssv: J_t is given twice, as 0\.2 and as 0\.3
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant:
    type: fmu
    fmu: builtin:SLFMPlant
    parameters_from: data/twice.ssv   # <- error
