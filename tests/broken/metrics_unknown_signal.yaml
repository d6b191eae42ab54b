# broken on purpose: tests/test_broken_scenarios.py
# key: metrics.step.tip.signal
# expect: no slave or signal named 'plnt'; did you mean 'plant'\?
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
metrics:
  step:
    tip:
      signal: plnt.theta_t   # <- error
