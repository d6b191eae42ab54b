# broken on purpose: tests/test_broken_scenarios.py
# key: algorithm
# expect: expected one of gauss-seidel, jacobi, found str 'gauss_seidel'; did you mean 'gauss-seidel'\?
time: {start: 0.0, stop: 1.0, step: 0.001}
algorithm: gauss_seidel   # <- error
slaves:
  plant: {type: fmu, fmu: "builtin:SLFMPlant"}
