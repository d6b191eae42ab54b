# broken on purpose: tests/test_broken_scenarios.py
# key: variants.other.extends
# expect: has no effect here: extends and variants are read before any override
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
variants:
  other:
    extends: paper_regulation.yaml   # <- error
