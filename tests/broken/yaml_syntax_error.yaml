# broken on purpose: tests/test_broken_scenarios.py
# key: 
# expect: YAML syntax error
time: {start: 0.0, stop: 1.0, step: 0.001
slaves: {}   # <- error
