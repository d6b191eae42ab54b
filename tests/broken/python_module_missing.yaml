# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.ctrl.class
# expect: cannot import module 'controllers.nope'
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  ctrl:
    type: python
    class: controllers.nope:JointPD   # <- error
