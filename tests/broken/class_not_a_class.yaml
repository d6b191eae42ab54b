# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.c.class
# expect: controllers.pd:math is not a subclass of orchestrator.slaves.python.PythonSlave
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  c:
    type: python
    class: 'controllers.pd:math'   # <- error
