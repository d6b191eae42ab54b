# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.observer.parameters.mu1
# expect: expected 0 < mu1 < 1 \(eq. 24\), found 1.5
time: {start: 0.0, stop: 1.0, step: 0.001}
model: {preset: paper}
slaves:
  observer:
    type: python
    class: controllers.observer:FixedTimeObserver
    parameters:
      mu1: 1.5   # <- error
