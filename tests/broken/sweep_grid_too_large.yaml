# broken on purpose: tests/test_broken_scenarios.py
# key: sweep
# expect: 1e\+15 runs \(samples times variants\); a sweep has at most 1e\+05 .*raise it with limits.max_runs
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
sweep:   # <- error
  parameters:
    slaves.plant.parameters.tau_max: {linspace: [0.1, 1.0, 100000]}
    model.zeta1: {linspace: [0.001, 0.1, 100000]}
    time.stop: {linspace: [1.0, 2.0, 100000]}
