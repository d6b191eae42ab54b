# broken on purpose: tests/test_broken_scenarios.py
# key: sweep
# expect: 1e\+12 runs .* a sweep has at most 1e\+05
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
sweep:   # <- error
  mode: random
  samples: 1000000000000
  parameters:
    slaves.plant.parameters.tau_max: {uniform: [0.1, 1.0]}
