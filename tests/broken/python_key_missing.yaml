# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.ctrl.type
# expect: a slave of type python needs a key 'class'
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  ctrl:
    type: python   # <- error
