# broken on purpose: tests/test_broken_scenarios.py
# key: time.step
# expect: expected a step that fits the run \(stop - start = 1 s\), found 2e\+06
time:
  stop: 1.0
  step: 2e6   # <- error
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
