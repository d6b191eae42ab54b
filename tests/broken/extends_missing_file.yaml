# broken on purpose: tests/test_broken_scenarios.py
# key: extends
# expect: cannot read scenario file .*nowhere\.yaml
extends: nowhere.yaml   # <- error
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
