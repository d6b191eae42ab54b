# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.controller.parameters.gamma1
# expect: expected 0 < gamma1 < 1 \(Definition 1\), found 1.2
time: {start: 0.0, stop: 1.0, step: 0.001}
model: {preset: paper}
slaves:
  controller:
    type: python
    class: controllers.nntsm:NestedTerminalSMC
    parameters:
      gamma1: 1.2   # <- error
