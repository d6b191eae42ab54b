# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.controller.parameters.alpah
# expect: has no parameter 'alpah'
time: {start: 0.0, stop: 1.0, step: 0.001}
model: {preset: paper}
slaves:
  controller: {type: python, class: "controllers.nntsm:NestedTerminalSMC"}
variants:
  fast:
    slaves.controller.parameters.alpah: [2.0, 2.0, 2.0]   # <- error
