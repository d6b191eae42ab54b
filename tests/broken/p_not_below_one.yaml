# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.controller.parameters.p
# expect: expected 0 < p < 1 \(eq. 14\), found 1.5
time: {start: 0.0, stop: 1.0, step: 0.001}
model: {preset: paper}
slaves:
  controller:
    type: python
    class: controllers.nntsm:NestedTerminalSMC
    parameters:
      p: 1.5   # <- error
