# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.controller.parameters.q
# expect: expected q > 1 \(eq. 14\), found 0.5
time: {start: 0.0, stop: 1.0, step: 0.001}
model: {preset: paper}
slaves:
  controller:
    type: python
    class: controllers.nntsm:NestedTerminalSMC
    parameters:
      q: 0.5   # <- error
