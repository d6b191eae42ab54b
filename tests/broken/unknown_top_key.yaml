# broken on purpose: tests/test_broken_scenarios.py
# key: slavse
# expect: unknown key 'slavse'; did you mean 'slaves'\?
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves: {}
slavse:   # <- error
  plant: {type: fmu}
