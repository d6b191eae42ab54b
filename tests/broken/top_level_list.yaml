# broken on purpose: tests/test_broken_scenarios.py
# key: 
# expect: expected a mapping at the top of the file, found a list
- time   # <- error
- slaves
