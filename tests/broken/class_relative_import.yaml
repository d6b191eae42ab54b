# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.c.class
# expect: no relative import\), found '\.\.pd:JointPD'
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  c:
    type: python
    class: '..pd:JointPD'   # <- error
