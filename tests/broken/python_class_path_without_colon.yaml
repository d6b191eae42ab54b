# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.ctrl.class
# expect: expected 'package.module:Class' \(dotted Python names, no relative import\), found 'controllers.pd.JointPD'
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  ctrl:
    type: python
    class: controllers.pd.JointPD   # <- error
