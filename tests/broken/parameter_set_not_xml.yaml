# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.plant.parameters_from
# expect: not_xml\.ssv is not a valid SSP parameter set
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant:
    type: fmu
    fmu: builtin:SLFMPlant
    parameters_from: data/not_xml.ssv   # <- error
