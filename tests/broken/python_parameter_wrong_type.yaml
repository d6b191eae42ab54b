# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.controller.parameters.gamma1
# expect: expected a number, found str 'fast'
time: {start: 0.0, stop: 1.0, step: 0.001}
model: {preset: paper}
slaves:
  controller:
    type: python
    class: controllers.nntsm:NestedTerminalSMC
    parameters:
      gamma1: fast   # <- error
