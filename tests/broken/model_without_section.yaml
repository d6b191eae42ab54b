# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.controller.parameters.model
# expect: is required
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  controller:
    type: python
    class: controllers.nntsm:NestedTerminalSMC
    parameters: {}   # <- error
