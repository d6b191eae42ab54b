# broken on purpose: tests/test_broken_scenarios.py
# key: events[0].fault.target
# expect: no output 'plant.tau'
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
events:
  - time: 0.5
    fault:
      target: plant.tau   # <- error
      kind: bias
