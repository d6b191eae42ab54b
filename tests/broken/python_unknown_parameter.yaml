# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.controller.parameters.alpah
# expect: NestedTerminalSMC has no parameter 'alpah'; did you mean 'alpha'\?
time: {start: 0.0, stop: 1.0, step: 0.001}
model: {preset: paper}
slaves:
  controller:
    type: python
    class: controllers.nntsm:NestedTerminalSMC
    parameters:
      alpah: [1.0, 1.0, 1.0]   # <- error
