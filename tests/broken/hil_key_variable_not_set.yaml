# broken on purpose: tests/test_broken_scenarios.py
# key: slaves.plant.hil.key_env
# expect: the environment variable SLFM_BROKEN_NO_SUCH_KEY is not set
time: {start: 0.0, stop: 1.0, step: 0.001}
slaves:
  plant:
    type: hil
    fmu: builtin:SLFMPlant
    hil:
      emulator: {}
      key_env: SLFM_BROKEN_NO_SUCH_KEY   # <- error
