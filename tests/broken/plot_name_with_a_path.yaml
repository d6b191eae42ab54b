# broken on purpose: tests/test_broken_scenarios.py
# key: plots[0].name
# expect: found str '/tmp/x'
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
plots:
  - name: /tmp/x   # <- error
    signals: [plant.theta_t]
