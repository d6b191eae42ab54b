# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.c.class
# expect: orchestrator.slaves.python:PythonSlave is abstract: it does not implement output\(\)
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  c:
    type: python
    class: 'orchestrator.slaves.python:PythonSlave'   # <- error
