# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.ctrl.class
# expect: module 'controllers.pd' has no class 'PD' \(it has JointPD
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  ctrl:
    type: python
    class: controllers.pd:PD   # <- error
