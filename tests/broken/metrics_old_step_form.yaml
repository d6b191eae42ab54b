# broken on purpose: tests/test_broken_scenarios.py
# key: metrics.tip
# expect: step-response metrics are named under metrics.step: write metrics.step.tip: \{signal
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
metrics:
  tip: {signal: plant.theta_t, target: 0.5}   # <- error
