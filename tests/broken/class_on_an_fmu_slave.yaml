# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.plant.class
# expect: has no effect on a slave of type fmu; only on type python
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant:
    type: fmu
    fmu: builtin:SLFMPlant
    class: 'controllers.pd:JointPD'   # <- error
