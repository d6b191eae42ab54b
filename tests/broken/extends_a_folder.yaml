# broken on purpose: tests/test_broken_scenarios.py
# key: extends
# expect: cannot read scenario file .*broken/data: not a regular file
extends: data   # <- error
time: {start: 0.0, stop: 1.0, step: 0.001}
