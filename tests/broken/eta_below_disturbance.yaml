# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.controller.parameters.eta
# expect: expected eta > disturbance_bound = 0.2, found 0.1
time: {start: 0.0, stop: 1.0, step: 0.001}
model: {preset: paper}
slaves:
  controller:
    type: python
    class: controllers.nntsm:NestedTerminalSMC
    parameters:
      disturbance_bound: 0.2
      eta: 0.1   # <- error
