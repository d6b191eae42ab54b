# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.ctrl.class
# expect: is not a subclass of orchestrator.slaves.python.PythonSlave
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  ctrl:
    type: python
    class: controllers.surfaces:SurfaceGains   # <- error
