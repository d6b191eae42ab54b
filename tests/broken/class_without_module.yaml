# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.c.class
# expect: expected 'package.module:Class' .*found ':PD'
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  c:
    type: python
    class: ':PD'   # <- error
