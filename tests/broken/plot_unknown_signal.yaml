# broken on purpose: tests/test_broken_scenarios.py
# key: plots[0].signals[0]
# expect: plant has no input or output 'angle'
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
plots:
  - name: bad
    signals:
      - plant.angle   # <- error
