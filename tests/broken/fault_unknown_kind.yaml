# broken on purpose: tests/test_broken_scenarios.py
# key: events[0].fault.kind
# expect: expected one of bias, gain, stuck, noise, dropout, found str 'drift'
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
events:
  - time: 0.5
    fault:
      target: plant.theta_t
      kind: drift   # <- error
