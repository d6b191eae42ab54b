# broken on purpose: tests/test_broken_scenarios.py
# key: record
# expect: rows of 2 columns need .* in memory; at most 0\.001 MB \(limits.max_record_mb\)
time: {start: 0.0, stop: 10.0, step: 0.001}
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
record:   # <- error
  signals: [plant.theta_t]
limits: {max_record_mb: 0.001}
