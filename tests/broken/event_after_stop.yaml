# broken on purpose: tests/test_broken_scenarios.py
# key: events[0].time
# expect: expected a time within \[0, 1\], found 5
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
events:
  - time: 5.0   # <- error
    set: {plant.J_t: 0.2}
