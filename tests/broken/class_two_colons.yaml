# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.c.class
# expect: found 'controllers:pd:JointPD'
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  c:
    type: python
    class: 'controllers:pd:JointPD'   # <- error
