# broken on purpose: tests/test_broken_scenarios.py
# key: time.step
# expect: 1e\+15 steps \(\(stop - start\) / step\); a run has at most 1e\+08 \(estimated .* of computing and .* of recorded rows\); raise it with limits.max_steps
time:
  stop: 1.0
  step: 1e-15   # <- error
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
