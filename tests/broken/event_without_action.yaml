# broken on purpose: tests/test_broken_scenarios.py
# key: events[0]
# expect: an event needs exactly one of 'set', 'fault' or 'tick'
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
events:
  - time: 0.5   # <- error
    note: nothing to do
