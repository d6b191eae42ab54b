# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.controller.parameters.switching
# expect: expected one of sign, sat, tanh, implicit, found 'saturation'
time: {start: 0.0, stop: 1.0, step: 0.001}
model: {preset: paper}
slaves:
  controller:
    type: python
    class: controllers.nntsm:NestedTerminalSMC
    parameters:
      switching: saturation   # <- error
