# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.controller.parameters.gamma2
# expect: expected gamma2 >= 3 with high_power: exact
time: {start: 0.0, stop: 1.0, step: 0.001}
model: {preset: paper}
slaves:
  controller:
    type: python
    class: controllers.nntsm:NestedTerminalSMC
    parameters:
      high_power: exact
      gamma2: 1.5   # <- error
