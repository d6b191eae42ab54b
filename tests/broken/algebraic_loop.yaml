# broken on purpose: tests/test_broken_scenarios.py
# key: connections
# expect: algebraic loop: a.y -> b.u, b.y -> a.u
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  a: {type: python, class: "mock_slaves:Gain"}
  b: {type: python, class: "mock_slaves:Gain"}
connections:   # <- error
  - a.y -> b.u
  - b.y -> a.u
