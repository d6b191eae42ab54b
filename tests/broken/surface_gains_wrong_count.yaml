# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.controller.parameters.alpha
# expect: expected 3 values \(one per surface level\), found 2
time: {start: 0.0, stop: 1.0, step: 0.001}
model: {preset: paper}
slaves:
  controller:
    type: python
    class: controllers.nntsm:NestedTerminalSMC
    parameters:
      alpha: [1.0, 1.0]   # <- error
