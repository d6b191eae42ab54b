# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.observer.parameters.mu2
# expect: expected mu2 > 1 \(eq. 24\), found 1$
time: {start: 0.0, stop: 1.0, step: 0.001}
model: {preset: paper}
slaves:
  observer:
    type: python
    class: controllers.observer:FixedTimeObserver
    parameters:
      mu2: 1.0   # <- error
