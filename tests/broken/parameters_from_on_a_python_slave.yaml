# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.c.parameters_from
# expect: has no effect on a slave of type python; only on type fmu or hil
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  c:
    type: python
    class: 'controllers.pd:JointPD'
    parameters_from: data/plant.ssv   # <- error
