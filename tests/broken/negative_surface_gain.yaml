# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.controller.parameters.kappa1
# expect: element -1.0: expected a value > 0, found -1.0
time: {start: 0.0, stop: 1.0, step: 0.001}
model: {preset: paper}
slaves:
  controller:
    type: python
    class: controllers.nntsm:NestedTerminalSMC
    parameters:
      kappa1: [1.0, -1.0, 1.0]   # <- error
