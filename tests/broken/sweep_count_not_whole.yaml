# broken on purpose: tests/test_broken_scenarios.py
# key: sweep.parameters.slaves.plant.parameters.tau_max.linspace
# expect: expected a whole count >= 1, found 2\.5
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
sweep:
  parameters:
    slaves.plant.parameters.tau_max:
      linspace: [0.1, 1.0, 2.5]   # <- error
