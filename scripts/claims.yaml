# The numbers README.md and docs/ publish from runs, each with the command that makes it
# (scripts/claims.py). A claim is one line of a document with {} where its numbers go; each value
# names its command (from), where the number is (key: in metrics.json or, with file:, another JSON
# file; column: and where: one row of sweep.csv, or with reduce: (min, max, median, mean, sum, count)
# the rows that match, where: class: selecting runs by why they did not settle, as summary.json
# counts them (settled, unstable, diverged, ...); signal: and reduce: a recorded signal of a
# one-variant run, reduce: max_abs_diff with against: its largest difference from another run's;
# minus: a second number subtracted; divide: divided by a second number; of: a list of numbers,
# each naming its place, and combine: min, max, mean or sum of them; scale: a factor; percent_of:
# relative to a printed reference; abs: the absolute value, last; default: the value of a key the
# JSON file leaves out, such as a failure class with no member) and how it is printed (format: a
# Python format spec; exponents print as 1.2e-5; nan: the text of a missing value; below: B prints
# '< B' for rounding noise; minus_sign: unicode for U+2212 as a negative number's sign).
commands:
  paper_comparison:
    run: scenarios/paper_comparison.yaml
    speed: fast
  observer_10x:
    run: scenarios/observer_study.yaml
    variant: in_loop_10x
    speed: fast
  physical:
    run: scenarios/physical_regulation.yaml
    speed: fast
  observer_sweep:
    sweep: scenarios/observer_study.yaml
    speed: slow
  fixed_time:
    sweep: scenarios/fixed_time_sweep.yaml
    speed: slow
  reference:
    script: scripts/continuous_reference.py
    args: [--series, design_states]
    output: reference.json
    speed: slow
  ft_observer_100:
    run: scenarios/fixed_time_sweep.yaml
    variant: plant_observer
    set:
    - signals.theta_d.value=100.0
    - record.signals=all
    speed: fast
  ft_states_100:
    run: scenarios/fixed_time_sweep.yaml
    variant: plant_states
    set:
    - signals.theta_d.value=100.0
    - record.signals=all
    speed: fast
  cycle_width:
    run: scenarios/fixed_time_sweep.yaml
    variant: plant_observer
    set:
    - signals.theta_d.value=100.0
    - slaves.controller.parameters.width=0.2
    speed: fast
  cycle_implicit:
    run: scenarios/fixed_time_sweep.yaml
    variant: plant_observer
    set:
    - signals.theta_d.value=100.0
    - slaves.controller.parameters.switching=implicit
    speed: fast
  cycle_one_mode:
    run: scenarios/fixed_time_sweep.yaml
    variant: plant_observer
    set:
    - signals.theta_d.value=100.0
    - model.modes=1
    speed: fast
  cycle_zeta:
    run: scenarios/fixed_time_sweep.yaml
    variant: plant_observer
    set:
    - signals.theta_d.value=100.0
    - model.zeta=0.05
    speed: fast
  cycle_p:
    run: scenarios/fixed_time_sweep.yaml
    variant: plant_observer
    set:
    - signals.theta_d.value=100.0
    - slaves.controller.parameters.p=0.9
    speed: fast
  fixed_time_compiled:
    sweep: scenarios/fixed_time_sweep.yaml
    set:
    - compiled=true
    speed: slow
  montecarlo_compiled:
    sweep: scenarios/robustness_montecarlo.yaml
    set:
    - compiled=true
    speed: slow
  damping:
    sweep: scenarios/damping_sweep.yaml
    speed: slow
  discretization:
    sweep: scenarios/discretization_sweep.yaml
    plots: true  # the slopes are in scaling.csv
    speed: slow
  robust_seed21:
    sweep: scenarios/robustness_montecarlo.yaml
    set:
    - sweep.variants=[robust]
    - sweep.seeds=[21]
    - sweep.samples=250
    speed: slow

  # the measurement study (docs/chattering.md): independent quantizers and rig-like sensing
  measurement:
    sweep: scenarios/measurement_sweep.yaml
    speed: slow
  # the Monte Carlo table of docs/sweeps.md (900 runs, about 12 min on one worker of an idle machine)
  montecarlo:
    sweep: scenarios/robustness_montecarlo.yaml
    speed: slow
  # the discretization study's loop in continuous time (two Radau solves of 10 s)
  discretization_reference:
    script: scripts/discretization_reference.py
    output: reference.json
    speed: slow
  discretization_reference_tight:  # the same at a tenth of the tolerance: the printed digits must not move
    script: scripts/discretization_reference.py
    args: [--rtol, '1e-9']
    output: reference.json
    speed: slow
  discretization_reference_9:  # one boundary layer narrower than the limit's: where the scaling ends
    script: scripts/discretization_reference.py
    args: [--layers, '9']
    output: reference.json
    speed: slow
  # the fixed-time study's other settings in continuous time (docs/sweeps.md)
  reference_plant_states:
    script: scripts/continuous_reference.py
    args: [--series, plant_states]
    output: reference.json
    speed: slow
  reference_plant_observer_far:  # beyond the grid: where Radau stops, at two tolerances
    script: scripts/continuous_reference.py
    args: [--series, plant_observer, --errors, '1e6,1e7', --check]
    output: reference.json
    speed: slow
  reference_plant_observer:  # the whole grid, and again at a tenth of the tolerance
    script: scripts/continuous_reference.py
    args: [--series, plant_observer, --check]
    output: reference.json
    speed: slow
  robust_1000:
    sweep: scenarios/robust_design_study.yaml
    set:
    - sweep.variants=[robust]
    - sweep.seeds=[31,32,33,34,35,36,37,38,39,40]
    speed: slow
  box_10:
    sweep: scenarios/robust_box_10.yaml
    set:
    - sweep.variants=[proposed,robust]
    - sweep.seeds=[61,62,63,64,65]
    - sweep.recheck={}
    speed: slow
  box_15:
    sweep: scenarios/robust_box_15.yaml
    set:
    - sweep.variants=[proposed,robust]
    - sweep.seeds=[61,62,63,64,65]
    - sweep.recheck={}
    speed: slow
  box_20:
    sweep: scenarios/robust_design_study.yaml
    set:
    - sweep.variants=[proposed,robust]
    - sweep.seeds=[61,62,63,64,65]
    - sweep.recheck={}
    speed: slow
  box_25:
    sweep: scenarios/robust_box_25.yaml
    set:
    - sweep.variants=[proposed,robust]
    - sweep.seeds=[61,62,63,64,65]
    - sweep.recheck={}
    speed: slow
  box_30:
    sweep: scenarios/robust_box_30.yaml
    set:
    - sweep.variants=[proposed,robust]
    - sweep.seeds=[61,62,63,64,65]
    - sweep.recheck={}
    speed: slow
  physical_draws:
    sweep: scenarios/robust_physical_study.yaml
    speed: slow
  physical_modal:
    sweep: scenarios/robust_physical_modal.yaml
    set:
    - sweep.recheck={}
    speed: slow
  robust_failures:
    script: scripts/robust_failures.py
    output: failures.json
    speed: slow
  # ---- numbers the documents quote from the model, the design and single runs (audit)
  model_numbers: {script: scripts/model_numbers.py, output: model.json, speed: fast}
  proposed_nominal:
    run: scenarios/robustness_montecarlo.yaml
    variant: proposed
    set: [signals.disturbance.amplitude=0.0]
    speed: fast
  robust_nominal:
    run: scenarios/robustness_montecarlo.yaml
    variant: robust
    set: [signals.disturbance.amplitude=0.0]
    speed: fast
  proposed_rhp:
    run: scenarios/robustness_montecarlo.yaml
    variant: proposed
    set: [slaves.plant.parameters.J_t=0.2024, slaves.plant.parameters.dphi1_0=39.382079999999995, signals.disturbance.amplitude=0.0, time.stop=12.0]
    speed: fast
  robust_rhp:
    run: scenarios/robustness_montecarlo.yaml
    variant: robust
    set: [slaves.plant.parameters.J_t=0.2024, slaves.plant.parameters.dphi1_0=39.382079999999995, signals.disturbance.amplitude=0.0, time.stop=12.0]
    speed: fast
  montecarlo_2026:
    sweep: scenarios/robustness_montecarlo.yaml
    set: ['sweep.variants=[proposed]', 'sweep.seeds=[2026]']
    speed: slow
  montecarlo_2026_eta: {sweep: scenarios/robustness_default_eta.yaml, speed: slow}
  quanser: {run: scenarios/quanser_regulation.yaml, speed: fast}
  compiled_sampled:
    run: scenarios/paper_regulation_compiled.yaml
    set: [slaves.controller.sample=0.004]
    speed: fast
  compiled_gauss_seidel: {run: scenarios/paper_regulation_compiled.yaml, speed: fast}
  compiled_jacobi:
    run: scenarios/paper_regulation_compiled.yaml
    set: [algorithm=jacobi, slaves.plant.initial.tau=0.011494164209479707]
    speed: fast
  observer_poles:
    run: scenarios/paper_comparison.yaml
    variant: proposed
    set: [slaves.observer.parameters.gain_design=poles]
    speed: fast
  observer_poles_fast:
    run: scenarios/paper_comparison.yaml
    variant: proposed
    set: [slaves.observer.parameters.gain_design=poles, 'slaves.observer.parameters.poles=[-60.0,-70.0,-80.0,-90.0]']
    speed: fast
claims:
- doc: README.md
  text: '| tip settling time | {} s | 2.66 s |'
  values:
  - from: paper_comparison
    key: variants.proposed.tip.settling_time
    format: .3f
- doc: README.md
  text: '| tip ISE / IAE | {} / {} | 0.651 / 1.165 |'
  values:
  - from: paper_comparison
    key: variants.proposed.tip.ise
    format: .3f
  - from: paper_comparison
    key: variants.proposed.tip.iae
    format: .3f
- doc: README.md
  text: '| tip ITSE / ITAE | {} / {} | 0.462 / 1.088 |'
  values:
  - from: paper_comparison
    key: variants.proposed.tip.itse
    format: .3f
  - from: paper_comparison
    key: variants.proposed.tip.itae
    format: .3f
- doc: docs/results.md
  text: '| proposed (NNTSM + FTSMO) | **{}** / 2.66 | {} / 3.567 | {} / 2.978e-4 | {} / < 2 |'
  values:
  - from: paper_comparison
    key: variants.proposed.tip.settling_time
    format: .3f
  - from: paper_comparison
    key: variants.proposed.joint.settling_time
    format: .3f
  - from: paper_comparison
    key: variants.proposed.tip.steady_state_rms
    format: .2g
    below: 1.0e-12
  - from: paper_comparison
    key: variants.proposed.tip.overshoot_pct
    format: .3f
- doc: docs/results.md
  text: '| SMC, joint surface (stand-in for FOSMC) | {} / 3.88 | {} / 6.4 | {} / 3.4e-3 | {} / > 40 |'
  values:
  - from: paper_comparison
    key: variants.smc.tip.settling_time
    format: .3f
    nan: —
  - from: paper_comparison
    key: variants.smc.joint.settling_time
    format: .3f
    nan: —
  - from: paper_comparison
    key: variants.smc.tip.steady_state_rms
    format: '#.3g'
  - from: paper_comparison
    key: variants.smc.tip.overshoot_pct
    format: '#.3g'
- doc: docs/results.md
  text: '| SMC, canonical surface (best linear surface) | {} / – | {} / – | {} / – | {} / – |'
  values:
  - from: paper_comparison
    key: variants.smc_canonical.tip.settling_time
    format: .3f
  - from: paper_comparison
    key: variants.smc_canonical.joint.settling_time
    format: .3f
  - from: paper_comparison
    key: variants.smc_canonical.tip.steady_state_rms
    format: .2g
  - from: paper_comparison
    key: variants.smc_canonical.tip.overshoot_pct
    format: .3f
- doc: docs/results.md
  text: '| joint PD | {} / 6.1 | {} / 5.4 | {} / 1.03e-3 | {} / – |'
  values:
  - from: paper_comparison
    key: variants.pd.tip.settling_time
    format: .3f
  - from: paper_comparison
    key: variants.pd.joint.settling_time
    format: .3f
  - from: paper_comparison
    key: variants.pd.tip.steady_state_rms
    format: .2g
  - from: paper_comparison
    key: variants.pd.tip.overshoot_pct
    format: '#.3g'
- doc: docs/results.md
  text: '| proposed | {} / 0.651 ({} %) | {} / 1.165 ({} %) | {} / 0.462 ({} %) | {} / 1.088 ({} %) |'
  values:
  - from: paper_comparison
    key: variants.proposed.tip.ise
    format: .3f
  - from: paper_comparison
    key: variants.proposed.tip.ise
    format: +.1f
    percent_of: 0.651
    minus_sign: unicode
  - from: paper_comparison
    key: variants.proposed.tip.iae
    format: .3f
  - from: paper_comparison
    key: variants.proposed.tip.iae
    format: +.1f
    percent_of: 1.165
    minus_sign: unicode
  - from: paper_comparison
    key: variants.proposed.tip.itse
    format: .3f
  - from: paper_comparison
    key: variants.proposed.tip.itse
    format: +.1f
    percent_of: 0.462
    minus_sign: unicode
  - from: paper_comparison
    key: variants.proposed.tip.itae
    format: .3f
  - from: paper_comparison
    key: variants.proposed.tip.itae
    format: +.1f
    percent_of: 1.088
    minus_sign: unicode
- doc: docs/results.md
  text: '| SMC, joint surface | {} / 0.305 | {} / 0.659 | {} / 0.146 | {} / 0.497 |'
  values:
  - from: paper_comparison
    key: variants.smc.tip.ise
    format: '#.4g'
  - from: paper_comparison
    key: variants.smc.tip.iae
    format: '#.4g'
  - from: paper_comparison
    key: variants.smc.tip.itse
    format: '#.4g'
  - from: paper_comparison
    key: variants.smc.tip.itae
    format: '#.4g'
- doc: docs/results.md
  text: '| SMC, canonical surface | {} / – | {} / – | {} / – | {} / – |'
  values:
  - from: paper_comparison
    key: variants.smc_canonical.tip.ise
    format: .3f
  - from: paper_comparison
    key: variants.smc_canonical.tip.iae
    format: .3f
  - from: paper_comparison
    key: variants.smc_canonical.tip.itse
    format: .3f
  - from: paper_comparison
    key: variants.smc_canonical.tip.itae
    format: .3f
- doc: docs/results.md
  text: '| joint PD | {} / 0.357 | {} / 1.053 | {} / 0.236 | {} / 3.082 |'
  values:
  - from: paper_comparison
    key: variants.pd.tip.ise
    format: .3f
  - from: paper_comparison
    key: variants.pd.tip.iae
    format: .3f
  - from: paper_comparison
    key: variants.pd.tip.itse
    format: .3f
  - from: paper_comparison
    key: variants.pd.tip.itae
    format: .3f
- doc: docs/results.md
  text: 'Joint angle, proposed controller (ours / paper): ISE {} / 1.308, IAE {} / 1.464,'
  values:
  - from: paper_comparison
    key: variants.proposed.joint.ise
    format: .3f
  - from: paper_comparison
    key: variants.proposed.joint.iae
    format: .3f
- doc: docs/results.md
  text: ITSE {} / 1.100, ITAE {} / 1.685. Peak torque {} N m; total variation of the torque
  values:
  - from: paper_comparison
    key: variants.proposed.joint.itse
    format: .3f
  - from: paper_comparison
    key: variants.proposed.joint.itae
    format: .3f
  - from: paper_comparison
    key: variants.proposed.control.peak_abs
    format: .3f
- doc: docs/results.md
  text: (chattering measure) {} N m against {} for the joint-surface SMC with `sign`.
  values:
  - from: paper_comparison
    key: variants.proposed.control.total_variation
    format: .3f
  - from: paper_comparison
    key: variants.smc.control.total_variation
    format: '#.3g'
- doc: docs/results.md
  text: 'is non-minimum phase): tip settles in {} s with the same gains.'
  values:
  - from: physical
    key: variants.main.tip.settling_time
    format: '#.3g'
- doc: docs/sweeps.md
  text: '| design model, continuous time (Radau) | {} | {} | {} | {} | {} | {} | {} | {} | {} |'
  values:
  - from: reference
    file: reference.json
    key:
    - points
    - '0.01'
    - abs_band_time
    format: '#.4g'
  - from: reference
    file: reference.json
    key:
    - points
    - '0.1'
    - abs_band_time
    format: '#.4g'
  - from: reference
    file: reference.json
    key:
    - points
    - '1'
    - abs_band_time
    format: '#.4g'
  - from: reference
    file: reference.json
    key:
    - points
    - '10'
    - abs_band_time
    format: '#.4g'
  - from: reference
    file: reference.json
    key:
    - points
    - '100'
    - abs_band_time
    format: '#.4g'
  - from: reference
    file: reference.json
    key:
    - points
    - '1000'
    - abs_band_time
    format: '#.4g'
  - from: reference
    file: reference.json
    key:
    - points
    - '10000'
    - abs_band_time
    format: '#.4g'
  - from: reference
    file: reference.json
    key:
    - points
    - '31622.8'
    - abs_band_time
    format: '#.4g'
  - from: reference
    file: reference.json
    key:
    - points
    - '100000'
    - abs_band_time
    format: '#.4g'
- doc: docs/sweeps.md
  text: '| design_states, h = 0.1 ms | {} | {} | {} | {} | {} | {} | {} | {} | {} |'
  values:
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: design_states
      signals.theta_d.value: 0.01
      time.step: 0.0001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: design_states
      signals.theta_d.value: 0.1
      time.step: 0.0001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: design_states
      signals.theta_d.value: 1.0
      time.step: 0.0001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: design_states
      signals.theta_d.value: 10.0
      time.step: 0.0001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: design_states
      signals.theta_d.value: 100.0
      time.step: 0.0001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: design_states
      signals.theta_d.value: 1000.0
      time.step: 0.0001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: design_states
      signals.theta_d.value: 10000.0
      time.step: 0.0001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: design_states
      signals.theta_d.value: 31622.776601683792
      time.step: 0.0001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: design_states
      signals.theta_d.value: 100000.0
      time.step: 0.0001
    format: '#.4g'
    nan: NaN
- doc: docs/sweeps.md
  text: '| design_states, h = 1 ms | {} | {} | {} | {} | {} | {} | {} | {} | {} |'
  values:
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: design_states
      signals.theta_d.value: 0.01
      time.step: 0.001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: design_states
      signals.theta_d.value: 0.1
      time.step: 0.001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: design_states
      signals.theta_d.value: 1.0
      time.step: 0.001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: design_states
      signals.theta_d.value: 10.0
      time.step: 0.001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: design_states
      signals.theta_d.value: 100.0
      time.step: 0.001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: design_states
      signals.theta_d.value: 1000.0
      time.step: 0.001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: design_states
      signals.theta_d.value: 10000.0
      time.step: 0.001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: design_states
      signals.theta_d.value: 31622.776601683792
      time.step: 0.001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: design_states
      signals.theta_d.value: 100000.0
      time.step: 0.001
    format: '#.4g'
    nan: NaN
- doc: docs/sweeps.md
  text: '| plant_states, h = 0.1 ms | {} | {} | {} | {} | {} | {} | {} | {} | {} |'
  values:
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_states
      signals.theta_d.value: 0.01
      time.step: 0.0001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_states
      signals.theta_d.value: 0.1
      time.step: 0.0001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_states
      signals.theta_d.value: 1.0
      time.step: 0.0001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_states
      signals.theta_d.value: 10.0
      time.step: 0.0001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_states
      signals.theta_d.value: 100.0
      time.step: 0.0001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_states
      signals.theta_d.value: 1000.0
      time.step: 0.0001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_states
      signals.theta_d.value: 10000.0
      time.step: 0.0001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_states
      signals.theta_d.value: 31622.776601683792
      time.step: 0.0001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_states
      signals.theta_d.value: 100000.0
      time.step: 0.0001
    format: '#.4g'
    nan: NaN
- doc: docs/sweeps.md
  text: '| plant_states, h = 1 ms | {} | {} | {} | {} | {} | {} | {} | {} | {} |'
  values:
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_states
      signals.theta_d.value: 0.01
      time.step: 0.001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_states
      signals.theta_d.value: 0.1
      time.step: 0.001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_states
      signals.theta_d.value: 1.0
      time.step: 0.001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_states
      signals.theta_d.value: 10.0
      time.step: 0.001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_states
      signals.theta_d.value: 100.0
      time.step: 0.001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_states
      signals.theta_d.value: 1000.0
      time.step: 0.001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_states
      signals.theta_d.value: 10000.0
      time.step: 0.001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_states
      signals.theta_d.value: 31622.776601683792
      time.step: 0.001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_states
      signals.theta_d.value: 100000.0
      time.step: 0.001
    format: '#.4g'
    nan: NaN
- doc: docs/sweeps.md
  text: '| plant_observer, h = 0.1 ms | {} | {} | {} | {} | {} | {} | {} | {} | {} |'
  values:
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_observer
      signals.theta_d.value: 0.01
      time.step: 0.0001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_observer
      signals.theta_d.value: 0.1
      time.step: 0.0001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_observer
      signals.theta_d.value: 1.0
      time.step: 0.0001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_observer
      signals.theta_d.value: 10.0
      time.step: 0.0001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_observer
      signals.theta_d.value: 100.0
      time.step: 0.0001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_observer
      signals.theta_d.value: 1000.0
      time.step: 0.0001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_observer
      signals.theta_d.value: 10000.0
      time.step: 0.0001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_observer
      signals.theta_d.value: 31622.776601683792
      time.step: 0.0001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_observer
      signals.theta_d.value: 100000.0
      time.step: 0.0001
    format: '#.4g'
    nan: NaN
- doc: docs/sweeps.md
  text: '| plant_observer, h = 1 ms | {} | {} | {} | {} | {} | {} | {} | {} | {} |'
  values:
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_observer
      signals.theta_d.value: 0.01
      time.step: 0.001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_observer
      signals.theta_d.value: 0.1
      time.step: 0.001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_observer
      signals.theta_d.value: 1.0
      time.step: 0.001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_observer
      signals.theta_d.value: 10.0
      time.step: 0.001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_observer
      signals.theta_d.value: 100.0
      time.step: 0.001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_observer
      signals.theta_d.value: 1000.0
      time.step: 0.001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_observer
      signals.theta_d.value: 10000.0
      time.step: 0.001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_observer
      signals.theta_d.value: 31622.776601683792
      time.step: 0.001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_observer
      signals.theta_d.value: 100000.0
      time.step: 0.001
    format: '#.4g'
    nan: NaN
- doc: docs/sweeps.md
  text: '| smc_design_states, h = 0.1 ms | {} | {} | {} | {} | {} | {} | {} | {} | {} |'
  values:
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: smc_design_states
      signals.theta_d.value: 0.01
      time.step: 0.0001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: smc_design_states
      signals.theta_d.value: 0.1
      time.step: 0.0001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: smc_design_states
      signals.theta_d.value: 1.0
      time.step: 0.0001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: smc_design_states
      signals.theta_d.value: 10.0
      time.step: 0.0001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: smc_design_states
      signals.theta_d.value: 100.0
      time.step: 0.0001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: smc_design_states
      signals.theta_d.value: 1000.0
      time.step: 0.0001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: smc_design_states
      signals.theta_d.value: 10000.0
      time.step: 0.0001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: smc_design_states
      signals.theta_d.value: 31622.776601683792
      time.step: 0.0001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: smc_design_states
      signals.theta_d.value: 100000.0
      time.step: 0.0001
    format: '#.4g'
    nan: NaN
- doc: docs/sweeps.md
  text: '| smc_design_states, h = 1 ms | {} | {} | {} | {} | {} | {} | {} | {} | {} |'
  values:
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: smc_design_states
      signals.theta_d.value: 0.01
      time.step: 0.001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: smc_design_states
      signals.theta_d.value: 0.1
      time.step: 0.001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: smc_design_states
      signals.theta_d.value: 1.0
      time.step: 0.001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: smc_design_states
      signals.theta_d.value: 10.0
      time.step: 0.001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: smc_design_states
      signals.theta_d.value: 100.0
      time.step: 0.001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: smc_design_states
      signals.theta_d.value: 1000.0
      time.step: 0.001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: smc_design_states
      signals.theta_d.value: 10000.0
      time.step: 0.001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: smc_design_states
      signals.theta_d.value: 31622.776601683792
      time.step: 0.001
    format: '#.4g'
    nan: NaN
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: smc_design_states
      signals.theta_d.value: 100000.0
      time.step: 0.001
    format: '#.4g'
    nan: NaN
- doc: docs/sweeps.md
  text: '| design model, continuous time | {} | {} | {} | {} | {} | {} | {} |'
  values:
  - from: reference
    file: reference.json
    key:
    - increments
    - '0.1'
    format: .2f
  - from: reference
    file: reference.json
    key:
    - increments
    - '1'
    format: .2f
  - from: reference
    file: reference.json
    key:
    - increments
    - '10'
    format: .2f
  - from: reference
    file: reference.json
    key:
    - increments
    - '100'
    format: .2f
  - from: reference
    file: reference.json
    key:
    - increments
    - '1000'
    format: .2f
  - from: reference
    file: reference.json
    key:
    - increments
    - '10000'
    format: .2f
  - from: reference
    file: reference.json
    key:
    - increments
    - '100000'
    format: .2g
- doc: docs/sweeps.md
  text: '| design_states | {} | {} | {} | {} | {} | {} | {} |'
  values:
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: design_states
      signals.theta_d.value: 0.1
      time.step: 0.0001
    format: .2f
    nan: NaN
    minus_sign: unicode
    minus:
      where:
        variant: design_states
        signals.theta_d.value: 0.01
        time.step: 0.0001
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: design_states
      signals.theta_d.value: 1.0
      time.step: 0.0001
    format: .2f
    nan: NaN
    minus_sign: unicode
    minus:
      where:
        variant: design_states
        signals.theta_d.value: 0.1
        time.step: 0.0001
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: design_states
      signals.theta_d.value: 10.0
      time.step: 0.0001
    format: .2f
    nan: NaN
    minus_sign: unicode
    minus:
      where:
        variant: design_states
        signals.theta_d.value: 1.0
        time.step: 0.0001
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: design_states
      signals.theta_d.value: 100.0
      time.step: 0.0001
    format: .2f
    nan: NaN
    minus_sign: unicode
    minus:
      where:
        variant: design_states
        signals.theta_d.value: 10.0
        time.step: 0.0001
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: design_states
      signals.theta_d.value: 1000.0
      time.step: 0.0001
    format: .2f
    nan: NaN
    minus_sign: unicode
    minus:
      where:
        variant: design_states
        signals.theta_d.value: 100.0
        time.step: 0.0001
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: design_states
      signals.theta_d.value: 10000.0
      time.step: 0.0001
    format: .2f
    nan: NaN
    minus_sign: unicode
    minus:
      where:
        variant: design_states
        signals.theta_d.value: 1000.0
        time.step: 0.0001
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: design_states
      signals.theta_d.value: 100000.0
      time.step: 0.0001
    format: .2f
    nan: NaN
    minus_sign: unicode
    minus:
      where:
        variant: design_states
        signals.theta_d.value: 10000.0
        time.step: 0.0001
- doc: docs/sweeps.md
  text: '| plant_states | {} | {} | {} | {} | {} | {} | {} |'
  values:
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_states
      signals.theta_d.value: 0.1
      time.step: 0.0001
    format: .2f
    nan: NaN
    minus_sign: unicode
    minus:
      where:
        variant: plant_states
        signals.theta_d.value: 0.01
        time.step: 0.0001
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_states
      signals.theta_d.value: 1.0
      time.step: 0.0001
    format: .2f
    nan: NaN
    minus_sign: unicode
    minus:
      where:
        variant: plant_states
        signals.theta_d.value: 0.1
        time.step: 0.0001
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_states
      signals.theta_d.value: 10.0
      time.step: 0.0001
    format: .2f
    nan: NaN
    minus_sign: unicode
    minus:
      where:
        variant: plant_states
        signals.theta_d.value: 1.0
        time.step: 0.0001
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_states
      signals.theta_d.value: 100.0
      time.step: 0.0001
    format: .2f
    nan: NaN
    minus_sign: unicode
    minus:
      where:
        variant: plant_states
        signals.theta_d.value: 10.0
        time.step: 0.0001
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_states
      signals.theta_d.value: 1000.0
      time.step: 0.0001
    format: .2f
    nan: NaN
    minus_sign: unicode
    minus:
      where:
        variant: plant_states
        signals.theta_d.value: 100.0
        time.step: 0.0001
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_states
      signals.theta_d.value: 10000.0
      time.step: 0.0001
    format: .2f
    nan: NaN
    minus_sign: unicode
    minus:
      where:
        variant: plant_states
        signals.theta_d.value: 1000.0
        time.step: 0.0001
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_states
      signals.theta_d.value: 100000.0
      time.step: 0.0001
    format: .2f
    nan: NaN
    minus_sign: unicode
    minus:
      where:
        variant: plant_states
        signals.theta_d.value: 10000.0
        time.step: 0.0001
- doc: docs/sweeps.md
  text: '| plant_observer | {} | {} | {} | {} | {} | {} | {} |'
  values:
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_observer
      signals.theta_d.value: 0.1
      time.step: 0.0001
    format: .2f
    nan: NaN
    minus_sign: unicode
    minus:
      where:
        variant: plant_observer
        signals.theta_d.value: 0.01
        time.step: 0.0001
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_observer
      signals.theta_d.value: 1.0
      time.step: 0.0001
    format: .2f
    nan: NaN
    minus_sign: unicode
    minus:
      where:
        variant: plant_observer
        signals.theta_d.value: 0.1
        time.step: 0.0001
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_observer
      signals.theta_d.value: 10.0
      time.step: 0.0001
    format: .2f
    nan: NaN
    minus_sign: unicode
    minus:
      where:
        variant: plant_observer
        signals.theta_d.value: 1.0
        time.step: 0.0001
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_observer
      signals.theta_d.value: 100.0
      time.step: 0.0001
    format: .2f
    nan: NaN
    minus_sign: unicode
    minus:
      where:
        variant: plant_observer
        signals.theta_d.value: 10.0
        time.step: 0.0001
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_observer
      signals.theta_d.value: 1000.0
      time.step: 0.0001
    format: .2f
    nan: NaN
    minus_sign: unicode
    minus:
      where:
        variant: plant_observer
        signals.theta_d.value: 100.0
        time.step: 0.0001
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_observer
      signals.theta_d.value: 10000.0
      time.step: 0.0001
    format: .2f
    nan: NaN
    minus_sign: unicode
    minus:
      where:
        variant: plant_observer
        signals.theta_d.value: 1000.0
        time.step: 0.0001
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_observer
      signals.theta_d.value: 100000.0
      time.step: 0.0001
    format: .2f
    nan: NaN
    minus_sign: unicode
    minus:
      where:
        variant: plant_observer
        signals.theta_d.value: 10000.0
        time.step: 0.0001
- doc: docs/sweeps.md
  text: '| smc_design_states | {} | {} | {} | {} | {} | {} | {} |'
  values:
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: smc_design_states
      signals.theta_d.value: 0.1
      time.step: 0.0001
    format: .2f
    nan: NaN
    minus_sign: unicode
    minus:
      where:
        variant: smc_design_states
        signals.theta_d.value: 0.01
        time.step: 0.0001
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: smc_design_states
      signals.theta_d.value: 1.0
      time.step: 0.0001
    format: .2f
    nan: NaN
    minus_sign: unicode
    minus:
      where:
        variant: smc_design_states
        signals.theta_d.value: 0.1
        time.step: 0.0001
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: smc_design_states
      signals.theta_d.value: 10.0
      time.step: 0.0001
    format: .2f
    nan: NaN
    minus_sign: unicode
    minus:
      where:
        variant: smc_design_states
        signals.theta_d.value: 1.0
        time.step: 0.0001
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: smc_design_states
      signals.theta_d.value: 100.0
      time.step: 0.0001
    format: .2f
    nan: NaN
    minus_sign: unicode
    minus:
      where:
        variant: smc_design_states
        signals.theta_d.value: 10.0
        time.step: 0.0001
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: smc_design_states
      signals.theta_d.value: 1000.0
      time.step: 0.0001
    format: .2f
    nan: NaN
    minus_sign: unicode
    minus:
      where:
        variant: smc_design_states
        signals.theta_d.value: 100.0
        time.step: 0.0001
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: smc_design_states
      signals.theta_d.value: 10000.0
      time.step: 0.0001
    format: .2f
    nan: NaN
    minus_sign: unicode
    minus:
      where:
        variant: smc_design_states
        signals.theta_d.value: 1000.0
        time.step: 0.0001
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: smc_design_states
      signals.theta_d.value: 100000.0
      time.step: 0.0001
    format: .2f
    nan: NaN
    minus_sign: unicode
    minus:
      where:
        variant: smc_design_states
        signals.theta_d.value: 10000.0
        time.step: 0.0001
- doc: docs/sweeps.md
  text: 'The design model''s continuous-time loop goes on: the decade ending at 1e6 rad costs {} s, and the time from'
  values:
  - from: reference
    file: reference.json
    key:
    - increments
    - 1e+06
    format: .2g
- doc: docs/sweeps.md
  text: '1e8, 1e12 and 1e20 rad is {}, {} and {} s: **the asymptote is {} s**.'
  values:
  - from: reference
    file: reference.json
    key:
    - points
    - 1e+08
    - abs_band_time
    format: '#.4g'
  - from: reference
    file: reference.json
    key:
    - points
    - 1e+12
    - abs_band_time
    format: '#.4g'
  - from: reference
    file: reference.json
    key:
    - points
    - 1e+20
    - abs_band_time
    format: '#.4g'
  - from: reference
    file: reference.json
    key: asymptote
    format: '#.4g'
- doc: docs/sweeps.md
  text: '  10 rad costs about half the one before ({}, {}, {}, {}, {} s) and the time levels off at'
  values:
  - from: reference
    file: reference.json
    key:
    - increments
    - '100'
    format: .2f
  - from: reference
    file: reference.json
    key:
    - increments
    - '1000'
    format: .2f
  - from: reference
    file: reference.json
    key:
    - increments
    - '10000'
    format: .2f
  - from: reference
    file: reference.json
    key:
    - increments
    - '100000'
    format: .2g
  - from: reference
    file: reference.json
    key:
    - increments
    - 1e+06
    format: .2g
- doc: docs/sweeps.md
  text: '  {} s, far below the paper''s bound T_ctrl = 32.2 s. The fixed-step increments ({}, {},'
  values:
  - from: reference
    file: reference.json
    key: asymptote
    format: '#.4g'
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: design_states
      signals.theta_d.value: 100.0
      time.step: 0.0001
    format: .2f
    nan: NaN
    minus:
      where:
        variant: design_states
        signals.theta_d.value: 10.0
        time.step: 0.0001
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: design_states
      signals.theta_d.value: 1000.0
      time.step: 0.0001
    format: .2f
    nan: NaN
    minus:
      where:
        variant: design_states
        signals.theta_d.value: 100.0
        time.step: 0.0001
- doc: docs/sweeps.md
  text: '  {} s at h = 0.1 ms) are larger by what the step adds: at 1e4 rad the 0.1 ms step costs {} s'
  values:
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: design_states
      signals.theta_d.value: 10000.0
      time.step: 0.0001
    format: .2f
    nan: NaN
    minus:
      where:
        variant: design_states
        signals.theta_d.value: 1000.0
        time.step: 0.0001
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: design_states
      signals.theta_d.value: 10000.0
      time.step: 0.0001
    format: .2f
    nan: NaN
    minus:
      from: reference
      file: reference.json
      key:
      - points
      - '10000'
      - abs_band_time
- doc: docs/sweeps.md
  text: '  over the continuous loop, the 1 ms step {} s at 100 rad and {} s at 1e3. Below 10 rad the'
  values:
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: design_states
      signals.theta_d.value: 100.0
      time.step: 0.001
    format: .2f
    nan: NaN
    minus:
      from: reference
      file: reference.json
      key:
      - points
      - '100'
      - abs_band_time
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: design_states
      signals.theta_d.value: 1000.0
      time.step: 0.001
    format: .2f
    nan: NaN
    minus:
      from: reference
      file: reference.json
      key:
      - points
      - '1000'
      - abs_band_time
- doc: docs/sweeps.md
  text: '  | from 100 rad (s) | {} | {} | {} | {} |'
  values:
  - from: damping
    column: tip.abs_band_time
    where:
      signals.theta_d.value: 100.0
      slaves.plant.parameters.zeta2: 0.005
    format: '#.4g'
  - from: damping
    column: tip.abs_band_time
    where:
      signals.theta_d.value: 100.0
      slaves.plant.parameters.zeta2: 0.01
    format: '#.4g'
  - from: damping
    column: tip.abs_band_time
    where:
      signals.theta_d.value: 100.0
      slaves.plant.parameters.zeta2: 0.02
    format: '#.4g'
  - from: damping
    column: tip.abs_band_time
    where:
      signals.theta_d.value: 100.0
      slaves.plant.parameters.zeta2: 0.04
    format: '#.4g'
- doc: docs/sweeps.md
  text: '  | from 1e3 rad (s) | {} | {} | {} | {} |'
  values:
  - from: damping
    column: tip.abs_band_time
    where:
      signals.theta_d.value: 1000.0
      slaves.plant.parameters.zeta2: 0.005
    format: '#.4g'
  - from: damping
    column: tip.abs_band_time
    where:
      signals.theta_d.value: 1000.0
      slaves.plant.parameters.zeta2: 0.01
    format: '#.4g'
  - from: damping
    column: tip.abs_band_time
    where:
      signals.theta_d.value: 1000.0
      slaves.plant.parameters.zeta2: 0.02
    format: '#.4g'
  - from: damping
    column: tip.abs_band_time
    where:
      signals.theta_d.value: 1000.0
      slaves.plant.parameters.zeta2: 0.04
    format: '#.4g'
- doc: docs/sweeps.md
  text: '  | cost of the decade × ζ2 / 0.01 (s) | {} | {} | {} | {} |'
  values:
  - from: damping
    column: tip.abs_band_time
    where:
      signals.theta_d.value: 1000.0
      slaves.plant.parameters.zeta2: 0.005
    format: '#.3g'
    scale: 0.5
    minus:
      where:
        signals.theta_d.value: 100.0
        slaves.plant.parameters.zeta2: 0.005
  - from: damping
    column: tip.abs_band_time
    where:
      signals.theta_d.value: 1000.0
      slaves.plant.parameters.zeta2: 0.01
    format: '#.3g'
    scale: 1.0
    minus:
      where:
        signals.theta_d.value: 100.0
        slaves.plant.parameters.zeta2: 0.01
  - from: damping
    column: tip.abs_band_time
    where:
      signals.theta_d.value: 1000.0
      slaves.plant.parameters.zeta2: 0.02
    format: '#.3g'
    scale: 2.0
    minus:
      where:
        signals.theta_d.value: 100.0
        slaves.plant.parameters.zeta2: 0.02
  - from: damping
    column: tip.abs_band_time
    where:
      signals.theta_d.value: 1000.0
      slaves.plant.parameters.zeta2: 0.04
    format: '#.3g'
    scale: 4.0
    minus:
      where:
        signals.theta_d.value: 100.0
        slaves.plant.parameters.zeta2: 0.04
- doc: docs/sweeps.md
  text: '  is {} with the observer and {} with true states'
  values:
  - from: ft_observer_100
    signal: plant.p2
    reduce: max_abs_from
    time: 3.0
    format: .2g
  - from: ft_states_100
    signal: plant.p2
    reduce: max_abs_from
    time: 3.0
    format: .2g
- doc: docs/sweeps.md
  text: '  the torque and s3 oscillate at {} Hz with peak-to-peak {} rad, {} N m and {} (|s3| up to'
  values:
  - from: ft_observer_100
    key: variants.plant_observer.chattering.tip.cycle_hz
    format: '#.3g'
  - from: ft_observer_100
    key: variants.plant_observer.chattering.tip.ptp
    format: .2g
  - from: ft_observer_100
    key: variants.plant_observer.chattering.torque.ptp
    format: .2g
  - from: ft_observer_100
    key: variants.plant_observer.chattering.surface.ptp
    format: .2g
- doc: docs/sweeps.md
  text: '  {}, beyond the 0.05 boundary layer). Its cause, one change at a time from 100 rad at'
  values:
  - from: ft_observer_100
    key: variants.plant_observer.chattering.surface.cycle_amplitude
    format: .2g
- doc: docs/sweeps.md
  text: '  h = 1 ms: it remains with a boundary layer of 0.2 ({} Hz) and with implicit switching'
  values:
  - from: cycle_width
    key: variants.plant_observer.chattering.tip.cycle_hz
    format: '#.3g'
- doc: docs/sweeps.md
  text: '  ({} Hz), so it is not the switching; it disappears without mode 2 (`model.modes: 1`,'
  values:
  - from: cycle_implicit
    key: variants.plant_observer.chattering.tip.cycle_hz
    format: '#.3g'
- doc: docs/sweeps.md
  text: '  tip peak-to-peak {} rad), with true states instead of the observer ({} rad), with a 0.1 ms'
  values:
  - from: cycle_one_mode
    key: variants.plant_observer.chattering.tip.ptp
    format: .2g
    below: 1.0e-09
  - from: ft_states_100
    key: variants.plant_states.chattering.tip.ptp
    format: .2g
    below: 1.0e-09
- doc: docs/sweeps.md
  text: '  step ({} rad), with ζ2 = 0.05 ({} rad) and with p = 0.9 instead of 0.5 in the reaching'
  values:
  - from: fixed_time
    column: chattering.tip.ptp
    where:
      variant: plant_observer
      signals.theta_d.value: 100.0
      time.step: 0.0001
    format: .2g
    nan: NaN
    below: 1.0e-09
  - from: cycle_zeta
    key: variants.plant_observer.chattering.tip.ptp
    format: .2g
    below: 1.0e-09
- doc: docs/sweeps.md
  text: '  law ({} rad), and it is not entered from 31.6 rad ({} rad). It is a cycle of the'
  values:
  - from: cycle_p
    key: variants.plant_observer.chattering.tip.ptp
    format: .2g
    below: 1.0e-09
  - from: fixed_time
    column: chattering.tip.ptp
    where:
      variant: plant_observer
      signals.theta_d.value: 31.622776601683793
      time.step: 0.001
    format: .2g
    nan: NaN
    below: 1.0e-09
- doc: docs/sweeps.md
  text: '| plant_observer, tip peak-to-peak | {} | {} | {} | {} | {} |'
  values:
  - from: fixed_time
    column: chattering.tip.ptp
    where:
      variant: plant_observer
      signals.theta_d.value: 10.0
      time.step: 0.001
    format: .2g
    nan: NaN
    below: 1.0e-09
  - from: fixed_time
    column: chattering.tip.ptp
    where:
      variant: plant_observer
      signals.theta_d.value: 31.622776601683793
      time.step: 0.001
    format: .2g
    nan: NaN
    below: 1.0e-09
  - from: fixed_time
    column: chattering.tip.ptp
    where:
      variant: plant_observer
      signals.theta_d.value: 100.0
      time.step: 0.001
    format: .2g
    nan: NaN
    below: 1.0e-09
  - from: fixed_time
    column: chattering.tip.ptp
    where:
      variant: plant_observer
      signals.theta_d.value: 316.22776601683796
      time.step: 0.001
    format: .2g
    nan: NaN
    below: 1.0e-09
  - from: fixed_time
    column: chattering.tip.ptp
    where:
      variant: plant_observer
      signals.theta_d.value: 1000.0
      time.step: 0.001
    format: .2g
    nan: NaN
    below: 1.0e-09
- doc: docs/sweeps.md
  text: '| plant_observer, cycle | {} | {} | {} | {} | {} |'
  values:
  - from: fixed_time
    column: chattering.tip.cycle_hz
    where:
      variant: plant_observer
      signals.theta_d.value: 10.0
      time.step: 0.001
    format: '#.3g'
    nan: —
  - from: fixed_time
    column: chattering.tip.cycle_hz
    where:
      variant: plant_observer
      signals.theta_d.value: 31.622776601683793
      time.step: 0.001
    format: '#.3g'
    nan: —
  - from: fixed_time
    column: chattering.tip.cycle_hz
    where:
      variant: plant_observer
      signals.theta_d.value: 100.0
      time.step: 0.001
    format: '#.3g'
    nan: —
  - from: fixed_time
    column: chattering.tip.cycle_hz
    where:
      variant: plant_observer
      signals.theta_d.value: 316.22776601683796
      time.step: 0.001
    format: '#.3g'
    nan: —
  - from: fixed_time
    column: chattering.tip.cycle_hz
    where:
      variant: plant_observer
      signals.theta_d.value: 1000.0
      time.step: 0.001
    format: '#.3g'
    nan: —
- doc: docs/sweeps.md
  text: '| plant_states, tip peak-to-peak | {} | {} | {} | {} | {} |'
  values:
  - from: fixed_time
    column: chattering.tip.ptp
    where:
      variant: plant_states
      signals.theta_d.value: 10.0
      time.step: 0.001
    format: .2g
    nan: NaN
    below: 1.0e-09
  - from: fixed_time
    column: chattering.tip.ptp
    where:
      variant: plant_states
      signals.theta_d.value: 31.622776601683793
      time.step: 0.001
    format: .2g
    nan: NaN
    below: 1.0e-09
  - from: fixed_time
    column: chattering.tip.ptp
    where:
      variant: plant_states
      signals.theta_d.value: 100.0
      time.step: 0.001
    format: .2g
    nan: NaN
    below: 1.0e-09
  - from: fixed_time
    column: chattering.tip.ptp
    where:
      variant: plant_states
      signals.theta_d.value: 316.22776601683796
      time.step: 0.001
    format: .2g
    nan: NaN
    below: 1.0e-09
  - from: fixed_time
    column: chattering.tip.ptp
    where:
      variant: plant_states
      signals.theta_d.value: 1000.0
      time.step: 0.001
    format: .2g
    nan: NaN
    below: 1.0e-09
- doc: docs/sweeps.md
  text: the estimates reach the 2 % band after {} s (T_FTSMO {} s) and the tip settles (2 % band)
  values:
  - from: observer_10x
    key: variants.in_loop_10x.observer.convergence_time
    format: .3f
  - from: observer_10x
    key: variants.in_loop_10x.bounds.T_ftsmo
    format: '#.3g'
- doc: docs/sweeps.md
  text: 'at {} s (`estimates.png`: the paper''s Fig. 4 with a real initial error). The controller does not'
  values:
  - from: observer_10x
    key: variants.in_loop_10x.tip.settling_time
    format: .3f
- doc: docs/sweeps.md
  text: estimates at once, with torques up to {} N m (the paper scenario has no torque limit), the hub
  values:
  - from: observer_10x
    key: variants.in_loop_10x.control.peak_abs
    format: .2g
- doc: docs/sweeps.md
  text: swings between {} and {} rad and the (linear) model's tip between {} and {} rad
  values:
  - from: observer_10x
    signal: plant.theta
    reduce: min
    format: '#.3g'
    minus_sign: unicode
  - from: observer_10x
    signal: plant.theta
    reduce: max
    format: '#.3g'
    minus_sign: unicode
  - from: observer_10x
    signal: plant.theta_t
    reduce: min
    format: '#.3g'
    minus_sign: unicode
  - from: observer_10x
    signal: plant.theta_t
    reduce: max
    format: '#.3g'
    minus_sign: unicode
- doc: docs/sweeps.md
  text: '{} Hz with peak-to-peak {} rad (torque {} N m, s3 {}), the second mode''s limit'
  values:
  - from: observer_10x
    key: variants.in_loop_10x.chattering.tip.cycle_hz
    format: '#.3g'
  - from: observer_10x
    key: variants.in_loop_10x.chattering.tip.ptp
    format: .2g
  - from: observer_10x
    key: variants.in_loop_10x.chattering.torque.ptp
    format: .2g
  - from: observer_10x
    key: variants.in_loop_10x.chattering.surface.ptp
    format: .2g
- doc: README.md
  text: '  (Radau), the controller levels off at {} s (each decade above 10 rad costs about half the one'
  values:
  - from: reference
    file: reference.json
    key: asymptote
    format: '#.4g'
- doc: README.md
  text: '  before: {}, {}, {}, {}, {} s); fixed steps add their own cost, and every fixed-step run'
  values:
  - from: reference
    file: reference.json
    key:
    - increments
    - '100'
    format: .2f
  - from: reference
    file: reference.json
    key:
    - increments
    - '1000'
    format: .2f
  - from: reference
    file: reference.json
    key:
    - increments
    - '10000'
    format: .2f
  - from: reference
    file: reference.json
    key:
    - increments
    - '100000'
    format: .2g
  - from: reference
    file: reference.json
    key:
    - increments
    - 1e+06
    format: .2g
- doc: README.md
  text: '  damps mode 2 and stays within {} s up to 3.16e4 rad at h = 0.1 ms, without steadily shrinking'
  values:
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_observer
      time.step: 0.0001
    reduce: max
    format: '#.3g'
- doc: README.md
  text: '  increments. From 100 rad at h = 1 ms it ends in a sustained {} Hz limit cycle (tip'
  values:
  - from: ft_observer_100
    key: variants.plant_observer.chattering.tip.cycle_hz
    format: '#.3g'
- doc: README.md
  text: '  peak-to-peak {} rad) that the band does not see. A linear SMC costs a constant 1.2 s per decade.'
  values:
  - from: ft_observer_100
    key: variants.plant_observer.chattering.tip.ptp
    format: .2g
- doc: docs/chattering.md
  text: '  {} to {} decades below sign''s for the proposed controller (a factor {} at 0.1 ms, {} at'
  values:
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: proposed
      slaves.controller.parameters.switching: sign
      time.step: 0.005
    format: '#.2g'
    divide:
      where:
        variant: proposed
        slaves.controller.parameters.switching: implicit
        time.step: 0.005
    log10: true
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: proposed
      slaves.controller.parameters.switching: sign
      time.step: 0.0001
    format: '#.2g'
    divide:
      where:
        variant: proposed
        slaves.controller.parameters.switching: implicit
        time.step: 0.0001
    log10: true
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: proposed
      slaves.controller.parameters.switching: sign
      time.step: 0.0001
    format: .0f
    divide:
      where:
        variant: proposed
        slaves.controller.parameters.switching: implicit
        time.step: 0.0001
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: proposed
      slaves.controller.parameters.switching: sign
      time.step: 0.005
    format: .0f
    divide:
      where:
        variant: proposed
        slaves.controller.parameters.switching: implicit
        time.step: 0.005
- doc: docs/chattering.md
  text: '  5 ms) and {} to {} decades for the SMC.'
  values:
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: smc_canonical
      slaves.controller.parameters.switching: sign
      time.step: 0.005
    format: '#.2g'
    divide:
      where:
        variant: smc_canonical
        slaves.controller.parameters.switching: implicit
        time.step: 0.005
    log10: true
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: smc_canonical
      slaves.controller.parameters.switching: sign
      time.step: 0.0001
    format: '#.2g'
    divide:
      where:
        variant: smc_canonical
        slaves.controller.parameters.switching: implicit
        time.step: 0.0001
    log10: true
- doc: README.md
  text: '  switching lowers it by {} to {} decades for the proposed controller and {} to {} for the SMC, and'
  values:
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: proposed
      slaves.controller.parameters.switching: sign
      time.step: 0.005
    format: '#.2g'
    divide:
      where:
        variant: proposed
        slaves.controller.parameters.switching: implicit
        time.step: 0.005
    log10: true
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: proposed
      slaves.controller.parameters.switching: sign
      time.step: 0.0001
    format: '#.2g'
    divide:
      where:
        variant: proposed
        slaves.controller.parameters.switching: implicit
        time.step: 0.0001
    log10: true
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: smc_canonical
      slaves.controller.parameters.switching: sign
      time.step: 0.005
    format: '#.2g'
    divide:
      where:
        variant: smc_canonical
        slaves.controller.parameters.switching: implicit
        time.step: 0.005
    log10: true
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: smc_canonical
      slaves.controller.parameters.switching: sign
      time.step: 0.0001
    format: '#.2g'
    divide:
      where:
        variant: smc_canonical
        slaves.controller.parameters.switching: implicit
        time.step: 0.0001
    log10: true
- doc: docs/sweeps.md
  text: '| default gains, k1 = k2 = 1 | {} | {} | {} | {} | {} | {} | **{}** | {} |'
  values:
  - from: observer_sweep
    column: observer.convergence_time
    where:
      variant: alongside_linear
      slaves.observer.parameters.initial.0: 785.0
    format: '#.4g'
  - from: observer_sweep
    column: observer.convergence_time
    where:
      variant: alongside_linear
      slaves.observer.parameters.initial.0: 7854.0
    format: '#.4g'
  - from: observer_sweep
    column: observer.convergence_time
    where:
      variant: alongside_linear
      slaves.observer.parameters.initial.0: 78540.0
    format: '#.4g'
  - from: observer_sweep
    column: observer.convergence_time
    where:
      variant: alongside_linear
      slaves.observer.parameters.initial.0: 785400.0
    format: '#.4g'
  - from: observer_sweep
    column: observer.convergence_time
    where:
      variant: alongside_linear
      slaves.observer.parameters.initial.0: 7854000.0
    format: '#.4g'
  - from: observer_sweep
    column: observer.convergence_time
    where:
      variant: alongside_linear
      slaves.observer.parameters.initial.0: 78540000.0
    format: '#.4g'
  - from: observer_sweep
    column: observer.convergence_time
    where:
      variant: alongside_linear
      slaves.observer.parameters.initial.0: 785400000.0
    format: '#.4g'
  - from: observer_sweep
    column: bounds.T_ftsmo
    where:
      variant: alongside_linear
      slaves.observer.parameters.initial.0: 785400000.0
    format: .2f
- doc: docs/sweeps.md
  text: '| k1 = k2 = ‖L‖ = 5.15e4 (20 sub-steps) | {} to {} | {} | {} | {} | {} | {} | {} | **{}** |'
  values:
  - from: observer_sweep
    column: observer.convergence_time
    where:
      variant: alongside_nonlinear
      slaves.observer.parameters.initial.0:
        max: 785.0
    reduce: min
    format: .3f
  - from: observer_sweep
    column: observer.convergence_time
    where:
      variant: alongside_nonlinear
      slaves.observer.parameters.initial.0:
        max: 785.0
    reduce: max
    format: .3f
  - from: observer_sweep
    column: observer.convergence_time
    where:
      variant: alongside_nonlinear
      slaves.observer.parameters.initial.0: 7854.0
    format: '#.4g'
  - from: observer_sweep
    column: observer.convergence_time
    where:
      variant: alongside_nonlinear
      slaves.observer.parameters.initial.0: 78540.0
    format: '#.4g'
  - from: observer_sweep
    column: observer.convergence_time
    where:
      variant: alongside_nonlinear
      slaves.observer.parameters.initial.0: 785400.0
    format: '#.4g'
  - from: observer_sweep
    column: observer.convergence_time
    where:
      variant: alongside_nonlinear
      slaves.observer.parameters.initial.0: 7854000.0
    format: '#.4g'
  - from: observer_sweep
    column: observer.convergence_time
    where:
      variant: alongside_nonlinear
      slaves.observer.parameters.initial.0: 78540000.0
    format: '#.4g'
  - from: observer_sweep
    column: observer.convergence_time
    where:
      variant: alongside_nonlinear
      slaves.observer.parameters.initial.0: 785400000.0
    format: '#.4g'
  - from: observer_sweep
    column: bounds.T_ftsmo
    where:
      variant: alongside_nonlinear
      slaves.observer.parameters.initial.0: 785400000.0
    format: .2e
- doc: docs/sweeps.md
  text: '  stays within {} s up to 3.16e4 rad at h = 0.1 ms, but its increments do not shrink steadily'
  values:
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_observer
      time.step: 0.0001
    reduce: max
    format: '#.3g'
- doc: docs/sweeps.md
  text: '  ({} to {} %, Wilson);'
  values:
  - from: robust_seed21
    file: summary.json
    key: robust.ci95.0
    format: .1f
    scale: 100.0
  - from: robust_seed21
    file: summary.json
    key: robust.ci95.1
    format: .1f
    scale: 100.0
# ---- the measurement study (docs/chattering.md): independent quantizers and rig-like sensing
- doc: docs/chattering.md
  text: '| none | {} | {} | {} | {} | {} | {} |'
  values:
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 0
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
    below: 1.0e-12
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: rig_sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 0
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
    below: 1.0e-12
  - from: measurement
    column: chattering.tip.ptp
    where:
      variant: sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 0
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
  - from: measurement
    column: chattering.tip.ptp
    where:
      variant: rig_sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 0
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
  - from: measurement
    column: chattering.torque.hp_rms
    where:
      variant: sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 0
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
  - from: measurement
    column: chattering.torque.hp_rms
    where:
      variant: rig_sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 0
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
- doc: docs/chattering.md
  text: '| delay 1 step | {} | {} | {} | {} | {} | {} |'
  values:
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 0
      slaves.tip_sensor.parameters.delay_steps: 1
    format: .1e
    below: 1.0e-12
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: rig_sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 0
      slaves.tip_sensor.parameters.delay_steps: 1
    format: .1e
    below: 1.0e-12
  - from: measurement
    column: chattering.tip.ptp
    where:
      variant: sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 0
      slaves.tip_sensor.parameters.delay_steps: 1
    format: .1e
  - from: measurement
    column: chattering.tip.ptp
    where:
      variant: rig_sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 0
      slaves.tip_sensor.parameters.delay_steps: 1
    format: .1e
  - from: measurement
    column: chattering.torque.hp_rms
    where:
      variant: sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 0
      slaves.tip_sensor.parameters.delay_steps: 1
    format: .1e
  - from: measurement
    column: chattering.torque.hp_rms
    where:
      variant: rig_sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 0
      slaves.tip_sensor.parameters.delay_steps: 1
    format: .1e
- doc: docs/chattering.md
  text: '| delay 2 steps | {} | {} | {} | {} | {} | {} |'
  values:
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 0
      slaves.tip_sensor.parameters.delay_steps: 2
    format: .1e
    below: 1.0e-12
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: rig_sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 0
      slaves.tip_sensor.parameters.delay_steps: 2
    format: .1e
    below: 1.0e-12
  - from: measurement
    column: chattering.tip.ptp
    where:
      variant: sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 0
      slaves.tip_sensor.parameters.delay_steps: 2
    format: .1e
  - from: measurement
    column: chattering.tip.ptp
    where:
      variant: rig_sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 0
      slaves.tip_sensor.parameters.delay_steps: 2
    format: .1e
  - from: measurement
    column: chattering.torque.hp_rms
    where:
      variant: sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 0
      slaves.tip_sensor.parameters.delay_steps: 2
    format: .1e
  - from: measurement
    column: chattering.torque.hp_rms
    where:
      variant: rig_sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 0
      slaves.tip_sensor.parameters.delay_steps: 2
    format: .1e
- doc: docs/chattering.md
  text: '| noise σ = 1e-5 rad | {} | {} | {} | {} | {} | {} |'
  values:
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: sat
      slaves.tip_sensor.parameters.noise_std: 1.0e-05
      slaves.tip_sensor.parameters.counts: 0
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
    below: 1.0e-12
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: rig_sat
      slaves.tip_sensor.parameters.noise_std: 1.0e-05
      slaves.tip_sensor.parameters.counts: 0
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
    below: 1.0e-12
  - from: measurement
    column: chattering.tip.ptp
    where:
      variant: sat
      slaves.tip_sensor.parameters.noise_std: 1.0e-05
      slaves.tip_sensor.parameters.counts: 0
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
  - from: measurement
    column: chattering.tip.ptp
    where:
      variant: rig_sat
      slaves.tip_sensor.parameters.noise_std: 1.0e-05
      slaves.tip_sensor.parameters.counts: 0
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
  - from: measurement
    column: chattering.torque.hp_rms
    where:
      variant: sat
      slaves.tip_sensor.parameters.noise_std: 1.0e-05
      slaves.tip_sensor.parameters.counts: 0
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
  - from: measurement
    column: chattering.torque.hp_rms
    where:
      variant: rig_sat
      slaves.tip_sensor.parameters.noise_std: 1.0e-05
      slaves.tip_sensor.parameters.counts: 0
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
- doc: docs/chattering.md
  text: '| noise σ = 1e-4 rad | {} | {} | {} | {} | {} | {} |'
  values:
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: sat
      slaves.tip_sensor.parameters.noise_std: 0.0001
      slaves.tip_sensor.parameters.counts: 0
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
    below: 1.0e-12
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: rig_sat
      slaves.tip_sensor.parameters.noise_std: 0.0001
      slaves.tip_sensor.parameters.counts: 0
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
    below: 1.0e-12
  - from: measurement
    column: chattering.tip.ptp
    where:
      variant: sat
      slaves.tip_sensor.parameters.noise_std: 0.0001
      slaves.tip_sensor.parameters.counts: 0
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
  - from: measurement
    column: chattering.tip.ptp
    where:
      variant: rig_sat
      slaves.tip_sensor.parameters.noise_std: 0.0001
      slaves.tip_sensor.parameters.counts: 0
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
  - from: measurement
    column: chattering.torque.hp_rms
    where:
      variant: sat
      slaves.tip_sensor.parameters.noise_std: 0.0001
      slaves.tip_sensor.parameters.counts: 0
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
  - from: measurement
    column: chattering.torque.hp_rms
    where:
      variant: rig_sat
      slaves.tip_sensor.parameters.noise_std: 0.0001
      slaves.tip_sensor.parameters.counts: 0
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
- doc: docs/chattering.md
  text: '| noise σ = 1e-3 rad | {} | {} | {} | {} | {} | {} |'
  values:
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: sat
      slaves.tip_sensor.parameters.noise_std: 0.001
      slaves.tip_sensor.parameters.counts: 0
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
    below: 1.0e-12
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: rig_sat
      slaves.tip_sensor.parameters.noise_std: 0.001
      slaves.tip_sensor.parameters.counts: 0
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
    below: 1.0e-12
  - from: measurement
    column: chattering.tip.ptp
    where:
      variant: sat
      slaves.tip_sensor.parameters.noise_std: 0.001
      slaves.tip_sensor.parameters.counts: 0
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
  - from: measurement
    column: chattering.tip.ptp
    where:
      variant: rig_sat
      slaves.tip_sensor.parameters.noise_std: 0.001
      slaves.tip_sensor.parameters.counts: 0
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
  - from: measurement
    column: chattering.torque.hp_rms
    where:
      variant: sat
      slaves.tip_sensor.parameters.noise_std: 0.001
      slaves.tip_sensor.parameters.counts: 0
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
  - from: measurement
    column: chattering.torque.hp_rms
    where:
      variant: rig_sat
      slaves.tip_sensor.parameters.noise_std: 0.001
      slaves.tip_sensor.parameters.counts: 0
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
- doc: docs/chattering.md
  text: '| encoder 16384 counts | {} | {} | {} | {} | {} | {} |'
  values:
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 16384
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
    below: 1.0e-12
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: rig_sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 16384
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
    below: 1.0e-12
  - from: measurement
    column: chattering.tip.ptp
    where:
      variant: sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 16384
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
  - from: measurement
    column: chattering.tip.ptp
    where:
      variant: rig_sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 16384
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
  - from: measurement
    column: chattering.torque.hp_rms
    where:
      variant: sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 16384
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
  - from: measurement
    column: chattering.torque.hp_rms
    where:
      variant: rig_sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 16384
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
- doc: docs/chattering.md
  text: '| encoder 4096 counts | {} | {} | {} | {} | {} | {} |'
  values:
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 4096
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
    below: 1.0e-12
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: rig_sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 4096
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
    below: 1.0e-12
  - from: measurement
    column: chattering.tip.ptp
    where:
      variant: sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 4096
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
  - from: measurement
    column: chattering.tip.ptp
    where:
      variant: rig_sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 4096
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
  - from: measurement
    column: chattering.torque.hp_rms
    where:
      variant: sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 4096
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
  - from: measurement
    column: chattering.torque.hp_rms
    where:
      variant: rig_sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 4096
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
- doc: docs/chattering.md
  text: '| encoder 1024 counts | {} | {} | {} | {} | {} | {} |'
  values:
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 1024
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
    below: 1.0e-12
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: rig_sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 1024
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
    below: 1.0e-12
  - from: measurement
    column: chattering.tip.ptp
    where:
      variant: sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 1024
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
  - from: measurement
    column: chattering.tip.ptp
    where:
      variant: rig_sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 1024
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
  - from: measurement
    column: chattering.torque.hp_rms
    where:
      variant: sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 1024
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
  - from: measurement
    column: chattering.torque.hp_rms
    where:
      variant: rig_sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 1024
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
- doc: docs/chattering.md
  text: '| sat, independent | {} | {} | {} | {} | {} / 48 |'
  values:
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: sat
      slaves.tip_sensor.parameters.counts: 0
    reduce: median
    format: .1e
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: sat
      slaves.tip_sensor.parameters.counts: 16384
    reduce: median
    format: .1e
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: sat
      slaves.tip_sensor.parameters.counts: 4096
    reduce: median
    format: .1e
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: sat
      slaves.tip_sensor.parameters.counts: 1024
    reduce: median
    format: .1e
  - from: measurement
    column: tip.settling_time
    where:
      variant: sat
    reduce: count
    format: .0f
- doc: docs/chattering.md
  text: '| sat, rig-like | {} | {} | {} | {} | {} / 48 |'
  values:
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: rig_sat
      slaves.tip_sensor.parameters.counts: 0
    reduce: median
    format: .1e
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: rig_sat
      slaves.tip_sensor.parameters.counts: 16384
    reduce: median
    format: .1e
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: rig_sat
      slaves.tip_sensor.parameters.counts: 4096
    reduce: median
    format: .1e
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: rig_sat
      slaves.tip_sensor.parameters.counts: 1024
    reduce: median
    format: .1e
  - from: measurement
    column: tip.settling_time
    where:
      variant: rig_sat
    reduce: count
    format: .0f
- doc: docs/chattering.md
  text: '| implicit, independent | {} | {} | {} | {} | {} / 48 |'
  values:
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: implicit
      slaves.tip_sensor.parameters.counts: 0
    reduce: median
    format: .1e
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: implicit
      slaves.tip_sensor.parameters.counts: 16384
    reduce: median
    format: .1e
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: implicit
      slaves.tip_sensor.parameters.counts: 4096
    reduce: median
    format: .1e
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: implicit
      slaves.tip_sensor.parameters.counts: 1024
    reduce: median
    format: .1e
  - from: measurement
    column: tip.settling_time
    where:
      variant: implicit
    reduce: count
    format: .0f
- doc: docs/chattering.md
  text: '| implicit, rig-like | {} | {} | {} | {} | {} / 48 |'
  values:
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: rig_implicit
      slaves.tip_sensor.parameters.counts: 0
    reduce: median
    format: .1e
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: rig_implicit
      slaves.tip_sensor.parameters.counts: 16384
    reduce: median
    format: .1e
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: rig_implicit
      slaves.tip_sensor.parameters.counts: 4096
    reduce: median
    format: .1e
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: rig_implicit
      slaves.tip_sensor.parameters.counts: 1024
    reduce: median
    format: .1e
  - from: measurement
    column: tip.settling_time
    where:
      variant: rig_implicit
    reduce: count
    format: .0f
- doc: docs/chattering.md
  text: 'own encoder: with 4096 counts (the rig''s hub encoder) and nothing else the tip keeps {} count RMS'
  values:
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 4096
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .2g
    scale: 651.8986469044033
- doc: docs/chattering.md
  text: and {} counts peak-to-peak, {} times the error that σ = 1e-4 rad of noise leaves. Noise
  values:
  - from: measurement
    column: chattering.tip.ptp
    where:
      variant: sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 4096
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .2g
    scale: 651.8986469044033
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 4096
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .0f
    divide:
      where:
        variant: sat
        slaves.tip_sensor.parameters.noise_std: 0.0001
        slaves.tip_sensor.parameters.counts: 0
        slaves.tip_sensor.parameters.delay_steps: 0
- doc: docs/chattering.md
  text: 'reduces it: with σ = 1e-3 rad on top of 4096 counts the tip RMS is {} to {} rad over the three'
  values:
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: sat
      slaves.tip_sensor.parameters.noise_std: 0.001
      slaves.tip_sensor.parameters.counts: 4096
    reduce: min
    format: .2e
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: sat
      slaves.tip_sensor.parameters.noise_std: 0.001
      slaves.tip_sensor.parameters.counts: 4096
    reduce: max
    format: .2e
- doc: docs/chattering.md
  text: 'delays, against {} to {} rad without the noise (dither: the noise decorrelates the'
  values:
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 4096
    reduce: min
    format: .1e
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 4096
    reduce: max
    format: .1e
- doc: docs/chattering.md
  text: With 4096 counts and nothing else the tip RMS is {} rad against {} ({} times
  values:
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: rig_sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 4096
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 4096
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 4096
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .2g
    divide:
      where:
        variant: rig_sat
        slaves.tip_sensor.parameters.noise_std: 0.0
        slaves.tip_sensor.parameters.counts: 4096
        slaves.tip_sensor.parameters.delay_steps: 0
- doc: docs/chattering.md
  text: smaller) with `sat`, {} against {} ({} times) with `implicit`; over the grid's 4096-count runs
  values:
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: rig_implicit
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 4096
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: implicit
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 4096
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: implicit
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 4096
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .2g
    divide:
      where:
        variant: rig_implicit
        slaves.tip_sensor.parameters.noise_std: 0.0
        slaves.tip_sensor.parameters.counts: 4096
        slaves.tip_sensor.parameters.delay_steps: 0
- doc: docs/chattering.md
  text: 'the median is {} times smaller (sat) and {} times (implicit). The torque pays for it: its'
  values:
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: sat
      slaves.tip_sensor.parameters.counts: 4096
    reduce: median
    format: .2g
    divide:
      where:
        variant: rig_sat
        slaves.tip_sensor.parameters.counts: 4096
  - from: measurement
    column: tip.steady_state_rms
    where:
      variant: implicit
      slaves.tip_sensor.parameters.counts: 4096
    reduce: median
    format: .2g
    divide:
      where:
        variant: rig_implicit
        slaves.tip_sensor.parameters.counts: 4096
- doc: docs/chattering.md
  text: high-pass RMS at 4096 counts is {} times the independent model's ({} against {} N m).
  values:
  - from: measurement
    column: chattering.torque.hp_rms
    where:
      variant: rig_sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 4096
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .2g
    divide:
      where:
        variant: sat
        slaves.tip_sensor.parameters.noise_std: 0.0
        slaves.tip_sensor.parameters.counts: 4096
        slaves.tip_sensor.parameters.delay_steps: 0
  - from: measurement
    column: chattering.torque.hp_rms
    where:
      variant: rig_sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 4096
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
  - from: measurement
    column: chattering.torque.hp_rms
    where:
      variant: sat
      slaves.tip_sensor.parameters.noise_std: 0.0
      slaves.tip_sensor.parameters.counts: 4096
      slaves.tip_sensor.parameters.delay_steps: 0
    format: .1e
- doc: README.md
  text: '  tip error at 4096 counts is {} times smaller with the paper''s sat, at {} times the torque''s chattering.'
  values:
  - from: measurement
    column: tip.steady_state_rms
    where: {variant: sat, slaves.tip_sensor.parameters.noise_std: 0.0, slaves.tip_sensor.parameters.counts: 4096, slaves.tip_sensor.parameters.delay_steps: 0}
    divide:
      where: {variant: rig_sat, slaves.tip_sensor.parameters.noise_std: 0.0, slaves.tip_sensor.parameters.counts: 4096, slaves.tip_sensor.parameters.delay_steps: 0}
    format: .2g
  - from: measurement
    column: chattering.torque.hp_rms
    where: {variant: rig_sat, slaves.tip_sensor.parameters.noise_std: 0.0, slaves.tip_sensor.parameters.counts: 4096, slaves.tip_sensor.parameters.delay_steps: 0}
    divide:
      where: {variant: sat, slaves.tip_sensor.parameters.noise_std: 0.0, slaves.tip_sensor.parameters.counts: 4096, slaves.tip_sensor.parameters.delay_steps: 0}
    format: .2g
# ---- the Monte Carlo table (docs/sweeps.md)
- doc: docs/sweeps.md
  text: '| proposed (nominal design, η = 30) | {} / {} ({} %) | {} to {} % | {} / {} / {} | {} s | {} right-half-plane zero, {} unstable, {} diverged, {} not settled, {} step size |'
  values:
  - from: montecarlo
    file: summary.json
    key:
    - proposed
    - settled
    format: .0f
  - from: montecarlo
    file: summary.json
    key:
    - proposed
    - runs
    format: .0f
  - from: montecarlo
    file: summary.json
    key:
    - proposed
    - fraction
    format: .0f
    scale: 100.0
  - from: montecarlo
    file: summary.json
    key:
    - proposed
    - ci95
    - 0
    format: .0f
    scale: 100.0
  - from: montecarlo
    file: summary.json
    key:
    - proposed
    - ci95
    - 1
    format: .0f
    scale: 100.0
  - from: montecarlo
    file: summary.json
    key:
    - proposed
    - seeds
    - '11'
    - settled
    format: .0f
  - from: montecarlo
    file: summary.json
    key:
    - proposed
    - seeds
    - '12'
    - settled
    format: .0f
  - from: montecarlo
    file: summary.json
    key:
    - proposed
    - seeds
    - '13'
    - settled
    format: .0f
  - from: montecarlo
    file: summary.json
    key:
    - proposed
    - median_settling_time
    format: .2f
  - from: montecarlo
    file: summary.json
    key:
    - proposed
    - not_settled
    - right-half-plane zero
    format: .0f
  - from: montecarlo
    file: summary.json
    key:
    - proposed
    - not_settled
    - unstable
    format: .0f
  - from: montecarlo
    file: summary.json
    key:
    - proposed
    - not_settled
    - diverged
    format: .0f
  - from: montecarlo
    file: summary.json
    key:
    - proposed
    - not_settled
    - not settled
    format: .0f
  - from: montecarlo
    file: summary.json
    key:
    - proposed
    - not_settled
    - step size
    format: .0f
    default: 0.0
- doc: docs/sweeps.md
  text: '| robust (`model.design: robust`, η = 30) | **{} / {}** ({} %) | {} to {} % | {} / {} / {} | {} s | none |'
  values:
  - from: montecarlo
    file: summary.json
    key:
    - robust
    - settled
    format: .0f
  - from: montecarlo
    file: summary.json
    key:
    - robust
    - runs
    format: .0f
  - from: montecarlo
    file: summary.json
    key:
    - robust
    - fraction
    format: .0f
    scale: 100.0
  - from: montecarlo
    file: summary.json
    key:
    - robust
    - ci95
    - 0
    format: .0f
    scale: 100.0
  - from: montecarlo
    file: summary.json
    key:
    - robust
    - ci95
    - 1
    format: .0f
    scale: 100.0
  - from: montecarlo
    file: summary.json
    key:
    - robust
    - seeds
    - '11'
    - settled
    format: .0f
  - from: montecarlo
    file: summary.json
    key:
    - robust
    - seeds
    - '12'
    - settled
    format: .0f
  - from: montecarlo
    file: summary.json
    key:
    - robust
    - seeds
    - '13'
    - settled
    format: .0f
  - from: montecarlo
    file: summary.json
    key:
    - robust
    - median_settling_time
    format: .2f
- doc: docs/sweeps.md
  text: '| SMC, canonical surface | {} / {} ({} %) | {} to {} % | {} / {} / {} | {} s | {} right-half-plane zero, {} unstable, {} not settled, {} step size |'
  values:
  - from: montecarlo
    file: summary.json
    key:
    - smc_canonical
    - settled
    format: .0f
  - from: montecarlo
    file: summary.json
    key:
    - smc_canonical
    - runs
    format: .0f
  - from: montecarlo
    file: summary.json
    key:
    - smc_canonical
    - fraction
    format: .0f
    scale: 100.0
  - from: montecarlo
    file: summary.json
    key:
    - smc_canonical
    - ci95
    - 0
    format: .0f
    scale: 100.0
  - from: montecarlo
    file: summary.json
    key:
    - smc_canonical
    - ci95
    - 1
    format: .0f
    scale: 100.0
  - from: montecarlo
    file: summary.json
    key:
    - smc_canonical
    - seeds
    - '11'
    - settled
    format: .0f
  - from: montecarlo
    file: summary.json
    key:
    - smc_canonical
    - seeds
    - '12'
    - settled
    format: .0f
  - from: montecarlo
    file: summary.json
    key:
    - smc_canonical
    - seeds
    - '13'
    - settled
    format: .0f
  - from: montecarlo
    file: summary.json
    key:
    - smc_canonical
    - median_settling_time
    format: .2f
  - from: montecarlo
    file: summary.json
    key:
    - smc_canonical
    - not_settled
    - right-half-plane zero
    format: .0f
  - from: montecarlo
    file: summary.json
    key:
    - smc_canonical
    - not_settled
    - unstable
    format: .0f
  - from: montecarlo
    file: summary.json
    key:
    - smc_canonical
    - not_settled
    - not settled
    format: .0f
  - from: montecarlo
    file: summary.json
    key:
    - smc_canonical
    - not_settled
    - step size
    format: .0f
# ---- the discretization study's tables (docs/chattering.md): every cell, the slopes of scaling.csv
- doc: docs/chattering.md
  text: '| proposed, sign | {} | {} | {} | {} | {} | {} | **{}** ({}) |'
  values:
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: proposed
      slaves.controller.parameters.switching: sign
      time.step: 0.0001
    format: .2e
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: proposed
      slaves.controller.parameters.switching: sign
      time.step: 0.0002
    format: .2e
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: proposed
      slaves.controller.parameters.switching: sign
      time.step: 0.0005
    format: .2e
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: proposed
      slaves.controller.parameters.switching: sign
      time.step: 0.001
    format: .2e
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: proposed
      slaves.controller.parameters.switching: sign
      time.step: 0.002
    format: .2e
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: proposed
      slaves.controller.parameters.switching: sign
      time.step: 0.005
    format: .2e
  - from: discretization
    file: scaling.csv
    column: slope_against_time.step
    where:
      series: proposed, sign
      column: chattering.surface.amplitude
    format: .2f
  - from: discretization
    file: scaling.csv
    column: r2
    where:
      series: proposed, sign
      column: chattering.surface.amplitude
    format: .4f
- doc: docs/chattering.md
  text: '| proposed, sat | {} | {} | {} | {} | {} | {} | {} ({}) |'
  values:
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: proposed
      slaves.controller.parameters.switching: sat
      time.step: 0.0001
    format: .1e
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: proposed
      slaves.controller.parameters.switching: sat
      time.step: 0.0002
    format: .1e
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: proposed
      slaves.controller.parameters.switching: sat
      time.step: 0.0005
    format: .1e
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: proposed
      slaves.controller.parameters.switching: sat
      time.step: 0.001
    format: .1e
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: proposed
      slaves.controller.parameters.switching: sat
      time.step: 0.002
    format: .2e
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: proposed
      slaves.controller.parameters.switching: sat
      time.step: 0.005
    format: .2e
  - from: discretization
    file: scaling.csv
    column: slope_against_time.step
    where:
      series: proposed, sat
      column: chattering.surface.amplitude
    format: .2f
  - from: discretization
    file: scaling.csv
    column: r2
    where:
      series: proposed, sat
      column: chattering.surface.amplitude
    format: .2f
- doc: docs/chattering.md
  text: '| proposed, implicit | {} | {} | {} | {} | {} | {} | **{}** ({}) |'
  values:
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: proposed
      slaves.controller.parameters.switching: implicit
      time.step: 0.0001
    format: .2e
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: proposed
      slaves.controller.parameters.switching: implicit
      time.step: 0.0002
    format: .2e
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: proposed
      slaves.controller.parameters.switching: implicit
      time.step: 0.0005
    format: .2e
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: proposed
      slaves.controller.parameters.switching: implicit
      time.step: 0.001
    format: .2e
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: proposed
      slaves.controller.parameters.switching: implicit
      time.step: 0.002
    format: .2e
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: proposed
      slaves.controller.parameters.switching: implicit
      time.step: 0.005
    format: .2e
  - from: discretization
    file: scaling.csv
    column: slope_against_time.step
    where:
      series: proposed, implicit
      column: chattering.surface.amplitude
    format: .2f
  - from: discretization
    file: scaling.csv
    column: r2
    where:
      series: proposed, implicit
      column: chattering.surface.amplitude
    format: .2f
- doc: docs/chattering.md
  text: '| SMC, sign | {} | {} | {} | {} | {} | {} | {} ({}) |'
  values:
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: smc_canonical
      slaves.controller.parameters.switching: sign
      time.step: 0.0001
    format: .2e
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: smc_canonical
      slaves.controller.parameters.switching: sign
      time.step: 0.0002
    format: .2e
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: smc_canonical
      slaves.controller.parameters.switching: sign
      time.step: 0.0005
    format: .2e
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: smc_canonical
      slaves.controller.parameters.switching: sign
      time.step: 0.001
    format: .2e
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: smc_canonical
      slaves.controller.parameters.switching: sign
      time.step: 0.002
    format: .2e
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: smc_canonical
      slaves.controller.parameters.switching: sign
      time.step: 0.005
    format: .2e
  - from: discretization
    file: scaling.csv
    column: slope_against_time.step
    where:
      series: smc_canonical, sign
      column: chattering.surface.amplitude
    format: .2f
  - from: discretization
    file: scaling.csv
    column: r2
    where:
      series: smc_canonical, sign
      column: chattering.surface.amplitude
    format: .4f
- doc: docs/chattering.md
  text: '| SMC, implicit | {} | {} | {} | {} | {} | {} | {} ({}) |'
  values:
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: smc_canonical
      slaves.controller.parameters.switching: implicit
      time.step: 0.0001
    format: .1e
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: smc_canonical
      slaves.controller.parameters.switching: implicit
      time.step: 0.0002
    format: .1e
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: smc_canonical
      slaves.controller.parameters.switching: implicit
      time.step: 0.0005
    format: .1e
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: smc_canonical
      slaves.controller.parameters.switching: implicit
      time.step: 0.001
    format: .1e
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: smc_canonical
      slaves.controller.parameters.switching: implicit
      time.step: 0.002
    format: .1e
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: smc_canonical
      slaves.controller.parameters.switching: implicit
      time.step: 0.005
    format: .1e
  - from: discretization
    file: scaling.csv
    column: slope_against_time.step
    where:
      series: smc_canonical, implicit
      column: chattering.surface.amplitude
    format: .2f
  - from: discretization
    file: scaling.csv
    column: r2
    where:
      series: smc_canonical, implicit
      column: chattering.surface.amplitude
    format: .4f
- doc: docs/chattering.md
  text: '| proposed, sign | {} | {} | {} | {} | {} | {} | {} |'
  values:
  - from: discretization
    column: chattering.torque.tv_rate
    where:
      variant: proposed
      slaves.controller.parameters.switching: sign
      time.step: 0.0001
    format: '#.3g'
  - from: discretization
    column: chattering.torque.tv_rate
    where:
      variant: proposed
      slaves.controller.parameters.switching: sign
      time.step: 0.0002
    format: '#.3g'
  - from: discretization
    column: chattering.torque.tv_rate
    where:
      variant: proposed
      slaves.controller.parameters.switching: sign
      time.step: 0.0005
    format: '#.3g'
  - from: discretization
    column: chattering.torque.tv_rate
    where:
      variant: proposed
      slaves.controller.parameters.switching: sign
      time.step: 0.001
    format: '#.3g'
  - from: discretization
    column: chattering.torque.tv_rate
    where:
      variant: proposed
      slaves.controller.parameters.switching: sign
      time.step: 0.002
    format: '#.3g'
  - from: discretization
    column: chattering.torque.tv_rate
    where:
      variant: proposed
      slaves.controller.parameters.switching: sign
      time.step: 0.005
    format: '#.3g'
  - from: discretization
    file: scaling.csv
    column: slope_against_time.step
    where:
      series: proposed, sign
      column: chattering.torque.tv_rate
    format: .2f
    minus_sign: unicode
- doc: docs/chattering.md
  text: '| proposed, implicit | {} | {} | {} | {} | {} | {} | {} |'
  values:
  - from: discretization
    column: chattering.torque.tv_rate
    where:
      variant: proposed
      slaves.controller.parameters.switching: implicit
      time.step: 0.0001
    format: .2e
  - from: discretization
    column: chattering.torque.tv_rate
    where:
      variant: proposed
      slaves.controller.parameters.switching: implicit
      time.step: 0.0002
    format: .2e
  - from: discretization
    column: chattering.torque.tv_rate
    where:
      variant: proposed
      slaves.controller.parameters.switching: implicit
      time.step: 0.0005
    format: .2e
  - from: discretization
    column: chattering.torque.tv_rate
    where:
      variant: proposed
      slaves.controller.parameters.switching: implicit
      time.step: 0.001
    format: .2e
  - from: discretization
    column: chattering.torque.tv_rate
    where:
      variant: proposed
      slaves.controller.parameters.switching: implicit
      time.step: 0.002
    format: .2e
  - from: discretization
    column: chattering.torque.tv_rate
    where:
      variant: proposed
      slaves.controller.parameters.switching: implicit
      time.step: 0.005
    format: .2e
  - from: discretization
    file: scaling.csv
    column: slope_against_time.step
    where:
      series: proposed, implicit
      column: chattering.torque.tv_rate
    format: .2f
    minus_sign: unicode
- doc: docs/chattering.md
  text: '| SMC, sign | {} | {} | {} | {} | {} | {} | {} |'
  values:
  - from: discretization
    column: chattering.torque.tv_rate
    where:
      variant: smc_canonical
      slaves.controller.parameters.switching: sign
      time.step: 0.0001
    format: '#.3g'
  - from: discretization
    column: chattering.torque.tv_rate
    where:
      variant: smc_canonical
      slaves.controller.parameters.switching: sign
      time.step: 0.0002
    format: '#.3g'
  - from: discretization
    column: chattering.torque.tv_rate
    where:
      variant: smc_canonical
      slaves.controller.parameters.switching: sign
      time.step: 0.0005
    format: '#.3g'
  - from: discretization
    column: chattering.torque.tv_rate
    where:
      variant: smc_canonical
      slaves.controller.parameters.switching: sign
      time.step: 0.001
    format: '#.3g'
  - from: discretization
    column: chattering.torque.tv_rate
    where:
      variant: smc_canonical
      slaves.controller.parameters.switching: sign
      time.step: 0.002
    format: '#.3g'
  - from: discretization
    column: chattering.torque.tv_rate
    where:
      variant: smc_canonical
      slaves.controller.parameters.switching: sign
      time.step: 0.005
    format: '#.3g'
  - from: discretization
    file: scaling.csv
    column: slope_against_time.step
    where:
      series: smc_canonical, sign
      column: chattering.torque.tv_rate
    format: .2f
    minus_sign: unicode
- doc: docs/chattering.md
  text: '| SMC, implicit | {} | {} | {} | {} | {} | {} | {} |'
  values:
  - from: discretization
    column: chattering.torque.tv_rate
    where:
      variant: smc_canonical
      slaves.controller.parameters.switching: implicit
      time.step: 0.0001
    format: .2e
  - from: discretization
    column: chattering.torque.tv_rate
    where:
      variant: smc_canonical
      slaves.controller.parameters.switching: implicit
      time.step: 0.0002
    format: .2e
  - from: discretization
    column: chattering.torque.tv_rate
    where:
      variant: smc_canonical
      slaves.controller.parameters.switching: implicit
      time.step: 0.0005
    format: .2e
  - from: discretization
    column: chattering.torque.tv_rate
    where:
      variant: smc_canonical
      slaves.controller.parameters.switching: implicit
      time.step: 0.001
    format: .2e
  - from: discretization
    column: chattering.torque.tv_rate
    where:
      variant: smc_canonical
      slaves.controller.parameters.switching: implicit
      time.step: 0.002
    format: .2e
  - from: discretization
    column: chattering.torque.tv_rate
    where:
      variant: smc_canonical
      slaves.controller.parameters.switching: implicit
      time.step: 0.005
    format: .2e
  - from: discretization
    file: scaling.csv
    column: slope_against_time.step
    where:
      series: smc_canonical, implicit
      column: chattering.torque.tv_rate
    format: .2f
    minus_sign: unicode
- doc: docs/chattering.md
  text: 'Ratio sign / implicit at h = 5 ms: **{}** for the proposed controller ({} / {}), {} for'
  values:
  - from: discretization
    column: chattering.torque.tv_rate
    where:
      variant: proposed
      slaves.controller.parameters.switching: sign
      time.step: 0.005
    format: .0f
    divide:
      where:
        variant: proposed
        slaves.controller.parameters.switching: implicit
        time.step: 0.005
  - from: discretization
    column: chattering.torque.tv_rate
    where:
      variant: proposed
      slaves.controller.parameters.switching: sign
      time.step: 0.005
    format: '#.3g'
  - from: discretization
    column: chattering.torque.tv_rate
    where:
      variant: proposed
      slaves.controller.parameters.switching: implicit
      time.step: 0.005
    format: .2e
  - from: discretization
    column: chattering.torque.tv_rate
    where:
      variant: smc_canonical
      slaves.controller.parameters.switching: sign
      time.step: 0.005
    format: .0f
    divide:
      where:
        variant: smc_canonical
        slaves.controller.parameters.switching: implicit
        time.step: 0.005
- doc: docs/chattering.md
  text: ({} to {} s proposed, {} to {} s SMC).
  values:
  - from: discretization
    column: tip.settling_time
    where:
      variant: proposed
    reduce: min
    format: .2f
  - from: discretization
    column: tip.settling_time
    where:
      variant: proposed
    reduce: max
    format: .2f
  - from: discretization
    column: tip.settling_time
    where:
      variant: smc_canonical
    reduce: min
    format: .2f
  - from: discretization
    column: tip.settling_time
    where:
      variant: smc_canonical
    reduce: max
    format: .2f
- doc: docs/chattering.md
  text: '  width O(h)): the sliding variable''s amplitude grows with slope {} (proposed) and {} (SMC), as'
  values:
  - from: discretization
    file: scaling.csv
    column: slope_against_time.step
    where:
      series: proposed, sign
      column: chattering.surface.amplitude
    format: .2f
  - from: discretization
    file: scaling.csv
    column: slope_against_time.step
    where:
      series: smc_canonical, sign
      column: chattering.surface.amplitude
    format: .2f
- doc: docs/chattering.md
  text: '  predicted. The torque switches at nearly every sample (its high-passed amplitude, {} to {} N m'
  values:
  - from: discretization
    column: chattering.torque.amplitude
    where:
      variant: proposed
      slaves.controller.parameters.switching: sign
    format: .0e
    reduce: min
  - from: discretization
    column: chattering.torque.amplitude
    where:
      variant: proposed
      slaves.controller.parameters.switching: sign
    format: .0e
    reduce: max
- doc: docs/chattering.md
  text: '  The chattering sits near Nyquist (dominant line {} kHz at h = 0.1 ms, {} Hz at 1 ms, {} Hz at'
  values:
  - from: discretization
    column: chattering.torque.dominant_hz
    where:
      variant: proposed
      slaves.controller.parameters.switching: sign
      time.step: 0.0001
    format: .1f
    scale: 0.001
  - from: discretization
    column: chattering.torque.dominant_hz
    where:
      variant: proposed
      slaves.controller.parameters.switching: sign
      time.step: 0.001
    format: .0f
  - from: discretization
    column: chattering.torque.dominant_hz
    where:
      variant: proposed
      slaves.controller.parameters.switching: sign
      time.step: 0.005
    format: .0f
- doc: docs/chattering.md
  text: '  chattering, input and output chattering drastically reduced): the torque''s variation is {} N m/s'
  values:
  - from: discretization
    column: chattering.torque.tv_rate
    where:
      variant: proposed
      slaves.controller.parameters.switching: implicit
      time.step:
        max: 0.002
    format: .0e
    reduce: max
- doc: docs/chattering.md
  text: '  step); at 5 ms it jumps {}× for the proposed controller.'
  values:
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: proposed
      slaves.controller.parameters.switching: implicit
      time.step: 0.005
    format: .0f
    divide:
      where:
        variant: proposed
        slaves.controller.parameters.switching: implicit
        time.step: 0.002
- doc: docs/chattering.md
  text: '  (c1 p h / 2)^(1/(1−p)) ∝ h² (measured {} and {} at 1 and 2 ms, ratio {}), and at'
  values:
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: proposed
      slaves.controller.parameters.switching: sat
      time.step: 0.001
    format: .1e
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: proposed
      slaves.controller.parameters.switching: sat
      time.step: 0.002
    format: .2e
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: proposed
      slaves.controller.parameters.switching: sat
      time.step: 0.002
    format: .1f
    divide:
      where:
        variant: proposed
        slaves.controller.parameters.switching: sat
        time.step: 0.001
- doc: docs/chattering.md
  text: '  h = 5 ms sat chatters more than sign (s3 amplitude {}, torque variation {} N m/s, tip'
  values:
  - from: discretization
    column: chattering.surface.amplitude
    where:
      variant: proposed
      slaves.controller.parameters.switching: sat
      time.step: 0.005
    format: .1e
  - from: discretization
    column: chattering.torque.tv_rate
    where:
      variant: proposed
      slaves.controller.parameters.switching: sat
      time.step: 0.005
    format: .2g
- doc: docs/chattering.md
  text: '  peak-to-peak {} rad against {} for sign). The implicit scheme treats that term implicitly'
  values:
  - from: discretization
    column: chattering.tip.ptp
    where:
      variant: proposed
      slaves.controller.parameters.switching: sat
      time.step: 0.005
    format: .1e
  - from: discretization
    column: chattering.tip.ptp
    where:
      variant: proposed
      slaves.controller.parameters.switching: sign
      time.step: 0.005
    format: .1e
- doc: docs/chattering.md
  text: '- The tip itself barely sees any of this at these gains: its peak-to-peak from 5 s is {} to'
  values:
  - from: discretization
    column: chattering.tip.ptp
    where:
      variant: proposed
      slaves.controller.parameters.switching: sign
    format: .1e
    reduce: min
- doc: docs/chattering.md
  text: '  {} rad for sign and implicit at every h (the disturbance''s own response), the plant filtering'
  values:
  - from: discretization
    column: chattering.tip.ptp
    where:
      variant: proposed
      slaves.controller.parameters.switching: implicit
    format: .1e
    reduce: max
- doc: docs/chattering.md
  text: '  the chattering out; the SMC''s tip keeps {} to {} rad from the disturbance.'
  values:
  - from: discretization
    column: chattering.tip.ptp
    where:
      variant: smc_canonical
    format: .1e
    reduce: min
  - from: discretization
    column: chattering.tip.ptp
    where:
      variant: smc_canonical
    format: .1e
    reduce: max
# ---- the discretization study in continuous time (docs/chattering.md)
- doc: docs/chattering.md
  text: 's3 amplitude {}, torque variation'
  values:
  - {from: discretization_reference, file: reference.json, key: [switching, sat, surface, amplitude], format: .2g}
- doc: docs/chattering.md
  text: '{} N m/s and tip peak-to-peak {} rad (tanh alike), against {}, {} and {} at h = 0.1 ms.'
  values:
  - {from: discretization_reference, file: reference.json, key: [switching, sat, torque, tv_rate], format: .3g}
  - {from: discretization_reference, file: reference.json, key: [switching, sat, tip, ptp], format: .3g}
  - {from: discretization, column: chattering.surface.amplitude, where: {variant: proposed, slaves.controller.parameters.switching: sat, time.step: 0.0001}, format: .2g}
  - {from: discretization, column: chattering.torque.tv_rate, where: {variant: proposed, slaves.controller.parameters.switching: sat, time.step: 0.0001}, format: .3g}
  - {from: discretization, column: chattering.tip.ptp, where: {variant: proposed, slaves.controller.parameters.switching: sat, time.step: 0.0001}, format: .2g}
# ---- the sliding limit of sign and implicit: sat(s/w) as w goes to 0 (docs/chattering.md)
- doc: docs/chattering.md
  text: '| proposed, s3 amplitude | {} | {} | {} | {} | {} | {} | {} | {} |'
  values:
  - {from: discretization_reference, file: reference.json, key: [boundary_layer, proposed, '0.05', surface, amplitude], format: .1g}
  - {from: discretization_reference, file: reference.json, key: [boundary_layer, proposed, '0.005', surface, amplitude], format: .1g}
  - {from: discretization_reference, file: reference.json, key: [boundary_layer, proposed, '0.0005', surface, amplitude], format: .1g}
  - {from: discretization_reference, file: reference.json, key: [boundary_layer, proposed, '5e-05', surface, amplitude], format: .1g}
  - {from: discretization_reference, file: reference.json, key: [boundary_layer, proposed, '5e-06', surface, amplitude], format: .1g}
  - {from: discretization_reference, file: reference.json, key: [boundary_layer, proposed, '5e-07', surface, amplitude], format: .1g}
  - {from: discretization_reference, file: reference.json, key: [boundary_layer, proposed, '5e-08', surface, amplitude], format: .1g}
  - {from: discretization_reference, file: reference.json, key: [boundary_layer, proposed, '5e-09', surface, amplitude], format: .1g}
- doc: docs/chattering.md
  text: '| proposed, torque variation (N m/s) | {} | {} | {} | {} | {} | {} | {} | {} |'
  values:
  - {from: discretization_reference, file: reference.json, key: [boundary_layer, proposed, '0.05', torque, tv_rate], format: .3e}
  - {from: discretization_reference, file: reference.json, key: [boundary_layer, proposed, '0.005', torque, tv_rate], format: .3e}
  - {from: discretization_reference, file: reference.json, key: [boundary_layer, proposed, '0.0005', torque, tv_rate], format: .3e}
  - {from: discretization_reference, file: reference.json, key: [boundary_layer, proposed, '5e-05', torque, tv_rate], format: .3e}
  - {from: discretization_reference, file: reference.json, key: [boundary_layer, proposed, '5e-06', torque, tv_rate], format: .3e}
  - {from: discretization_reference, file: reference.json, key: [boundary_layer, proposed, '5e-07', torque, tv_rate], format: .3e}
  - {from: discretization_reference, file: reference.json, key: [boundary_layer, proposed, '5e-08', torque, tv_rate], format: .3e}
  - {from: discretization_reference, file: reference.json, key: [boundary_layer, proposed, '5e-09', torque, tv_rate], format: .3e}
- doc: docs/chattering.md
  text: '| SMC, s amplitude | {} | {} | {} | {} | {} | {} | {} | {} |'
  values:
  - {from: discretization_reference, file: reference.json, key: [boundary_layer, smc_canonical, '0.05', surface, amplitude], format: .1g}
  - {from: discretization_reference, file: reference.json, key: [boundary_layer, smc_canonical, '0.005', surface, amplitude], format: .1g}
  - {from: discretization_reference, file: reference.json, key: [boundary_layer, smc_canonical, '0.0005', surface, amplitude], format: .1g}
  - {from: discretization_reference, file: reference.json, key: [boundary_layer, smc_canonical, '5e-05', surface, amplitude], format: .1g}
  - {from: discretization_reference, file: reference.json, key: [boundary_layer, smc_canonical, '5e-06', surface, amplitude], format: .1g}
  - {from: discretization_reference, file: reference.json, key: [boundary_layer, smc_canonical, '5e-07', surface, amplitude], format: .1g}
  - {from: discretization_reference, file: reference.json, key: [boundary_layer, smc_canonical, '5e-08', surface, amplitude], format: .1g}
  - {from: discretization_reference, file: reference.json, key: [boundary_layer, smc_canonical, '5e-09', surface, amplitude], format: .1g}
- doc: docs/chattering.md
  text: '| SMC, torque variation (N m/s) | {} | {} | {} | {} | {} | {} | {} | {} |'
  values:
  - {from: discretization_reference, file: reference.json, key: [boundary_layer, smc_canonical, '0.05', torque, tv_rate], format: .3e}
  - {from: discretization_reference, file: reference.json, key: [boundary_layer, smc_canonical, '0.005', torque, tv_rate], format: .3e}
  - {from: discretization_reference, file: reference.json, key: [boundary_layer, smc_canonical, '0.0005', torque, tv_rate], format: .3e}
  - {from: discretization_reference, file: reference.json, key: [boundary_layer, smc_canonical, '5e-05', torque, tv_rate], format: .3e}
  - {from: discretization_reference, file: reference.json, key: [boundary_layer, smc_canonical, '5e-06', torque, tv_rate], format: .3e}
  - {from: discretization_reference, file: reference.json, key: [boundary_layer, smc_canonical, '5e-07', torque, tv_rate], format: .3e}
  - {from: discretization_reference, file: reference.json, key: [boundary_layer, smc_canonical, '5e-08', torque, tv_rate], format: .3e}
  - {from: discretization_reference, file: reference.json, key: [boundary_layer, smc_canonical, '5e-09', torque, tv_rate], format: .3e}
# the same rows at rtol 1e-9
- doc: docs/chattering.md
  text: '| proposed, s3 amplitude | {} | {} | {} | {} | {} | {} | {} | {} |'
  values:
  - {from: discretization_reference_tight, file: reference.json, key: [boundary_layer, proposed, '0.05', surface, amplitude], format: .1g}
  - {from: discretization_reference_tight, file: reference.json, key: [boundary_layer, proposed, '0.005', surface, amplitude], format: .1g}
  - {from: discretization_reference_tight, file: reference.json, key: [boundary_layer, proposed, '0.0005', surface, amplitude], format: .1g}
  - {from: discretization_reference_tight, file: reference.json, key: [boundary_layer, proposed, '5e-05', surface, amplitude], format: .1g}
  - {from: discretization_reference_tight, file: reference.json, key: [boundary_layer, proposed, '5e-06', surface, amplitude], format: .1g}
  - {from: discretization_reference_tight, file: reference.json, key: [boundary_layer, proposed, '5e-07', surface, amplitude], format: .1g}
  - {from: discretization_reference_tight, file: reference.json, key: [boundary_layer, proposed, '5e-08', surface, amplitude], format: .1g}
  - {from: discretization_reference_tight, file: reference.json, key: [boundary_layer, proposed, '5e-09', surface, amplitude], format: .1g}
- doc: docs/chattering.md
  text: '| proposed, torque variation (N m/s) | {} | {} | {} | {} | {} | {} | {} | {} |'
  values:
  - {from: discretization_reference_tight, file: reference.json, key: [boundary_layer, proposed, '0.05', torque, tv_rate], format: .3e}
  - {from: discretization_reference_tight, file: reference.json, key: [boundary_layer, proposed, '0.005', torque, tv_rate], format: .3e}
  - {from: discretization_reference_tight, file: reference.json, key: [boundary_layer, proposed, '0.0005', torque, tv_rate], format: .3e}
  - {from: discretization_reference_tight, file: reference.json, key: [boundary_layer, proposed, '5e-05', torque, tv_rate], format: .3e}
  - {from: discretization_reference_tight, file: reference.json, key: [boundary_layer, proposed, '5e-06', torque, tv_rate], format: .3e}
  - {from: discretization_reference_tight, file: reference.json, key: [boundary_layer, proposed, '5e-07', torque, tv_rate], format: .3e}
  - {from: discretization_reference_tight, file: reference.json, key: [boundary_layer, proposed, '5e-08', torque, tv_rate], format: .3e}
  - {from: discretization_reference_tight, file: reference.json, key: [boundary_layer, proposed, '5e-09', torque, tv_rate], format: .3e}
- doc: docs/chattering.md
  text: '| SMC, s amplitude | {} | {} | {} | {} | {} | {} | {} | {} |'
  values:
  - {from: discretization_reference_tight, file: reference.json, key: [boundary_layer, smc_canonical, '0.05', surface, amplitude], format: .1g}
  - {from: discretization_reference_tight, file: reference.json, key: [boundary_layer, smc_canonical, '0.005', surface, amplitude], format: .1g}
  - {from: discretization_reference_tight, file: reference.json, key: [boundary_layer, smc_canonical, '0.0005', surface, amplitude], format: .1g}
  - {from: discretization_reference_tight, file: reference.json, key: [boundary_layer, smc_canonical, '5e-05', surface, amplitude], format: .1g}
  - {from: discretization_reference_tight, file: reference.json, key: [boundary_layer, smc_canonical, '5e-06', surface, amplitude], format: .1g}
  - {from: discretization_reference_tight, file: reference.json, key: [boundary_layer, smc_canonical, '5e-07', surface, amplitude], format: .1g}
  - {from: discretization_reference_tight, file: reference.json, key: [boundary_layer, smc_canonical, '5e-08', surface, amplitude], format: .1g}
  - {from: discretization_reference_tight, file: reference.json, key: [boundary_layer, smc_canonical, '5e-09', surface, amplitude], format: .1g}
- doc: docs/chattering.md
  text: '| SMC, torque variation (N m/s) | {} | {} | {} | {} | {} | {} | {} | {} |'
  values:
  - {from: discretization_reference_tight, file: reference.json, key: [boundary_layer, smc_canonical, '0.05', torque, tv_rate], format: .3e}
  - {from: discretization_reference_tight, file: reference.json, key: [boundary_layer, smc_canonical, '0.005', torque, tv_rate], format: .3e}
  - {from: discretization_reference_tight, file: reference.json, key: [boundary_layer, smc_canonical, '0.0005', torque, tv_rate], format: .3e}
  - {from: discretization_reference_tight, file: reference.json, key: [boundary_layer, smc_canonical, '5e-05', torque, tv_rate], format: .3e}
  - {from: discretization_reference_tight, file: reference.json, key: [boundary_layer, smc_canonical, '5e-06', torque, tv_rate], format: .3e}
  - {from: discretization_reference_tight, file: reference.json, key: [boundary_layer, smc_canonical, '5e-07', torque, tv_rate], format: .3e}
  - {from: discretization_reference_tight, file: reference.json, key: [boundary_layer, smc_canonical, '5e-08', torque, tv_rate], format: .3e}
  - {from: discretization_reference_tight, file: reference.json, key: [boundary_layer, smc_canonical, '5e-09', torque, tv_rate], format: .3e}
- doc: docs/chattering.md
  text: '- The SMC''s s scales with w from 5e-4 down (amplitude {} w at 5e-9; inside the layer'
  values:
  - {from: discretization_reference, file: reference.json, key: [limit, smc_canonical, surface.amplitude_per_width], format: .1e}
- doc: docs/chattering.md
  text: '  s ≈ w d / (k + λw)), and its torque variation converges to {} N m/s: what implicit'
  values:
  - {from: discretization_reference, file: reference.json, key: [limit, smc_canonical, torque.tv_rate], format: .3e}
- doc: docs/chattering.md
  text: '  w = 5e-7 down it scales with w (amplitude {} w at 5e-9), and the torque variation'
  values:
  - {from: discretization_reference, file: reference.json, key: [limit, proposed, surface.amplitude_per_width], format: .1e}
- doc: docs/chattering.md
  text: '  converges to {} N m/s (the last tenfold narrowing moves it by {} of itself): what'
  values:
  - {from: discretization_reference, file: reference.json, key: [limit, proposed, torque.tv_rate], format: .4g}
  - {from: discretization_reference, file: reference.json, key: [limit, proposed, torque.tv_rate_change], format: .2g}
- doc: docs/chattering.md
  text: '- The tip''s limits are {} rad (proposed) and {} rad (SMC): the disturbance''s own'
  values:
  - {from: discretization_reference, file: reference.json, key: [limit, proposed, tip.ptp], format: .3g}
  - {from: discretization_reference, file: reference.json, key: [limit, smc_canonical, tip.ptp], format: .2e}
- doc: docs/chattering.md
  text: '  1e-9 on the states): at w = 5e-10 (`--layers 9`) the proposed controller''s s3 amplitude is {}'
  values:
  - {from: discretization_reference_9, file: reference.json, key: [limit, proposed, surface.amplitude], format: .1g}
- doc: docs/chattering.md
  text: '  instead of the {} the scaling gives, and its torque variation {} N m/s.'
  values:
  - {from: discretization_reference, file: reference.json, key: [limit, proposed, surface.amplitude], format: .1g, scale: 0.1}
  - {from: discretization_reference_9, file: reference.json, key: [limit, proposed, torque.tv_rate], format: .4g}
- doc: docs/chattering.md
  text: '  switching gives at h = 0.1 ms ({}), where sign gives {} N m/s.'
  values:
  - {from: discretization, column: chattering.torque.tv_rate, where: {variant: smc_canonical, slaves.controller.parameters.switching: implicit, time.step: 0.0001}, format: .2e}
  - {from: discretization, column: chattering.torque.tv_rate, where: {variant: smc_canonical, slaves.controller.parameters.switching: sign, time.step: 0.0001}, format: .3g}
- doc: docs/chattering.md
  text: '  implicit switching gives at h = 0.1 ms ({}), where sign gives {} N m/s.'
  values:
  - {from: discretization, column: chattering.torque.tv_rate, where: {variant: proposed, slaves.controller.parameters.switching: implicit, time.step: 0.0001}, format: .3g}
  - {from: discretization, column: chattering.torque.tv_rate, where: {variant: proposed, slaves.controller.parameters.switching: sign, time.step: 0.0001}, format: .3g}
# ---- the fixed-time study's other settings in continuous time (docs/sweeps.md)
- doc: docs/sweeps.md
  text: '| plant_states, continuous time (Radau) | {} | {} | {} | {} | {} | {} | {} | {} | {} |'
  values:
  - from: reference_plant_states
    file: reference.json
    key:
    - series
    - plant_states
    - '0.01'
    - abs_band_time
    format: '#.4g'
  - from: reference_plant_states
    file: reference.json
    key:
    - series
    - plant_states
    - '0.1'
    - abs_band_time
    format: '#.4g'
  - from: reference_plant_states
    file: reference.json
    key:
    - series
    - plant_states
    - '1'
    - abs_band_time
    format: '#.4g'
  - from: reference_plant_states
    file: reference.json
    key:
    - series
    - plant_states
    - '10'
    - abs_band_time
    format: '#.4g'
  - from: reference_plant_states
    file: reference.json
    key:
    - series
    - plant_states
    - '100'
    - abs_band_time
    format: '#.4g'
  - from: reference_plant_states
    file: reference.json
    key:
    - series
    - plant_states
    - '1000'
    - abs_band_time
    format: '#.4g'
  - from: reference_plant_states
    file: reference.json
    key:
    - series
    - plant_states
    - '10000'
    - abs_band_time
    format: '#.4g'
  - from: reference_plant_states
    file: reference.json
    key:
    - series
    - plant_states
    - '31622.8'
    - abs_band_time
    format: '#.4g'
  - from: reference_plant_states
    file: reference.json
    key:
    - series
    - plant_states
    - '100000'
    - abs_band_time
    format: '#.4g'
- doc: docs/sweeps.md
  text: '| plant_states, continuous time | {} | {} | {} | {} | {} | {} | {} |'
  values:
  - from: reference_plant_states
    file: reference.json
    key:
    - series_increments
    - plant_states
    - '0.1'
    format: .2f
  - from: reference_plant_states
    file: reference.json
    key:
    - series_increments
    - plant_states
    - '1'
    format: .2f
  - from: reference_plant_states
    file: reference.json
    key:
    - series_increments
    - plant_states
    - '10'
    format: .2f
  - from: reference_plant_states
    file: reference.json
    key:
    - series_increments
    - plant_states
    - '100'
    format: .2f
  - from: reference_plant_states
    file: reference.json
    key:
    - series_increments
    - plant_states
    - '1000'
    format: .2f
  - from: reference_plant_states
    file: reference.json
    key:
    - series_increments
    - plant_states
    - '10000'
    format: .2f
  - from: reference_plant_states
    file: reference.json
    key:
    - series_increments
    - plant_states
    - '100000'
    format: .2f
# ---- the observer loop in continuous time: the row, and the same row at a tenth of the tolerance
- doc: docs/sweeps.md
  text: '| plant_observer, continuous time (Radau) | {} | {} | {} | {} | {} | {} | {} | {} | {} |'
  values:
  - {from: reference_plant_observer, file: reference.json, key: [series, plant_observer, '0.01', abs_band_time], format: '#.4g'}
  - {from: reference_plant_observer, file: reference.json, key: [series, plant_observer, '0.1', abs_band_time], format: '#.4g'}
  - {from: reference_plant_observer, file: reference.json, key: [series, plant_observer, '1', abs_band_time], format: '#.4g'}
  - {from: reference_plant_observer, file: reference.json, key: [series, plant_observer, '10', abs_band_time], format: '#.4g'}
  - {from: reference_plant_observer, file: reference.json, key: [series, plant_observer, '100', abs_band_time], format: '#.4g'}
  - {from: reference_plant_observer, file: reference.json, key: [series, plant_observer, '1000', abs_band_time], format: '#.4g'}
  - {from: reference_plant_observer, file: reference.json, key: [series, plant_observer, '10000', abs_band_time], format: '#.4g'}
  - {from: reference_plant_observer, file: reference.json, key: [series, plant_observer, '31622.8', abs_band_time], format: '#.4g'}
  - {from: reference_plant_observer, file: reference.json, key: [series, plant_observer, '100000', abs_band_time], format: '#.4g'}
- doc: docs/sweeps.md
  text: '| plant_observer, continuous time (Radau) | {} | {} | {} | {} | {} | {} | {} | {} | {} |'
  values:
  - {from: reference_plant_observer, file: reference.json, key: [check, plant_observer, points, '0.01', abs_band_time], format: '#.4g'}
  - {from: reference_plant_observer, file: reference.json, key: [check, plant_observer, points, '0.1', abs_band_time], format: '#.4g'}
  - {from: reference_plant_observer, file: reference.json, key: [check, plant_observer, points, '1', abs_band_time], format: '#.4g'}
  - {from: reference_plant_observer, file: reference.json, key: [check, plant_observer, points, '10', abs_band_time], format: '#.4g'}
  - {from: reference_plant_observer, file: reference.json, key: [check, plant_observer, points, '100', abs_band_time], format: '#.4g'}
  - {from: reference_plant_observer, file: reference.json, key: [check, plant_observer, points, '1000', abs_band_time], format: '#.4g'}
  - {from: reference_plant_observer, file: reference.json, key: [check, plant_observer, points, '10000', abs_band_time], format: '#.4g'}
  - {from: reference_plant_observer, file: reference.json, key: [check, plant_observer, points, '31622.8', abs_band_time], format: '#.4g'}
  - {from: reference_plant_observer, file: reference.json, key: [check, plant_observer, points, '100000', abs_band_time], format: '#.4g'}
- doc: docs/sweeps.md
  text: '| plant_observer, continuous time | {} | {} | {} | {} | {} | {} | {} |'
  values:
  - {from: reference_plant_observer, file: reference.json, key: [series_increments, plant_observer, '0.1'], format: .2f, minus_sign: unicode}
  - {from: reference_plant_observer, file: reference.json, key: [series_increments, plant_observer, '1'], format: .2f, minus_sign: unicode}
  - {from: reference_plant_observer, file: reference.json, key: [series_increments, plant_observer, '10'], format: .2f, minus_sign: unicode}
  - {from: reference_plant_observer, file: reference.json, key: [series_increments, plant_observer, '100'], format: .2f, minus_sign: unicode}
  - {from: reference_plant_observer, file: reference.json, key: [series_increments, plant_observer, '1000'], format: .2f, minus_sign: unicode}
  - {from: reference_plant_observer, file: reference.json, key: [series_increments, plant_observer, '10000'], format: .2f, minus_sign: unicode}
  - {from: reference_plant_observer, file: reference.json, key: [series_increments, plant_observer, '100000'], format: .2f, minus_sign: unicode}
- doc: docs/sweeps.md
  text: 'most {} s apart; at rtol 1e-8 the time from 1e3 rad is off in the second decimal). It matches'
  values:
  - {from: reference_plant_observer, file: reference.json, key: [check, plant_observer, max_difference], format: .1e}
- doc: docs/sweeps.md
  text: '10 rad {} s in continuous time, {} s at 0.1 ms; from 1e3 rad {} s and {} s).'
  values:
  - {from: reference_plant_observer, file: reference.json, key: [series, plant_observer, '10', abs_band_time], format: '#.4g'}
  - {from: fixed_time, column: tip.abs_band_time, where: {variant: plant_observer, signals.theta_d.value: 10.0, time.step: 0.0001}, format: '#.4g'}
  - {from: reference_plant_observer, file: reference.json, key: [series, plant_observer, '1000', abs_band_time], format: '#.4g'}
  - {from: fixed_time, column: tip.abs_band_time, where: {variant: plant_observer, signals.theta_d.value: 1000.0, time.step: 0.0001}, format: '#.4g'}
- doc: docs/sweeps.md
  text: '  1e4 rad. In continuous time its decade costs are as irregular ({} s for the decade ending'
  values:
  - {from: reference_plant_observer, file: reference.json, key: [series_increments, plant_observer, '10000'], format: .2f, minus_sign: unicode}
- doc: docs/sweeps.md
  text: '  at 1e4 rad, {} s for the next; rows above): the irregularity is the loop''s, not the step''s,'
  values:
  - {from: reference_plant_observer, file: reference.json, key: [series_increments, plant_observer, '100000'], format: .2f}
- doc: docs/sweeps.md
  text: '  and the time has not levelled off by 1e5 rad ({} s). It is faster than the loop on true states'
  values:
  - {from: reference_plant_observer, file: reference.json, key: [series, plant_observer, '100000', abs_band_time], format: '#.4g'}
- doc: docs/sweeps.md
  text: '1e6 rad Radau stops at a time that depends on the tolerance ({} s at rtol 1e-9, {} s at'
  values:
  - {from: reference_plant_observer_far, file: reference.json, key: [series, plant_observer, '1e+06', failed_at], format: .3g}
  - {from: reference_plant_observer_far, file: reference.json, key: [check, plant_observer, points, '1e+06', failed_at], format: .3g}
- doc: docs/sweeps.md
  text: 'the solver''s limit, not shown to be the loop''s. From 1e7 rad it stops at {} ms at rtol 1e-9'
  values:
  - {from: reference_plant_observer_far, file: reference.json, key: [series, plant_observer, '1e+07', failed_at], format: .4g, scale: 1000.0}
- doc: docs/sweeps.md
  text: 'and {} ms at 1e-10, with the same state, grown by orders of magnitude within the first'
  values:
  - {from: reference_plant_observer_far, file: reference.json, key: [check, plant_observer, points, '1e+07', failed_at], format: .4g, scale: 1000.0}
# ---- numbers of docs/sweeps.md's text that repeat a registered table cell
- doc: docs/sweeps.md
  text: '  ({} s for the decade ending at 1e4 rad): the data neither shows fixed-time behaviour nor excludes it'
  values:
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_observer
      signals.theta_d.value: 10000.0
      time.step: 0.0001
    format: .2f
    minus_sign: unicode
    minus:
      where:
        variant: plant_observer
        signals.theta_d.value: 1000.0
        time.step: 0.0001
- doc: docs/sweeps.md
  text: Up to 785 rad the time ({} s) is set by the estimate's bias from the unmodelled second mode, not
  values:
  - from: observer_sweep
    column: observer.convergence_time
    where:
      variant: alongside_linear
      slaves.observer.parameters.initial.0: 785.0
    format: .2f
- doc: docs/sweeps.md
  text: '| robust (`model.design: robust`, η = 30) | {} / {} | {} to {} % | {} s | {} unstable (seed 31, sample 23; not settled at h = 0.1 ms either) |'
  values:
  - from: robust_1000
    file: summary.json
    key: robust.settled
    format: .0f
    scale: 1.0
  - from: robust_1000
    file: summary.json
    key: robust.runs
    format: .0f
    scale: 1.0
  - from: robust_1000
    file: summary.json
    key: robust.ci95.0
    format: .2f
    scale: 100.0
  - from: robust_1000
    file: summary.json
    key: robust.ci95.1
    format: .2f
    scale: 100.0
  - from: robust_1000
    file: summary.json
    key: robust.median_settling_time
    format: .2f
    scale: 1.0
  - from: robust_1000
    file: summary.json
    key: robust.not_settled.unstable
    format: .0f
    scale: 1.0
    default: 0.0
- doc: docs/sweeps.md
  text: '| ±10 % | {} / {} | {} to {} % | {} s | {} / {} | {} to {} % | {} s | {} |'
  values:
  - from: box_10
    file: summary.json
    key: proposed.settled
    format: .0f
    scale: 1.0
  - from: box_10
    file: summary.json
    key: proposed.runs
    format: .0f
    scale: 1.0
  - from: box_10
    file: summary.json
    key: proposed.ci95.0
    format: .1f
    scale: 100.0
  - from: box_10
    file: summary.json
    key: proposed.ci95.1
    format: .1f
    scale: 100.0
  - from: box_10
    file: summary.json
    key: proposed.median_settling_time
    format: .2f
    scale: 1.0
  - from: box_10
    file: summary.json
    key: robust.settled
    format: .0f
    scale: 1.0
  - from: box_10
    file: summary.json
    key: robust.runs
    format: .0f
    scale: 1.0
  - from: box_10
    file: summary.json
    key: robust.ci95.0
    format: .1f
    scale: 100.0
  - from: box_10
    file: summary.json
    key: robust.ci95.1
    format: .1f
    scale: 100.0
  - from: box_10
    file: summary.json
    key: robust.median_settling_time
    format: .2f
    scale: 1.0
  - from: box_10
    file: summary.json
    key: robust.runs
    format: .0f
    scale: 1.0
    minus:
      key: robust.settled
      file: summary.json
- doc: docs/sweeps.md
  text: '| ±15 % | {} / {} | {} to {} % | {} s | {} / {} | {} to {} % | {} s | {} |'
  values:
  - from: box_15
    file: summary.json
    key: proposed.settled
    format: .0f
    scale: 1.0
  - from: box_15
    file: summary.json
    key: proposed.runs
    format: .0f
    scale: 1.0
  - from: box_15
    file: summary.json
    key: proposed.ci95.0
    format: .1f
    scale: 100.0
  - from: box_15
    file: summary.json
    key: proposed.ci95.1
    format: .1f
    scale: 100.0
  - from: box_15
    file: summary.json
    key: proposed.median_settling_time
    format: .2f
    scale: 1.0
  - from: box_15
    file: summary.json
    key: robust.settled
    format: .0f
    scale: 1.0
  - from: box_15
    file: summary.json
    key: robust.runs
    format: .0f
    scale: 1.0
  - from: box_15
    file: summary.json
    key: robust.ci95.0
    format: .1f
    scale: 100.0
  - from: box_15
    file: summary.json
    key: robust.ci95.1
    format: .1f
    scale: 100.0
  - from: box_15
    file: summary.json
    key: robust.median_settling_time
    format: .2f
    scale: 1.0
  - from: box_15
    file: summary.json
    key: robust.runs
    format: .0f
    scale: 1.0
    minus:
      key: robust.settled
      file: summary.json
- doc: docs/sweeps.md
  text: '| ±20 % | {} / {} | {} to {} % | {} s | {} / {} | {} to {} % | {} s | {} |'
  values:
  - from: box_20
    file: summary.json
    key: proposed.settled
    format: .0f
    scale: 1.0
  - from: box_20
    file: summary.json
    key: proposed.runs
    format: .0f
    scale: 1.0
  - from: box_20
    file: summary.json
    key: proposed.ci95.0
    format: .1f
    scale: 100.0
  - from: box_20
    file: summary.json
    key: proposed.ci95.1
    format: .1f
    scale: 100.0
  - from: box_20
    file: summary.json
    key: proposed.median_settling_time
    format: .2f
    scale: 1.0
  - from: box_20
    file: summary.json
    key: robust.settled
    format: .0f
    scale: 1.0
  - from: box_20
    file: summary.json
    key: robust.runs
    format: .0f
    scale: 1.0
  - from: box_20
    file: summary.json
    key: robust.ci95.0
    format: .1f
    scale: 100.0
  - from: box_20
    file: summary.json
    key: robust.ci95.1
    format: .1f
    scale: 100.0
  - from: box_20
    file: summary.json
    key: robust.median_settling_time
    format: .2f
    scale: 1.0
  - from: box_20
    file: summary.json
    key: robust.runs
    format: .0f
    scale: 1.0
    minus:
      key: robust.settled
      file: summary.json
- doc: docs/sweeps.md
  text: '| ±25 % | {} / {} | {} to {} % | {} s | {} / {} | {} to {} % | {} s | {} |'
  values:
  - from: box_25
    file: summary.json
    key: proposed.settled
    format: .0f
    scale: 1.0
  - from: box_25
    file: summary.json
    key: proposed.runs
    format: .0f
    scale: 1.0
  - from: box_25
    file: summary.json
    key: proposed.ci95.0
    format: .1f
    scale: 100.0
  - from: box_25
    file: summary.json
    key: proposed.ci95.1
    format: .1f
    scale: 100.0
  - from: box_25
    file: summary.json
    key: proposed.median_settling_time
    format: .2f
    scale: 1.0
  - from: box_25
    file: summary.json
    key: robust.settled
    format: .0f
    scale: 1.0
  - from: box_25
    file: summary.json
    key: robust.runs
    format: .0f
    scale: 1.0
  - from: box_25
    file: summary.json
    key: robust.ci95.0
    format: .1f
    scale: 100.0
  - from: box_25
    file: summary.json
    key: robust.ci95.1
    format: .1f
    scale: 100.0
  - from: box_25
    file: summary.json
    key: robust.median_settling_time
    format: .2f
    scale: 1.0
  - from: box_25
    file: summary.json
    key: robust.runs
    format: .0f
    scale: 1.0
    minus:
      key: robust.settled
      file: summary.json
- doc: docs/sweeps.md
  text: '| ±30 % | {} / {} | {} to {} % | {} s | {} / {} | {} to {} % | {} s | {} |'
  values:
  - from: box_30
    file: summary.json
    key: proposed.settled
    format: .0f
    scale: 1.0
  - from: box_30
    file: summary.json
    key: proposed.runs
    format: .0f
    scale: 1.0
  - from: box_30
    file: summary.json
    key: proposed.ci95.0
    format: .1f
    scale: 100.0
  - from: box_30
    file: summary.json
    key: proposed.ci95.1
    format: .1f
    scale: 100.0
  - from: box_30
    file: summary.json
    key: proposed.median_settling_time
    format: .2f
    scale: 1.0
  - from: box_30
    file: summary.json
    key: robust.settled
    format: .0f
    scale: 1.0
  - from: box_30
    file: summary.json
    key: robust.runs
    format: .0f
    scale: 1.0
  - from: box_30
    file: summary.json
    key: robust.ci95.0
    format: .1f
    scale: 100.0
  - from: box_30
    file: summary.json
    key: robust.ci95.1
    format: .1f
    scale: 100.0
  - from: box_30
    file: summary.json
    key: robust.median_settling_time
    format: .2f
    scale: 1.0
  - from: box_30
    file: summary.json
    key: robust.runs
    format: .0f
    scale: 1.0
    minus:
      key: robust.settled
      file: summary.json
- doc: docs/sweeps.md
  text: '| ±10 % | {} | {} | {} | {} |'
  values:
  - from: box_10
    file: summary.json
    key: proposed.not_settled.right-half-plane zero
    format: .0f
    scale: 1.0
    default: 0.0
  - from: box_10
    file: summary.json
    key: proposed.not_settled.unstable
    format: .0f
    scale: 1.0
    default: 0.0
  - from: box_10
    file: summary.json
    key: proposed.not_settled.diverged
    format: .0f
    scale: 1.0
    default: 0.0
  - from: box_10
    file: summary.json
    key: proposed.not_settled.not settled
    format: .0f
    scale: 1.0
    default: 0.0
- doc: docs/sweeps.md
  text: '| ±15 % | {} | {} | {} | {} |'
  values:
  - from: box_15
    file: summary.json
    key: proposed.not_settled.right-half-plane zero
    format: .0f
    scale: 1.0
    default: 0.0
  - from: box_15
    file: summary.json
    key: proposed.not_settled.unstable
    format: .0f
    scale: 1.0
    default: 0.0
  - from: box_15
    file: summary.json
    key: proposed.not_settled.diverged
    format: .0f
    scale: 1.0
    default: 0.0
  - from: box_15
    file: summary.json
    key: proposed.not_settled.not settled
    format: .0f
    scale: 1.0
    default: 0.0
- doc: docs/sweeps.md
  text: '| ±20 % | {} | {} | {} | {} |'
  values:
  - from: box_20
    file: summary.json
    key: proposed.not_settled.right-half-plane zero
    format: .0f
    scale: 1.0
    default: 0.0
  - from: box_20
    file: summary.json
    key: proposed.not_settled.unstable
    format: .0f
    scale: 1.0
    default: 0.0
  - from: box_20
    file: summary.json
    key: proposed.not_settled.diverged
    format: .0f
    scale: 1.0
    default: 0.0
  - from: box_20
    file: summary.json
    key: proposed.not_settled.not settled
    format: .0f
    scale: 1.0
    default: 0.0
- doc: docs/sweeps.md
  text: '| ±25 % | {} | {} | {} | {} |'
  values:
  - from: box_25
    file: summary.json
    key: proposed.not_settled.right-half-plane zero
    format: .0f
    scale: 1.0
    default: 0.0
  - from: box_25
    file: summary.json
    key: proposed.not_settled.unstable
    format: .0f
    scale: 1.0
    default: 0.0
  - from: box_25
    file: summary.json
    key: proposed.not_settled.diverged
    format: .0f
    scale: 1.0
    default: 0.0
  - from: box_25
    file: summary.json
    key: proposed.not_settled.not settled
    format: .0f
    scale: 1.0
    default: 0.0
- doc: docs/sweeps.md
  text: '| ±30 % | {} | {} | {} | {} |'
  values:
  - from: box_30
    file: summary.json
    key: proposed.not_settled.right-half-plane zero
    format: .0f
    scale: 1.0
    default: 0.0
  - from: box_30
    file: summary.json
    key: proposed.not_settled.unstable
    format: .0f
    scale: 1.0
    default: 0.0
  - from: box_30
    file: summary.json
    key: proposed.not_settled.diverged
    format: .0f
    scale: 1.0
    default: 0.0
  - from: box_30
    file: summary.json
    key: proposed.not_settled.not settled
    format: .0f
    scale: 1.0
    default: 0.0
- doc: docs/sweeps.md
  text: '| nominal design | {} / {} | {} to {} % | {} / {} | {} to {} % |'
  values:
  - from: physical_draws
    file: summary.json
    key: proposed.settled
    format: .0f
    scale: 1.0
  - from: physical_draws
    file: summary.json
    key: proposed.runs
    format: .0f
    scale: 1.0
  - from: physical_draws
    file: summary.json
    key: proposed.ci95.0
    format: .1f
    scale: 100.0
  - from: physical_draws
    file: summary.json
    key: proposed.ci95.1
    format: .1f
    scale: 100.0
  - from: physical_modal
    file: summary.json
    key: proposed.settled
    format: .0f
    scale: 1.0
  - from: physical_modal
    file: summary.json
    key: proposed.runs
    format: .0f
    scale: 1.0
  - from: physical_modal
    file: summary.json
    key: proposed.ci95.0
    format: .1f
    scale: 100.0
  - from: physical_modal
    file: summary.json
    key: proposed.ci95.1
    format: .1f
    scale: 100.0
- doc: docs/sweeps.md
  text: '| robust, ±20 % modal box (φ1''(0) ×1.44) | {} / {} | {} to {} % | {} / {} | {} to {} % |'
  values:
  - from: physical_draws
    file: summary.json
    key: robust.settled
    format: .0f
    scale: 1.0
  - from: physical_draws
    file: summary.json
    key: robust.runs
    format: .0f
    scale: 1.0
  - from: physical_draws
    file: summary.json
    key: robust.ci95.0
    format: .1f
    scale: 100.0
  - from: physical_draws
    file: summary.json
    key: robust.ci95.1
    format: .1f
    scale: 100.0
  - from: physical_modal
    file: summary.json
    key: robust.settled
    format: .0f
    scale: 1.0
  - from: physical_modal
    file: summary.json
    key: robust.runs
    format: .0f
    scale: 1.0
  - from: physical_modal
    file: summary.json
    key: robust.ci95.0
    format: .1f
    scale: 100.0
  - from: physical_modal
    file: summary.json
    key: robust.ci95.1
    format: .1f
    scale: 100.0
- doc: docs/sweeps.md
  text: '| robust_narrow (φ1''(0) ×1.17) | {} / {} | {} to {} % | {} / {} | {} to {} % |'
  values:
  - from: physical_draws
    file: summary.json
    key: robust_narrow.settled
    format: .0f
    scale: 1.0
  - from: physical_draws
    file: summary.json
    key: robust_narrow.runs
    format: .0f
    scale: 1.0
  - from: physical_draws
    file: summary.json
    key: robust_narrow.ci95.0
    format: .1f
    scale: 100.0
  - from: physical_draws
    file: summary.json
    key: robust_narrow.ci95.1
    format: .1f
    scale: 100.0
  - from: physical_modal
    file: summary.json
    key: robust_narrow.settled
    format: .0f
    scale: 1.0
  - from: physical_modal
    file: summary.json
    key: robust_narrow.runs
    format: .0f
    scale: 1.0
  - from: physical_modal
    file: summary.json
    key: robust_narrow.ci95.0
    format: .1f
    scale: 100.0
  - from: physical_modal
    file: summary.json
    key: robust_narrow.ci95.1
    format: .1f
    scale: 100.0
- doc: docs/sweeps.md
  text: '| nominal design | {} | {} | {} | {} |'
  values:
  - from: physical_draws
    file: summary.json
    key: proposed.not_settled.right-half-plane zero
    format: .0f
    scale: 1.0
    default: 0.0
  - from: physical_draws
    file: summary.json
    key: proposed.not_settled.unstable
    format: .0f
    scale: 1.0
    default: 0.0
  - from: physical_draws
    file: summary.json
    key: proposed.not_settled.diverged
    format: .0f
    scale: 1.0
    default: 0.0
  - from: physical_draws
    file: summary.json
    key: proposed.not_settled.not settled
    format: .0f
    scale: 1.0
    default: 0.0
- doc: docs/sweeps.md
  text: '| robust (φ1''(0) ×1.44) | {} | {} | {} | {} |'
  values:
  - from: physical_draws
    file: summary.json
    key: robust.not_settled.right-half-plane zero
    format: .0f
    scale: 1.0
    default: 0.0
  - from: physical_draws
    file: summary.json
    key: robust.not_settled.unstable
    format: .0f
    scale: 1.0
    default: 0.0
  - from: physical_draws
    file: summary.json
    key: robust.not_settled.diverged
    format: .0f
    scale: 1.0
    default: 0.0
  - from: physical_draws
    file: summary.json
    key: robust.not_settled.not settled
    format: .0f
    scale: 1.0
    default: 0.0
- doc: docs/sweeps.md
  text: '| robust_narrow (φ1''(0) ×1.17) | {} | {} | {} | {} |'
  values:
  - from: physical_draws
    file: summary.json
    key: robust_narrow.not_settled.right-half-plane zero
    format: .0f
    scale: 1.0
    default: 0.0
  - from: physical_draws
    file: summary.json
    key: robust_narrow.not_settled.unstable
    format: .0f
    scale: 1.0
    default: 0.0
  - from: physical_draws
    file: summary.json
    key: robust_narrow.not_settled.diverged
    format: .0f
    scale: 1.0
    default: 0.0
  - from: physical_draws
    file: summary.json
    key: robust_narrow.not_settled.not settled
    format: .0f
    scale: 1.0
    default: 0.0
- doc: docs/sweeps.md
  text: '| nominal design | {} of {} | {} of {} |'
  values:
  - from: physical_draws
    column: tip.settling_time
    where:
      variant: proposed
      model.plant_beam.rho:
        max: 0.45
    format: .0f
    reduce: count
  - from: physical_draws
    column: run
    where:
      variant: proposed
      model.plant_beam.rho:
        max: 0.45
    format: .0f
    reduce: count
  - from: physical_draws
    column: tip.settling_time
    where:
      variant: proposed
      model.plant_beam.rho:
        min: 0.55
    format: .0f
    reduce: count
  - from: physical_draws
    column: run
    where:
      variant: proposed
      model.plant_beam.rho:
        min: 0.55
    format: .0f
    reduce: count
- doc: docs/sweeps.md
  text: '| robust (φ1''(0) ×1.44) | {} of {} | {} of {} |'
  values:
  - from: physical_draws
    column: tip.settling_time
    where:
      variant: robust
      model.plant_beam.rho:
        max: 0.45
    format: .0f
    reduce: count
  - from: physical_draws
    column: run
    where:
      variant: robust
      model.plant_beam.rho:
        max: 0.45
    format: .0f
    reduce: count
  - from: physical_draws
    column: tip.settling_time
    where:
      variant: robust
      model.plant_beam.rho:
        min: 0.55
    format: .0f
    reduce: count
  - from: physical_draws
    column: run
    where:
      variant: robust
      model.plant_beam.rho:
        min: 0.55
    format: .0f
    reduce: count
- doc: docs/sweeps.md
  text: '| robust_narrow (φ1''(0) ×1.17) | {} of {} | {} of {} |'
  values:
  - from: physical_draws
    column: tip.settling_time
    where:
      variant: robust_narrow
      model.plant_beam.rho:
        max: 0.45
    format: .0f
    reduce: count
  - from: physical_draws
    column: run
    where:
      variant: robust_narrow
      model.plant_beam.rho:
        max: 0.45
    format: .0f
    reduce: count
  - from: physical_draws
    column: tip.settling_time
    where:
      variant: robust_narrow
      model.plant_beam.rho:
        min: 0.55
    format: .0f
    reduce: count
  - from: physical_draws
    column: run
    where:
      variant: robust_narrow
      model.plant_beam.rho:
        min: 0.55
    format: .0f
    reduce: count
- doc: docs/sweeps.md
  text: '| seed 31, sample 23 (±20 %) | {} % | {} % | {} % | {} % |'
  values:
  - from: robust_failures
    file: failures.json
    key:
    - factors
    - J_t
    format: +.1f
    percent_of: 1.0
    minus_sign: unicode
  - from: robust_failures
    file: failures.json
    key:
    - factors
    - omega1
    format: +.1f
    percent_of: 1.0
    minus_sign: unicode
  - from: robust_failures
    file: failures.json
    key:
    - factors
    - dphi1_0
    format: +.1f
    percent_of: 1.0
    minus_sign: unicode
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - as_drawn
    - overshoot_pct
    format: .0f
- doc: docs/sweeps.md
  text: '| ±30 % study, sample 38 | {} % | {} % | {} % | {} % |'
  values:
  - from: box_30
    column: slaves.plant.parameters.J_t
    where:
      variant: robust
      sample: 38
    format: +.1f
    percent_of: 0.16866666666666666
    minus_sign: unicode
  - from: box_30
    column: slaves.plant.parameters.omega1
    where:
      variant: robust
      sample: 38
    format: +.1f
    percent_of: 20.53
    minus_sign: unicode
  - from: box_30
    column: slaves.plant.parameters.dphi1_0
    where:
      variant: robust
      sample: 38
    format: +.1f
    percent_of: 32.8184
    minus_sign: unicode
  - from: box_30
    column: tip.overshoot_pct
    where:
      variant: robust
      sample: 38
    format: .0f
- doc: docs/sweeps.md
  text: '| ±30 % study, sample 97 | {} % | {} % | {} % | {} % |'
  values:
  - from: box_30
    column: slaves.plant.parameters.J_t
    where:
      variant: robust
      sample: 97
    format: +.1f
    percent_of: 0.16866666666666666
    minus_sign: unicode
  - from: box_30
    column: slaves.plant.parameters.omega1
    where:
      variant: robust
      sample: 97
    format: +.1f
    percent_of: 20.53
    minus_sign: unicode
  - from: box_30
    column: slaves.plant.parameters.dphi1_0
    where:
      variant: robust
      sample: 97
    format: +.1f
    percent_of: 32.8184
    minus_sign: unicode
  - from: box_30
    column: tip.overshoot_pct
    where:
      variant: robust
      sample: 97
    format: .0f
- doc: docs/sweeps.md
  text: '| ±30 % study, sample 206 | {} % | {} % | {} % | {} % |'
  values:
  - from: box_30
    column: slaves.plant.parameters.J_t
    where:
      variant: robust
      sample: 206
    format: +.1f
    percent_of: 0.16866666666666666
    minus_sign: unicode
  - from: box_30
    column: slaves.plant.parameters.omega1
    where:
      variant: robust
      sample: 206
    format: +.1f
    percent_of: 20.53
    minus_sign: unicode
  - from: box_30
    column: slaves.plant.parameters.dphi1_0
    where:
      variant: robust
      sample: 206
    format: +.1f
    percent_of: 32.8184
    minus_sign: unicode
  - from: box_30
    column: tip.overshoot_pct
    where:
      variant: robust
      sample: 206
    format: .0f
- doc: docs/sweeps.md
  text: '| ±30 % study, sample 366 | {} % | {} % | {} % | {} % |'
  values:
  - from: box_30
    column: slaves.plant.parameters.J_t
    where:
      variant: robust
      sample: 366
    format: +.1f
    percent_of: 0.16866666666666666
    minus_sign: unicode
  - from: box_30
    column: slaves.plant.parameters.omega1
    where:
      variant: robust
      sample: 366
    format: +.1f
    percent_of: 20.53
    minus_sign: unicode
  - from: box_30
    column: slaves.plant.parameters.dphi1_0
    where:
      variant: robust
      sample: 366
    format: +.1f
    percent_of: 32.8184
    minus_sign: unicode
  - from: box_30
    column: tip.overshoot_pct
    where:
      variant: robust
      sample: 366
    format: .0f
- doc: docs/sweeps.md
  text: '| ±30 % study, sample 425 | {} % | {} % | {} % | {} % |'
  values:
  - from: box_30
    column: slaves.plant.parameters.J_t
    where:
      variant: robust
      sample: 425
    format: +.1f
    percent_of: 0.16866666666666666
    minus_sign: unicode
  - from: box_30
    column: slaves.plant.parameters.omega1
    where:
      variant: robust
      sample: 425
    format: +.1f
    percent_of: 20.53
    minus_sign: unicode
  - from: box_30
    column: slaves.plant.parameters.dphi1_0
    where:
      variant: robust
      sample: 425
    format: +.1f
    percent_of: 32.8184
    minus_sign: unicode
  - from: box_30
    column: tip.overshoot_pct
    where:
      variant: robust
      sample: 425
    format: .0f
- doc: docs/sweeps.md
  text: 'They are not right-half-plane zeros: the first has ρ = {} and its flat output''s zeros at {} ± {}j.'
  values:
  - from: robust_failures
    file: failures.json
    key: rho
    format: .3f
  - from: robust_failures
    file: failures.json
    key:
    - flat_output_zeros
    - '0'
    - '0'
    format: .2f
    minus_sign: unicode
  - from: robust_failures
    file: failures.json
    key:
    - flat_output_zeros
    - '0'
    - '1'
    format: .2f
- doc: docs/sweeps.md
  text: '| as in the study (h = 1 ms) | {} | {} % | {} | {} Hz |'
  values:
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - as_drawn
    - settling_time
    format: .2f
    nan: —
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - as_drawn
    - overshoot_pct
    format: .4g
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - as_drawn
    - s3_max_last_5s
    format: .2g
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - as_drawn
    - tip_frequency_hz
    format: .1f
- doc: docs/sweeps.md
  text: '| h = 0.1 ms | {} | {} % | {} | {} Hz |'
  values:
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - h_0.1ms
    - settling_time
    format: .2f
    nan: —
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - h_0.1ms
    - overshoot_pct
    format: .4g
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - h_0.1ms
    - s3_max_last_5s
    format: .2g
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - h_0.1ms
    - tip_frequency_hz
    format: .1f
- doc: docs/sweeps.md
  text: '| no disturbance | {} | {} % | {} | {} Hz |'
  values:
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - no_disturbance
    - settling_time
    format: .2f
    nan: —
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - no_disturbance
    - overshoot_pct
    format: .4g
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - no_disturbance
    - s3_max_last_5s
    format: .2g
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - no_disturbance
    - tip_frequency_hz
    format: .1f
- doc: docs/sweeps.md
  text: '| the plant''s own states | {} | {} % | {} | {} Hz |'
  values:
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - true_states
    - settling_time
    format: .2f
    nan: —
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - true_states
    - overshoot_pct
    format: .4g
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - true_states
    - s3_max_last_5s
    format: .2g
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - true_states
    - tip_frequency_hz
    format: .1f
- doc: docs/sweeps.md
  text: '| the plant''s own states, h = 0.1 ms | {} | {} % | {} | {} Hz |'
  values:
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - true_states_h_0.1ms
    - settling_time
    format: .2f
    nan: —
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - true_states_h_0.1ms
    - overshoot_pct
    format: .4g
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - true_states_h_0.1ms
    - s3_max_last_5s
    format: .2g
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - true_states_h_0.1ms
    - tip_frequency_hz
    format: .1f
- doc: docs/sweeps.md
  text: '| the plant''s own states, mode 2 decoupled (φ2''(0) = φ2(l) = 1e-3) | {} | {} % | {} | {} Hz |'
  values:
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - true_states_mode2_decoupled
    - settling_time
    format: .2f
    nan: —
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - true_states_mode2_decoupled
    - overshoot_pct
    format: .4g
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - true_states_mode2_decoupled
    - s3_max_last_5s
    format: .2g
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - true_states_mode2_decoupled
    - tip_frequency_hz
    format: .1f
- doc: docs/sweeps.md
  text: '| the plant''s own states, ω1 = 20.53 rad/s (nominal) | {} | {} % | {} | {} Hz |'
  values:
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - true_states_omega1_nominal
    - settling_time
    format: .2f
    nan: —
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - true_states_omega1_nominal
    - overshoot_pct
    format: .4g
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - true_states_omega1_nominal
    - s3_max_last_5s
    format: .2g
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - true_states_omega1_nominal
    - tip_frequency_hz
    format: .1f
- doc: docs/sweeps.md
  text: '| the plant''s own states, set-point 0.01 rad | {} | {} % | {} | {} Hz |'
  values:
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - true_states_step_0.01
    - settling_time
    format: .2f
    nan: —
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - true_states_step_0.01
    - overshoot_pct
    format: .4g
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - true_states_step_0.01
    - s3_max_last_5s
    format: .2g
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - true_states_step_0.01
    - tip_frequency_hz
    format: .1f
- doc: docs/sweeps.md
  text: '| the plant''s own states, set-point 0.1 rad | {} | {} % | {} | {} Hz |'
  values:
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - true_states_step_0.1
    - settling_time
    format: .2f
    nan: —
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - true_states_step_0.1
    - overshoot_pct
    format: .4g
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - true_states_step_0.1
    - s3_max_last_5s
    format: .2g
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - true_states_step_0.1
    - tip_frequency_hz
    format: .1f
- doc: docs/sweeps.md
  text: '| the plant''s own states, set-point 0.3 rad | {} | {} % | {} | {} Hz |'
  values:
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - true_states_step_0.3
    - settling_time
    format: .2f
    nan: —
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - true_states_step_0.3
    - overshoot_pct
    format: .4g
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - true_states_step_0.3
    - s3_max_last_5s
    format: .2g
  - from: robust_failures
    file: failures.json
    key:
    - runs
    - true_states_step_0.3
    - tip_frequency_hz
    format: .1f
- doc: docs/sweeps.md
  text: 'this plant is no integrator chain: z̄2'' = {} z̄3 instead of z̄3, and the controller''s cancellation of'
  values:
  - from: robust_failures
    file: failures.json
    key: chain_gain_zbar2
    format: .3f
- doc: docs/sweeps.md
  text: f̄ leaves {} z̄3 in z̄4' (a stiffness the design does not have, of the destabilising sign). That model
  values:
  - from: robust_failures
    file: failures.json
    key: residual_zbar3_in_zbar4
    format: +.1f
- doc: docs/sweeps.md
  text: '- Inside the box it is made for, the robust design settles {} of {} plants at ±20 % and {} of {} at'
  values:
  - from: robust_1000
    file: summary.json
    key: robust.settled
    format: .0f
    scale: 1.0
  - from: robust_1000
    file: summary.json
    key: robust.runs
    format: .0f
    scale: 1.0
  - from: box_25
    file: summary.json
    key: robust.settled
    format: .0f
    scale: 1.0
  - from: box_25
    file: summary.json
    key: robust.runs
    format: .0f
    scale: 1.0
- doc: docs/sweeps.md
  text: '  ±25 %; at ±30 % it settles {} of {}, losing plants with a much softer first mode. Its price grows'
  values:
  - from: box_30
    file: summary.json
    key: robust.settled
    format: .0f
    scale: 1.0
  - from: box_30
    file: summary.json
    key: robust.runs
    format: .0f
    scale: 1.0
- doc: docs/sweeps.md
  text: '  with the box: a median settling time of {} s at ±10 % and {} s at ±30 % (the nominal design: {} s'
  values:
  - from: box_10
    file: summary.json
    key: robust.median_settling_time
    format: .2f
    scale: 1.0
  - from: box_30
    file: summary.json
    key: robust.median_settling_time
    format: .2f
    scale: 1.0
  - from: box_10
    file: summary.json
    key: proposed.median_settling_time
    format: .2f
    scale: 1.0
- doc: docs/sweeps.md
  text: '  and {} s).'
  values:
  - from: box_30
    file: summary.json
    key: proposed.median_settling_time
    format: .2f
    scale: 1.0
- doc: docs/sweeps.md
  text: '- The nominal design loses plants steadily as the box widens ({} % settle at ±10 %, {} % at ±30 %),'
  values:
  - from: box_10
    file: summary.json
    key: proposed.fraction
    format: .0f
    scale: 100.0
  - from: box_30
    file: summary.json
    key: proposed.fraction
    format: .0f
    scale: 100.0
- doc: README.md
  text: '  On 1000 further plants it settles {} of {} ({} to {} %, Wilson). Drawn physically around the physical beam'
  values:
  - from: robust_1000
    file: summary.json
    key: robust.settled
    format: .0f
    scale: 1.0
  - from: robust_1000
    file: summary.json
    key: robust.runs
    format: .0f
    scale: 1.0
  - from: robust_1000
    file: summary.json
    key: robust.ci95.0
    format: .1f
    scale: 100.0
  - from: robust_1000
    file: summary.json
    key: robust.ci95.1
    format: .1f
    scale: 100.0
- doc: README.md
  text: '  (EI, mass per length, hub inertia, tip mass through the beam solver), the nominal design settles {} % and the robust one {} %:'
  values:
  - from: physical_draws
    file: summary.json
    key: proposed.fraction
    format: .0f
    scale: 100.0
  - from: physical_draws
    file: summary.json
    key: robust.fraction
    format: .0f
    scale: 100.0
# ---- docs/results.md: the text's numbers that repeat or derive from the comparison table
- doc: docs/results.md
  text: and gains are not public; the classical joint-angle surface overshoots like theirs ({} %
  values:
  - from: paper_comparison
    key: variants.smc.tip.overshoot_pct
    format: .1f
- doc: docs/results.md
  text: 'the best a linear surface can do here: it settles {} s later than the nested terminal surfaces.'
  values:
  - from: paper_comparison
    key: variants.smc_canonical.tip.settling_time
    format: .2f
    minus:
      key: variants.proposed.tip.settling_time
- doc: docs/results.md
  text: "- The PD baseline settles later than the paper's ({} s vs 6.1 s); its gains are not public either"
  values:
  - from: paper_comparison
    key: variants.pd.tip.settling_time
    format: .1f
- doc: docs/results.md
  text: "- The paper's bounds, computed from our gains (the paper prints none): T_ctrl = {} s (Theorem 1,"
  values:
  - from: paper_comparison
    key: variants.proposed.bounds.T_ctrl
    format: .1f
- doc: docs/results.md
  text: '  T_FTSMO = {} s (eq. 32). In the paper run the measured times are inside them ({} s; the'
  values:
  - from: paper_comparison
    key: variants.proposed.bounds.T_ftsmo
    format: .2f
  - from: paper_comparison
    key: variants.proposed.tip.settling_time
    format: .2f
- doc: docs/performance.md
  text: '| fixed_time_sweep, design_states | {} of {} | {} of {} | {} | {} |'
  values:
  - from: fixed_time
    file: summary.json
    key: design_states.settled
    format: .0f
    scale: 1.0
  - from: fixed_time
    file: summary.json
    key: design_states.runs
    format: .0f
    scale: 1.0
  - from: fixed_time_compiled
    file: summary.json
    key: design_states.settled
    format: .0f
    scale: 1.0
  - from: fixed_time_compiled
    file: summary.json
    key: design_states.runs
    format: .0f
    scale: 1.0
  - from: fixed_time
    file: summary.json
    key: design_states.median_settling_time
    format: '.6g'
    nan: NaN
  - from: fixed_time_compiled
    file: summary.json
    key: design_states.median_settling_time
    format: '.6g'
    nan: NaN
- doc: docs/performance.md
  text: '| fixed_time_sweep, plant_states | {} of {} | {} of {} | {} | {} |'
  values:
  - from: fixed_time
    file: summary.json
    key: plant_states.settled
    format: .0f
    scale: 1.0
  - from: fixed_time
    file: summary.json
    key: plant_states.runs
    format: .0f
    scale: 1.0
  - from: fixed_time_compiled
    file: summary.json
    key: plant_states.settled
    format: .0f
    scale: 1.0
  - from: fixed_time_compiled
    file: summary.json
    key: plant_states.runs
    format: .0f
    scale: 1.0
  - from: fixed_time
    file: summary.json
    key: plant_states.median_settling_time
    format: '.6g'
    nan: NaN
  - from: fixed_time_compiled
    file: summary.json
    key: plant_states.median_settling_time
    format: '.6g'
    nan: NaN
- doc: docs/performance.md
  text: '| fixed_time_sweep, plant_observer | {} of {} | {} of {} | {} | {} |'
  values:
  - from: fixed_time
    file: summary.json
    key: plant_observer.settled
    format: .0f
    scale: 1.0
  - from: fixed_time
    file: summary.json
    key: plant_observer.runs
    format: .0f
    scale: 1.0
  - from: fixed_time_compiled
    file: summary.json
    key: plant_observer.settled
    format: .0f
    scale: 1.0
  - from: fixed_time_compiled
    file: summary.json
    key: plant_observer.runs
    format: .0f
    scale: 1.0
  - from: fixed_time
    file: summary.json
    key: plant_observer.median_settling_time
    format: '.6g'
    nan: NaN
  - from: fixed_time_compiled
    file: summary.json
    key: plant_observer.median_settling_time
    format: '.6g'
    nan: NaN
- doc: docs/performance.md
  text: '| fixed_time_sweep, smc_design_states | {} of {} | {} of {} | {} | {} |'
  values:
  - from: fixed_time
    file: summary.json
    key: smc_design_states.settled
    format: .0f
    scale: 1.0
  - from: fixed_time
    file: summary.json
    key: smc_design_states.runs
    format: .0f
    scale: 1.0
  - from: fixed_time_compiled
    file: summary.json
    key: smc_design_states.settled
    format: .0f
    scale: 1.0
  - from: fixed_time_compiled
    file: summary.json
    key: smc_design_states.runs
    format: .0f
    scale: 1.0
  - from: fixed_time
    file: summary.json
    key: smc_design_states.median_settling_time
    format: '.6g'
    nan: NaN
  - from: fixed_time_compiled
    file: summary.json
    key: smc_design_states.median_settling_time
    format: '.6g'
    nan: NaN
- doc: docs/performance.md
  text: '| robustness_montecarlo, proposed | {} of {} | {} of {} | {} | {} |'
  values:
  - from: montecarlo
    file: summary.json
    key: proposed.settled
    format: .0f
    scale: 1.0
  - from: montecarlo
    file: summary.json
    key: proposed.runs
    format: .0f
    scale: 1.0
  - from: montecarlo_compiled
    file: summary.json
    key: proposed.settled
    format: .0f
    scale: 1.0
  - from: montecarlo_compiled
    file: summary.json
    key: proposed.runs
    format: .0f
    scale: 1.0
  - from: montecarlo
    file: summary.json
    key: proposed.median_settling_time
    format: '.6g'
    nan: NaN
  - from: montecarlo_compiled
    file: summary.json
    key: proposed.median_settling_time
    format: '.6g'
    nan: NaN
- doc: docs/performance.md
  text: '| robustness_montecarlo, robust | {} of {} | {} of {} | {} | {} |'
  values:
  - from: montecarlo
    file: summary.json
    key: robust.settled
    format: .0f
    scale: 1.0
  - from: montecarlo
    file: summary.json
    key: robust.runs
    format: .0f
    scale: 1.0
  - from: montecarlo_compiled
    file: summary.json
    key: robust.settled
    format: .0f
    scale: 1.0
  - from: montecarlo_compiled
    file: summary.json
    key: robust.runs
    format: .0f
    scale: 1.0
  - from: montecarlo
    file: summary.json
    key: robust.median_settling_time
    format: '.6g'
    nan: NaN
  - from: montecarlo_compiled
    file: summary.json
    key: robust.median_settling_time
    format: '.6g'
    nan: NaN
- doc: docs/performance.md
  text: '| robustness_montecarlo, smc_canonical | {} of {} | {} of {} | {} | {} |'
  values:
  - from: montecarlo
    file: summary.json
    key: smc_canonical.settled
    format: .0f
    scale: 1.0
  - from: montecarlo
    file: summary.json
    key: smc_canonical.runs
    format: .0f
    scale: 1.0
  - from: montecarlo_compiled
    file: summary.json
    key: smc_canonical.settled
    format: .0f
    scale: 1.0
  - from: montecarlo_compiled
    file: summary.json
    key: smc_canonical.runs
    format: .0f
    scale: 1.0
  - from: montecarlo
    file: summary.json
    key: smc_canonical.median_settling_time
    format: '.6g'
    nan: NaN
  - from: montecarlo_compiled
    file: summary.json
    key: smc_canonical.median_settling_time
    format: '.6g'
    nan: NaN
# ---- docs/sweeps.md and README: per-decade costs the text quotes from the fixed-time and damping tables
- doc: docs/sweeps.md
  text: '- **The linear SMC** on the same model is not fixed-time: a constant {} s per decade at'
  values:
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: smc_design_states
      signals.theta_d.value: 10000.0
      time.step: 0.0001
    format: .2f
    minus:
      where:
        variant: smc_design_states
        signals.theta_d.value: 1000.0
        time.step: 0.0001
- doc: docs/sweeps.md
  text: '  h = 0.1 ms ({} s at 1 ms), the logarithmic growth of exponential convergence, without bound.'
  values:
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: smc_design_states
      signals.theta_d.value: 100000.0
      time.step: 0.001
    format: .2f
    minus:
      where:
        variant: smc_design_states
        signals.theta_d.value: 10000.0
        time.step: 0.001
- doc: README.md
  text: peak-to-peak 8.1e-5 rad) that the band does not see. A linear SMC costs a constant {} s per decade.
  values:
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: smc_design_states
      signals.theta_d.value: 10000.0
      time.step: 0.0001
    format: .1f
    minus:
      where:
        variant: smc_design_states
        signals.theta_d.value: 1000.0
        time.step: 0.0001
- doc: docs/sweeps.md
  text: '- **The paper''s loop** (two-mode plant, observer) costs {} to {} s per decade up to 1e3 rad and'
  values:
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_observer
      signals.theta_d.value: 1.0
      time.step: 0.0001
    format: .1f
    minus:
      where:
        variant: plant_observer
        signals.theta_d.value: 0.1
        time.step: 0.0001
  - from: fixed_time
    column: tip.abs_band_time
    where:
      variant: plant_observer
      signals.theta_d.value: 10.0
      time.step: 0.0001
    format: .1f
    minus:
      where:
        variant: plant_observer
        signals.theta_d.value: 1.0
        time.step: 0.0001
- doc: docs/sweeps.md
  text: '  Up to ζ2 = 0.02 the decade from 100 to 1e3 rad costs {} s × 0.01/ζ2: inversely proportional to'
  values:
  - from: damping
    column: tip.abs_band_time
    where:
      signals.theta_d.value: 1000.0
      slaves.plant.parameters.zeta2: 0.01
    format: .1f
    minus:
      where:
        signals.theta_d.value: 100.0
        slaves.plant.parameters.zeta2: 0.01
# ---- docs/sweeps.md: the observer study's per-decade costs and range, quoted in the text
- doc: docs/sweeps.md
  text: 'dominate, eq. (32) promises {} s while {} to {} s are measured: a factor of {} to {}.'
  values:
  - from: observer_sweep
    column: bounds.T_ftsmo
    where:
      variant: alongside_nonlinear
      slaves.observer.parameters.initial.0: 785400000.0
    format: .2e
  - from: observer_sweep
    column: observer.convergence_time
    where:
      variant: alongside_nonlinear
    reduce: min
    format: .1f
  - from: observer_sweep
    column: observer.convergence_time
    where:
      variant: alongside_nonlinear
    reduce: max
    format: .1f
  - from: observer_sweep
    column: observer.convergence_time
    where:
      variant: alongside_nonlinear
    reduce: min
    format: .0e
    divide:
      column: bounds.T_ftsmo
      where:
        variant: alongside_nonlinear
        slaves.observer.parameters.initial.0: 785400000.0
  - from: observer_sweep
    column: observer.convergence_time
    where:
      variant: alongside_nonlinear
    reduce: max
    format: .0e
    divide:
      column: bounds.T_ftsmo
      where:
        variant: alongside_nonlinear
        slaves.observer.parameters.initial.0: 785400000.0
- doc: docs/results.md
  text: '  nonlinear injection to matter eq. (32) is off by a factor of {}. Theorem 2''s matrix condition'
  values:
  - from: observer_sweep
    column: observer.convergence_time
    where:
      variant: alongside_nonlinear
    reduce: min
    format: .0e
    divide:
      column: bounds.T_ftsmo
      where:
        variant: alongside_nonlinear
        slaves.observer.parameters.initial.0: 785400000.0
# ---- numbers quoted in the text, registered where they are quoted (audit)
- doc: docs/controllers.md
  text: T[0,0] = {}, so errors in z are tiny
  values:
  - {from: model_numbers, file: model.json, key: design.scale, format: .1e}
- doc: docs/controllers.md
  text: (c = {}; exactly −1/(J_t φ1'(0)) when
  values:
  - {from: model_numbers, file: model.json, key: design.c, format: .4f, minus_sign: unicode}
- doc: docs/controllers.md
  text: Slowest observer pole {} s⁻¹.
  values:
  - {from: model_numbers, file: model.json, key: observer.poles.2.0, format: .1f, minus_sign: unicode}
- doc: docs/controllers.md
  text: 'K_i = k_i L/‖L‖ = {} L (‖L‖ = {}): next to L ẽ_y it'
  values:
  - {from: model_numbers, file: model.json, key: observer.direction, format: .3g}
  - {from: model_numbers, file: model.json, key: observer.L_norm, format: .3g}
- doc: docs/controllers.md
  text: Kalman observer (poles {} ± {}j,
  values:
  - {from: model_numbers, file: model.json, key: observer.poles.0.0, format: .1f, minus_sign: unicode}
  - {from: model_numbers, file: model.json, key: observer.poles.1.1, format: .1f}
- doc: docs/controllers.md
  text: '  {} ± {}j). Eq. (32) depends only on'
  values:
  - {from: model_numbers, file: model.json, key: observer.poles.2.0, format: .1f, minus_sign: unicode}
  - {from: model_numbers, file: model.json, key: observer.poles.3.1, format: .1f}
- doc: docs/controllers.md
  text: 'its eigenvalues are {}, {}, {} and {}: indefinite.'
  values:
  - {from: model_numbers, file: model.json, key: observer.theorem2_eigenvalues.0, format: .0f, minus_sign: unicode}
  - {from: model_numbers, file: model.json, key: observer.theorem2_eigenvalues.1, format: .0e, minus_sign: unicode}
  - {from: model_numbers, file: model.json, key: observer.theorem2_eigenvalues.2, format: +.2g, minus_sign: unicode}
  - {from: model_numbers, file: model.json, key: observer.theorem2_eigenvalues.3, format: +.0f, minus_sign: unicode}
- doc: docs/controllers.md
  text: its eigenvalues are {} and {}, so the inequality
  values:
  - {from: model_numbers, file: model.json, key: observer.sym_CK_eigenvalues.0, format: .4f, minus_sign: unicode}
  - {from: model_numbers, file: model.json, key: observer.sym_CK_eigenvalues.1, format: +.4f, minus_sign: unicode}
- doc: docs/controllers.md
  text: divided by T00 = {} N m.
  values:
  - {from: model_numbers, file: model.json, key: design.scale, format: .1e}
- doc: docs/controllers.md
  text: '(±20 % box: ρ_max = {}, {} rad/s at the corner with J_t and φ1''(0) high and ω1 low; {} of the 16'
  values:
  - {from: proposed_nominal, key: variants.proposed.robustness.rho_max, format: .3g}
  - {from: proposed_nominal, key: variants.proposed.robustness.rhp_zero_min, format: .3g}
  - {from: proposed_nominal, key: variants.proposed.robustness.rhp_corners, format: .0f, scale: 16.0}
- doc: docs/controllers.md
  text: over J_t (here ×{}), so ρ ≤ 1
  values:
  - {from: proposed_nominal, key: variants.proposed.robustness.rho_max, format: .3g}
- doc: docs/controllers.md
  text: '(η = 30: {} s nominal'
  values:
  - {from: proposed_nominal, key: variants.proposed.tip.settling_time, format: .2f}
- doc: docs/controllers.md
  text: design, {} s robust, overshoot {} %);
  values:
  - {from: robust_nominal, key: variants.robust.tip.settling_time, format: .2f}
  - {from: robust_nominal, key: variants.robust.tip.overshoot_pct, format: .2f}
- doc: docs/controllers.md
  text: design is unstable (overshoot {} %) and the robust one settles in {} s
  values:
  - {from: proposed_rhp, key: variants.proposed.tip.overshoot_pct, format: .0f}
  - {from: robust_rhp, key: variants.robust.tip.settling_time, format: .2f}
- doc: docs/controllers.md
  text: (T3 = {} s, T_ctrl = {} s).
  values:
  - {from: paper_comparison, key: variants.proposed.bounds.T3, format: .2f}
  - {from: paper_comparison, key: variants.proposed.bounds.T_ctrl, format: .1f}
- doc: docs/controllers.md
  text: T_ctrl = {} s against a measured {} s; T_FTSMO = {} s < T_ctrl
  values:
  - {from: paper_comparison, key: variants.proposed.bounds.T_ctrl, format: .1f}
  - {from: paper_comparison, key: variants.proposed.tip.settling_time, format: .2f}
  - {from: paper_comparison, key: variants.proposed.bounds.T_ftsmo, format: .2f}
- doc: docs/results.md
  text: ω2 = {} rad/s, φ2'(0) = {}, φ2(l) = {}. Mode 1
  values:
  - {from: model_numbers, file: model.json, key: beam.modes.1.omega, format: .4f}
  - {from: model_numbers, file: model.json, key: beam.modes.1.dphi0, format: .4f}
  - {from: model_numbers, file: model.json, key: beam.modes.1.phil, format: .4f, minus_sign: unicode}
- doc: docs/results.md
  text: 'gives {} and {}): the `paper` preset'
  values:
  - {from: model_numbers, file: model.json, key: beam.modes.0.dphi0, format: .4f}
  - {from: model_numbers, file: model.json, key: beam.modes.0.phil, format: .4f, minus_sign: unicode}
- doc: docs/results.md
  text: (T[0,0] = {}), so the fractional
  values:
  - {from: model_numbers, file: model.json, key: design.scale, format: .1e}
- doc: docs/sweeps.md
  text: ω1 = {} rad/s, φ1'(0) = {}, φ1(l) = {}). Over the {} corners of this
  values:
  - {from: model_numbers, file: model.json, key: beam.modes.0.omega, format: .2f}
  - {from: model_numbers, file: model.json, key: beam.modes.0.dphi0, format: .3f}
  - {from: model_numbers, file: model.json, key: beam.modes.0.phil, format: .3f, minus_sign: unicode}
  - {from: model_numbers, file: model.json, key: physical_box.corners, format: .0f}
- doc: docs/sweeps.md
  text: box J_t φ1'(0) moves by ×{} to ×{} (the modal
  values:
  - {from: model_numbers, file: model.json, key: physical_box.rho.min, format: .3f}
  - {from: model_numbers, file: model.json, key: physical_box.rho.max, format: .3f}
- doc: docs/sweeps.md
  text: 'move together: J_t ×{} to ×{}, ω1 ×{} to ×{}.'
  values:
  - {from: model_numbers, file: model.json, key: physical_box.J_t.min, format: .2f}
  - {from: model_numbers, file: model.json, key: physical_box.J_t.max, format: .2f}
  - {from: model_numbers, file: model.json, key: physical_box.omega1.min, format: .2f}
  - {from: model_numbers, file: model.json, key: physical_box.omega1.max, format: .2f}
- doc: docs/sweeps.md
  text: range (φ1'(0) ×{}).
  values:
  - {from: model_numbers, file: model.json, key: physical_box.rho.max, format: .2f}
- doc: docs/sweeps.md
  text: stays within ×{} to ×{}. On the physical
  values:
  - {from: model_numbers, file: model.json, key: physical_box.rho.min, format: .3f}
  - {from: model_numbers, file: model.json, key: physical_box.rho.max, format: .3f}
- doc: docs/sweeps.md
  text: (×{} for ±20 %), so this is a result
  values:
  - {from: proposed_nominal, key: variants.proposed.robustness.rho_max, format: .3g}
- doc: README.md
  text: '- **Chattering**: explicit sign''s sliding-variable amplitude grows with slope {} in h; implicit'
  values:
  - from: discretization
    file: scaling.csv
    column: slope_against_time.step
    where: {series: 'proposed, sign', column: chattering.surface.amplitude}
    format: .2f
- doc: README.md
  text: '  its torque varies {}× less at h = 5 ms;'
  values:
  - from: discretization
    column: chattering.torque.tv_rate
    where: {variant: proposed, slaves.controller.parameters.switching: sign, time.step: 0.005}
    format: .0f
    divide:
      where: {variant: proposed, slaves.controller.parameters.switching: implicit, time.step: 0.005}
- doc: docs/chattering.md
  text: so its total variation per second grows like 1/h (slope {} and {}).
  values:
  - from: discretization
    file: scaling.csv
    column: slope_against_time.step
    where: {series: 'proposed, sign', column: chattering.torque.tv_rate}
    format: .2f
    minus_sign: unicode
  - from: discretization
    file: scaling.csv
    column: slope_against_time.step
    where: {series: 'smc_canonical, sign', column: chattering.torque.tv_rate}
    format: .2f
    minus_sign: unicode
- doc: docs/chattering.md
  text: remains that still grows with h (slope {} and {}), because the implicit step
  values:
  - from: discretization
    file: scaling.csv
    column: slope_against_time.step
    where: {series: 'proposed, implicit', column: chattering.surface.amplitude}
    format: .2f
  - from: discretization
    file: scaling.csv
    column: slope_against_time.step
    where: {series: 'smc_canonical, implicit', column: chattering.surface.amplitude}
    format: .2f
- doc: docs/chattering.md
  text: 'tanh behaves like sat: at every h its sliding variable''s amplitude is within {} % of sat''s ({} % for'
  values:
  - from: discretization
    of:
    - column: chattering.surface.amplitude
      where: {variant: proposed, slaves.controller.parameters.switching: tanh, time.step: 0.0001}
      divide:
        where: {variant: proposed, slaves.controller.parameters.switching: sat, time.step: 0.0001}
      percent_of: 1.0
      abs: true
    - column: chattering.surface.amplitude
      where: {variant: proposed, slaves.controller.parameters.switching: tanh, time.step: 0.0002}
      divide:
        where: {variant: proposed, slaves.controller.parameters.switching: sat, time.step: 0.0002}
      percent_of: 1.0
      abs: true
    - column: chattering.surface.amplitude
      where: {variant: proposed, slaves.controller.parameters.switching: tanh, time.step: 0.0005}
      divide:
        where: {variant: proposed, slaves.controller.parameters.switching: sat, time.step: 0.0005}
      percent_of: 1.0
      abs: true
    - column: chattering.surface.amplitude
      where: {variant: proposed, slaves.controller.parameters.switching: tanh, time.step: 0.001}
      divide:
        where: {variant: proposed, slaves.controller.parameters.switching: sat, time.step: 0.001}
      percent_of: 1.0
      abs: true
    - column: chattering.surface.amplitude
      where: {variant: proposed, slaves.controller.parameters.switching: tanh, time.step: 0.002}
      divide:
        where: {variant: proposed, slaves.controller.parameters.switching: sat, time.step: 0.002}
      percent_of: 1.0
      abs: true
    - column: chattering.surface.amplitude
      where: {variant: proposed, slaves.controller.parameters.switching: tanh, time.step: 0.005}
      divide:
        where: {variant: proposed, slaves.controller.parameters.switching: sat, time.step: 0.005}
      percent_of: 1.0
      abs: true
    combine: max
    format: .0f
  - from: discretization
    of:
    - column: chattering.surface.amplitude
      where: {variant: smc_canonical, slaves.controller.parameters.switching: tanh, time.step: 0.0001}
      divide:
        where: {variant: smc_canonical, slaves.controller.parameters.switching: sat, time.step: 0.0001}
      percent_of: 1.0
      abs: true
    - column: chattering.surface.amplitude
      where: {variant: smc_canonical, slaves.controller.parameters.switching: tanh, time.step: 0.0002}
      divide:
        where: {variant: smc_canonical, slaves.controller.parameters.switching: sat, time.step: 0.0002}
      percent_of: 1.0
      abs: true
    - column: chattering.surface.amplitude
      where: {variant: smc_canonical, slaves.controller.parameters.switching: tanh, time.step: 0.0005}
      divide:
        where: {variant: smc_canonical, slaves.controller.parameters.switching: sat, time.step: 0.0005}
      percent_of: 1.0
      abs: true
    - column: chattering.surface.amplitude
      where: {variant: smc_canonical, slaves.controller.parameters.switching: tanh, time.step: 0.001}
      divide:
        where: {variant: smc_canonical, slaves.controller.parameters.switching: sat, time.step: 0.001}
      percent_of: 1.0
      abs: true
    - column: chattering.surface.amplitude
      where: {variant: smc_canonical, slaves.controller.parameters.switching: tanh, time.step: 0.002}
      divide:
        where: {variant: smc_canonical, slaves.controller.parameters.switching: sat, time.step: 0.002}
      percent_of: 1.0
      abs: true
    - column: chattering.surface.amplitude
      where: {variant: smc_canonical, slaves.controller.parameters.switching: tanh, time.step: 0.005}
      divide:
        where: {variant: smc_canonical, slaves.controller.parameters.switching: sat, time.step: 0.005}
      percent_of: 1.0
      abs: true
    combine: max
    format: .0f
- doc: docs/chattering.md
  text: the SMC) and its torque's variation within {} %.
  values:
  - from: discretization
    of:
    - column: chattering.torque.tv_rate
      where: {variant: proposed, slaves.controller.parameters.switching: tanh, time.step: 0.0001}
      divide:
        where: {variant: proposed, slaves.controller.parameters.switching: sat, time.step: 0.0001}
      percent_of: 1.0
      abs: true
    - column: chattering.torque.tv_rate
      where: {variant: proposed, slaves.controller.parameters.switching: tanh, time.step: 0.0002}
      divide:
        where: {variant: proposed, slaves.controller.parameters.switching: sat, time.step: 0.0002}
      percent_of: 1.0
      abs: true
    - column: chattering.torque.tv_rate
      where: {variant: proposed, slaves.controller.parameters.switching: tanh, time.step: 0.0005}
      divide:
        where: {variant: proposed, slaves.controller.parameters.switching: sat, time.step: 0.0005}
      percent_of: 1.0
      abs: true
    - column: chattering.torque.tv_rate
      where: {variant: proposed, slaves.controller.parameters.switching: tanh, time.step: 0.001}
      divide:
        where: {variant: proposed, slaves.controller.parameters.switching: sat, time.step: 0.001}
      percent_of: 1.0
      abs: true
    - column: chattering.torque.tv_rate
      where: {variant: proposed, slaves.controller.parameters.switching: tanh, time.step: 0.002}
      divide:
        where: {variant: proposed, slaves.controller.parameters.switching: sat, time.step: 0.002}
      percent_of: 1.0
      abs: true
    - column: chattering.torque.tv_rate
      where: {variant: proposed, slaves.controller.parameters.switching: tanh, time.step: 0.005}
      divide:
        where: {variant: proposed, slaves.controller.parameters.switching: sat, time.step: 0.005}
      percent_of: 1.0
      abs: true
    - column: chattering.torque.tv_rate
      where: {variant: smc_canonical, slaves.controller.parameters.switching: tanh, time.step: 0.0001}
      divide:
        where: {variant: smc_canonical, slaves.controller.parameters.switching: sat, time.step: 0.0001}
      percent_of: 1.0
      abs: true
    - column: chattering.torque.tv_rate
      where: {variant: smc_canonical, slaves.controller.parameters.switching: tanh, time.step: 0.0002}
      divide:
        where: {variant: smc_canonical, slaves.controller.parameters.switching: sat, time.step: 0.0002}
      percent_of: 1.0
      abs: true
    - column: chattering.torque.tv_rate
      where: {variant: smc_canonical, slaves.controller.parameters.switching: tanh, time.step: 0.0005}
      divide:
        where: {variant: smc_canonical, slaves.controller.parameters.switching: sat, time.step: 0.0005}
      percent_of: 1.0
      abs: true
    - column: chattering.torque.tv_rate
      where: {variant: smc_canonical, slaves.controller.parameters.switching: tanh, time.step: 0.001}
      divide:
        where: {variant: smc_canonical, slaves.controller.parameters.switching: sat, time.step: 0.001}
      percent_of: 1.0
      abs: true
    - column: chattering.torque.tv_rate
      where: {variant: smc_canonical, slaves.controller.parameters.switching: tanh, time.step: 0.002}
      divide:
        where: {variant: smc_canonical, slaves.controller.parameters.switching: sat, time.step: 0.002}
      percent_of: 1.0
      abs: true
    - column: chattering.torque.tv_rate
      where: {variant: smc_canonical, slaves.controller.parameters.switching: tanh, time.step: 0.005}
      divide:
        where: {variant: smc_canonical, slaves.controller.parameters.switching: sat, time.step: 0.005}
      percent_of: 1.0
      abs: true
    combine: max
    format: .1f
- doc: README.md
  text: '  rate ζ2ω2 = {} 1/s and adds {} to {} s per decade above 10 rad; with the observer the loop'
  values:
  - {from: model_numbers, file: model.json, key: plant.zeta_omega.1, format: .3f}
  - from: reference_plant_states
    file: reference.json
    of:
    - key: [series_increments, plant_states, '100']
    - key: [series_increments, plant_states, '1000']
    - key: [series_increments, plant_states, '10000']
    - key: [series_increments, plant_states, '100000']
    combine: min
    format: .0f
  - from: reference_plant_states
    file: reference.json
    of:
    - key: [series_increments, plant_states, '100']
    - key: [series_increments, plant_states, '1000']
    - key: [series_increments, plant_states, '10000']
    - key: [series_increments, plant_states, '100000']
    combine: max
    format: .0f
- doc: docs/sweeps.md
  text: The two-mode plant with true states costs in continuous time what it costs at h = 0.1 ms, {} to {} s
  values:
  - from: reference_plant_states
    file: reference.json
    of:
    - key: [series_increments, plant_states, '100']
    - key: [series_increments, plant_states, '1000']
    - key: [series_increments, plant_states, '10000']
    - key: [series_increments, plant_states, '100000']
    combine: min
    format: .0f
  - from: reference_plant_states
    file: reference.json
    of:
    - key: [series_increments, plant_states, '100']
    - key: [series_increments, plant_states, '1000']
    - key: [series_increments, plant_states, '10000']
    - key: [series_increments, plant_states, '100000']
    combine: max
    format: .0f
- doc: docs/sweeps.md
  text: '  time grows like an exponentially convergent loop''s ({} to {} s per decade from 0.1 to 10 rad): the super-linear'
  values:
  - from: reference
    file: reference.json
    of:
    - key: [increments, '1']
    - key: [increments, '10']
    combine: min
    format: .2f
  - from: reference
    file: reference.json
    of:
    - key: [increments, '1']
    - key: [increments, '10']
    combine: max
    format: .2f
- doc: docs/results.md
  text: '  model levels off at {} s in continuous time as the initial error grows (fixed-time behaviour, up to where the step'
  values:
  - {from: reference, file: reference.json, key: asymptote, format: '#.4g'}
- doc: docs/sweeps.md
  text: '  {} to {} s per decade without levelling off ({} s at 3.16e4 rad). The controller never sees'
  values:
  - from: fixed_time
    of:
    - column: tip.abs_band_time
      where: {variant: plant_states, signals.theta_d.value: 100.0, time.step: 0.0001}
      minus:
        where: {variant: plant_states, signals.theta_d.value: 10.0, time.step: 0.0001}
    - column: tip.abs_band_time
      where: {variant: plant_states, signals.theta_d.value: 1000.0, time.step: 0.0001}
      minus:
        where: {variant: plant_states, signals.theta_d.value: 100.0, time.step: 0.0001}
    - column: tip.abs_band_time
      where: {variant: plant_states, signals.theta_d.value: 10000.0, time.step: 0.0001}
      minus:
        where: {variant: plant_states, signals.theta_d.value: 1000.0, time.step: 0.0001}
    combine: min
    format: .0f
  - from: fixed_time
    of:
    - column: tip.abs_band_time
      where: {variant: plant_states, signals.theta_d.value: 100.0, time.step: 0.0001}
      minus:
        where: {variant: plant_states, signals.theta_d.value: 10.0, time.step: 0.0001}
    - column: tip.abs_band_time
      where: {variant: plant_states, signals.theta_d.value: 1000.0, time.step: 0.0001}
      minus:
        where: {variant: plant_states, signals.theta_d.value: 100.0, time.step: 0.0001}
    - column: tip.abs_band_time
      where: {variant: plant_states, signals.theta_d.value: 10000.0, time.step: 0.0001}
      minus:
        where: {variant: plant_states, signals.theta_d.value: 1000.0, time.step: 0.0001}
    combine: max
    format: .0f
  - from: fixed_time
    column: tip.abs_band_time
    where: {variant: plant_states, signals.theta_d.value: 31622.776601683792, time.step: 0.0001}
    format: '#.4g'
- doc: README.md
  text: '  settles in {} % (95 % CI {} to {} %), mostly failing on plants that give its flat output a'
  values:
  - from: montecarlo
    file: summary.json
    key: [proposed, fraction]
    format: .0f
    scale: 100.0
  - from: montecarlo
    file: summary.json
    key: [proposed, ci95, 0]
    format: .0f
    scale: 100.0
  - from: montecarlo
    file: summary.json
    key: [proposed, ci95, 1]
    format: .0f
    scale: 100.0
- doc: README.md
  text: '  settles {} of these {} (95 % CI {} to {} %): a result for plants inside the box it was designed for.'
  values:
  - from: montecarlo
    file: summary.json
    key: [robust, settled]
    format: .0f
  - from: montecarlo
    file: summary.json
    key: [robust, runs]
    format: .0f
  - from: montecarlo
    file: summary.json
    key: [robust, ci95, 0]
    format: .0f
    scale: 100.0
  - from: montecarlo
    file: summary.json
    key: [robust, ci95, 1]
    format: .0f
    scale: 100.0
- doc: docs/sweeps.md
  text: ; the {} runs that did not settle were run again at h = 0.1 ms).
  values:
  - from: montecarlo
    file: summary.json
    of:
    - key: [proposed, runs]
    - key: [proposed, settled]
      scale: -1.0
    - key: [robust, runs]
    - key: [robust, settled]
      scale: -1.0
    - key: [smc_canonical, runs]
    - key: [smc_canonical, settled]
      scale: -1.0
    combine: sum
    format: .0f
- doc: docs/sweeps.md
  text: and {} % over the three untuned seeds.
  values:
  - from: montecarlo
    file: summary.json
    key: [proposed, fraction]
    format: .0f
    scale: 100.0
- doc: docs/sweeps.md
  text: '- Of the proposed design''s {} failures, {} are plants whose J_t φ1''(0) exceeds the design''s: the'
  values:
  - from: montecarlo
    file: summary.json
    of:
    - key: [proposed, runs]
    - key: [proposed, settled]
      scale: -1.0
    combine: sum
    format: .0f
  - from: montecarlo
    file: summary.json
    key: [proposed, not_settled, right-half-plane zero]
    format: .0f
    default: 0.0
- doc: docs/sweeps.md
  text: '  flat output it slides on then has a right-half-plane zero. The other {} have ρ < 1 but a softer'
  values:
  - from: montecarlo
    file: summary.json
    of:
    - key: [proposed, runs]
    - key: [proposed, settled]
      scale: -1.0
    - key: [proposed, not_settled, right-half-plane zero]
      default: 0.0
      scale: -1.0
    combine: sum
    format: .0f
- doc: docs/sweeps.md
  text: '  first mode than the settled plants (mean ω1 {} rad/s for the unstable, {} for the diverged,'
  values:
  - from: montecarlo
    column: slaves.plant.parameters.omega1
    where:
      variant: proposed
      class: unstable
    reduce: mean
    format: .1f
  - from: montecarlo
    column: slaves.plant.parameters.omega1
    where:
      variant: proposed
      class: diverged
    reduce: mean
    format: .1f
- doc: docs/sweeps.md
  text: '  {} for the settled): a cause the zero test does not cover.'
  values:
  - from: montecarlo
    column: slaves.plant.parameters.omega1
    where:
      variant: proposed
      class: settled
    reduce: mean
    format: .1f
- doc: docs/sweeps.md
  text: design, whose flat output keeps ρ ≤ 1 over the whole box, settles all {} of these
  values:
  - from: montecarlo
    file: summary.json
    key: [robust, settled]
    format: .0f
- doc: docs/sweeps.md
  text: '  draws, including those {}, which the zero argument'
  values:
  - from: montecarlo
    file: summary.json
    of:
    - key: [proposed, runs]
    - key: [proposed, settled]
      scale: -1.0
    - key: [proposed, not_settled, right-half-plane zero]
      default: 0.0
      scale: -1.0
    combine: sum
    format: .0f
- doc: docs/sweeps.md
  text: '  (Wilson interval {} to {} %), not a guarantee beyond it; on another seed (21, 250 plants) it settles {} of {}'
  values:
  - from: montecarlo
    file: summary.json
    key: [robust, ci95, 0]
    format: .1f
    scale: 100.0
  - from: montecarlo
    file: summary.json
    key: [robust, ci95, 1]
    format: .0f
    scale: 100.0
  - {from: robust_seed21, file: summary.json, key: robust.settled, format: .0f}
  - {from: robust_seed21, file: summary.json, key: robust.runs, format: .0f}
- doc: docs/sweeps.md
  text: it costs {} s of median settling
  values:
  - from: montecarlo
    file: summary.json
    key: [robust, median_settling_time]
    format: .1f
    minus:
      file: summary.json
      key: [proposed, median_settling_time]
- doc: docs/sweeps.md
  text: '  time ({} s against {} s). On the nominal plant it settles in {} s (overshoot {} %)'
  values:
  - from: montecarlo
    file: summary.json
    key: [robust, median_settling_time]
    format: .2f
  - from: montecarlo
    file: summary.json
    key: [proposed, median_settling_time]
    format: .2f
  - {from: robust_nominal, key: variants.robust.tip.settling_time, format: .2f}
  - {from: robust_nominal, key: variants.robust.tip.overshoot_pct, format: .2f}
- doc: docs/sweeps.md
  text: '  against {} s for the nominal design at the same η.'
  values:
  - {from: proposed_nominal, key: variants.proposed.tip.settling_time, format: .2f}
- doc: docs/sweeps.md
  text: the nominal design's count moves from {} to {} between seeds
  values:
  - from: montecarlo
    file: summary.json
    of:
    - key: [proposed, seeds, '11', settled]
    - key: [proposed, seeds, '12', settled]
    - key: [proposed, seeds, '13', settled]
    combine: min
    format: .0f
  - from: montecarlo
    file: summary.json
    of:
    - key: [proposed, seeds, '11', settled]
    - key: [proposed, seeds, '12', settled]
    - key: [proposed, seeds, '13', settled]
    combine: max
    format: .0f
- doc: README.md
  text: '- **The observer** is in effect linear with the default gains (about {} s per decade of initial'
  values:
  - from: observer_sweep
    of:
    - column: observer.convergence_time
      where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 7854.0}
      minus:
        where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 785.0}
    - column: observer.convergence_time
      where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 78540.0}
      minus:
        where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 7854.0}
    - column: observer.convergence_time
      where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 785400.0}
      minus:
        where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 78540.0}
    - column: observer.convergence_time
      where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 7854000.0}
      minus:
        where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 785400.0}
    - column: observer.convergence_time
      where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 78540000.0}
      minus:
        where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 7854000.0}
    - column: observer.convergence_time
      where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 785400000.0}
      minus:
        where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 78540000.0}
    combine: mean
    format: .1f
- doc: README.md
  text: '  error; it passes its bound T_FTSMO = {} s between 7.85e7 rad ({} s) and 7.85e8 rad ({} s)); eq. (32) is not'
  values:
  - from: observer_sweep
    column: bounds.T_ftsmo
    where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 785.0}
    format: .2f
  - from: observer_sweep
    column: observer.convergence_time
    where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 78540000.0}
    format: .3f
  - from: observer_sweep
    column: observer.convergence_time
    where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 785400000.0}
    format: .3f
- doc: docs/results.md
  text: '  size ends it); the observer does not: its time grows about {} s per decade of initial'
  values:
  - from: observer_sweep
    of:
    - column: observer.convergence_time
      where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 7854.0}
      minus:
        where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 785.0}
    - column: observer.convergence_time
      where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 78540.0}
      minus:
        where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 7854.0}
    - column: observer.convergence_time
      where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 785400.0}
      minus:
        where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 78540.0}
    - column: observer.convergence_time
      where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 7854000.0}
      minus:
        where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 785400.0}
    - column: observer.convergence_time
      where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 78540000.0}
      minus:
        where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 7854000.0}
    - column: observer.convergence_time
      where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 785400000.0}
      minus:
        where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 78540000.0}
    combine: mean
    format: .1f
- doc: docs/results.md
  text: '  estimation error and passes T_FTSMO between 7.85e7 rad ({} s) and 7.85e8 rad ({} s), and with gains large enough for its'
  values:
  - from: observer_sweep
    column: observer.convergence_time
    where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 78540000.0}
    format: .3f
  - from: observer_sweep
    column: observer.convergence_time
    where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 785400000.0}
    format: .3f
- doc: docs/controllers.md
  text: with the default gains k1 = k2 = 1 the convergence time grows about {} s
  values:
  - from: observer_sweep
    of:
    - column: observer.convergence_time
      where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 7854.0}
      minus:
        where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 785.0}
    - column: observer.convergence_time
      where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 78540.0}
      minus:
        where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 7854.0}
    - column: observer.convergence_time
      where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 785400.0}
      minus:
        where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 78540.0}
    - column: observer.convergence_time
      where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 7854000.0}
      minus:
        where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 785400.0}
    - column: observer.convergence_time
      where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 78540000.0}
      minus:
        where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 7854000.0}
    - column: observer.convergence_time
      where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 785400000.0}
      minus:
        where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 78540000.0}
    combine: mean
    format: .1f
- doc: docs/controllers.md
  text: T_FTSMO = {} s between 7.85e7 rad ({} s) and 7.85e8 rad ({} s); with k1 = k2 = ‖L‖ = {}, where the nonlinear injection
  values:
  - from: observer_sweep
    column: bounds.T_ftsmo
    where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 785.0}
    format: .2f
  - from: observer_sweep
    column: observer.convergence_time
    where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 78540000.0}
    format: .3f
  - from: observer_sweep
    column: observer.convergence_time
    where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 785400000.0}
    format: .3f
  - {from: model_numbers, file: model.json, key: observer.L_norm, format: .3g}
- doc: docs/controllers.md
  text: 'dominates as Theorem 2 asks, eq. (32) gives {} s and {} to {} s are measured. Why:'
  values:
  - from: observer_sweep
    column: bounds.T_ftsmo
    where: {variant: alongside_nonlinear, slaves.observer.parameters.initial.0: 785.0}
    format: .2e
  - from: observer_sweep
    column: observer.convergence_time
    where: {variant: alongside_nonlinear}
    reduce: min
    format: .1f
  - from: observer_sweep
    column: observer.convergence_time
    where: {variant: alongside_nonlinear}
    reduce: max
    format: .1f
- doc: docs/controllers.md
  text: which sets the convergence time below about 1e3 rad ({} s).
  values:
  - from: observer_sweep
    column: observer.convergence_time
    where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 785.0}
    format: .2f
- doc: docs/sweeps.md
  text: by the initial error; above it the observer with the default gains costs {} to {} s per decade (about {} on
  values:
  - from: observer_sweep
    of:
    - column: observer.convergence_time
      where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 7854.0}
      minus:
        where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 785.0}
    - column: observer.convergence_time
      where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 78540.0}
      minus:
        where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 7854.0}
    - column: observer.convergence_time
      where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 785400.0}
      minus:
        where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 78540.0}
    - column: observer.convergence_time
      where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 7854000.0}
      minus:
        where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 785400.0}
    - column: observer.convergence_time
      where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 78540000.0}
      minus:
        where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 7854000.0}
    - column: observer.convergence_time
      where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 785400000.0}
      minus:
        where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 78540000.0}
    combine: min
    format: .2f
  - from: observer_sweep
    of:
    - column: observer.convergence_time
      where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 7854.0}
      minus:
        where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 785.0}
    - column: observer.convergence_time
      where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 78540.0}
      minus:
        where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 7854.0}
    - column: observer.convergence_time
      where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 785400.0}
      minus:
        where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 78540.0}
    - column: observer.convergence_time
      where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 7854000.0}
      minus:
        where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 785400.0}
    - column: observer.convergence_time
      where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 78540000.0}
      minus:
        where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 7854000.0}
    - column: observer.convergence_time
      where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 785400000.0}
      minus:
        where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 78540000.0}
    combine: max
    format: .2f
  - from: observer_sweep
    of:
    - column: observer.convergence_time
      where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 7854.0}
      minus:
        where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 785.0}
    - column: observer.convergence_time
      where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 78540.0}
      minus:
        where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 7854.0}
    - column: observer.convergence_time
      where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 785400.0}
      minus:
        where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 78540.0}
    - column: observer.convergence_time
      where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 7854000.0}
      minus:
        where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 785400.0}
    - column: observer.convergence_time
      where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 78540000.0}
      minus:
        where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 7854000.0}
    - column: observer.convergence_time
      where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 785400000.0}
      minus:
        where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 78540000.0}
    combine: mean
    format: .1f
- doc: docs/sweeps.md
  text: average), the logarithmic growth of a linear observer, and passes its own bound T_FTSMO = {} s
  values:
  - from: observer_sweep
    column: bounds.T_ftsmo
    where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 785.0}
    format: .2f
- doc: docs/sweeps.md
  text: between 7.85e7 and 7.85e8 rad ({} and {} s there). With gains large enough for the nonlinear injection to
  values:
  - from: observer_sweep
    column: observer.convergence_time
    where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 78540000.0}
    format: .3f
  - from: observer_sweep
    column: observer.convergence_time
    where: {variant: alongside_linear, slaves.observer.parameters.initial.0: 785400000.0}
    format: .2f
- doc: docs/sweeps.md
  text: '  the nominal design settled in {} of {} runs of seed 2026 (median {} s); with η = 30 (d̄ = 25)'
  values:
  - from: montecarlo_2026_eta
    file: summary.json
    key: [default_eta, settled]
    format: .0f
  - from: montecarlo_2026_eta
    file: summary.json
    key: [default_eta, runs]
    format: .0f
  - from: montecarlo_2026_eta
    file: summary.json
    key: [default_eta, median_settling_time]
    format: .2f
- doc: docs/sweeps.md
  text: '  in {} of {} on that seed (median {} s)'
  values:
  - from: montecarlo_2026
    file: summary.json
    key: [proposed, settled]
    format: .0f
  - from: montecarlo_2026
    file: summary.json
    key: [proposed, runs]
    format: .0f
  - from: montecarlo_2026
    file: summary.json
    key: [proposed, median_settling_time]
    format: .2f
- doc: docs/hil.md
  text: settles in {} s, overshoot {} %, peak {} V, steady-state RMS
  values:
  - {from: quanser, key: variants.main.tip.settling_time, format: .3f}
  - {from: quanser, key: variants.main.tip.overshoot_pct, format: .2f}
  - {from: quanser, key: variants.main.control.peak_abs, format: .2f}
- doc: docs/compiled.md
  text: 'bit to the Python controller at `step_multiple: 4` and the same metrics, with {} ticks'
  values:
  - from: compiled_sampled
    key: [variants, main, clocks, controller.sample]
    format: .0f
- doc: docs/exchange.md
  text: '  {} rad: the controller''s torque reaches the plant one step later in Jacobi.'
  values:
  - {from: compiled_jacobi, signal: plant.theta_t, reduce: max_abs_diff, against: compiled_gauss_seidel, format: .1e}
- doc: docs/sweeps.md
  text: '  then its open-loop ring-down at ζ2ω2 = {} 1/s, set by the assumed damping ζ2 = 0.01, not by the'
  values:
  - {from: model_numbers, file: model.json, key: plant.zeta_omega.1, format: .3f}
- doc: docs/chattering.md
  text: ends in a sustained cycle near {} Hz, just above mode 2's {} Hz, with
  values:
  - {from: ft_observer_100, key: variants.plant_observer.chattering.tip.cycle_hz, format: .2g}
  - {from: model_numbers, file: model.json, key: plant.hz.1, format: .1f}
- doc: docs/controllers.md
  text: shows up in θ_c ({} p2) and is read as
  values:
  - {from: model_numbers, file: model.json, key: beam.modes.1.dphi0, format: .2f}
- doc: docs/controllers.md
  text: bias from the unmodelled mode (RMS {} % of the
  values:
  - {from: paper_comparison, key: variants.proposed.observer.rms_error, format: .1f, scale: 100.0}
- doc: docs/sweeps.md
  text: (T_ctrl = {} s, plus T_FTSMO = {} s with the
  values:
  - {from: paper_comparison, key: variants.proposed.bounds.T_ctrl, format: .1f}
  - {from: paper_comparison, key: variants.proposed.bounds.T_ftsmo, format: .2f}
- doc: docs/results.md
  text: '  within ±{} %). Its steady-state error is far below the paper''s'
  values:
  - from: paper_comparison
    of:
    - {key: variants.proposed.tip.ise, percent_of: 0.651, abs: true}
    - {key: variants.proposed.tip.iae, percent_of: 1.165, abs: true}
    - {key: variants.proposed.tip.itse, percent_of: 0.462, abs: true}
    - {key: variants.proposed.tip.itae, percent_of: 1.088, abs: true}
    combine: max
    format: .1f
- doc: docs/chattering.md
  text: With noise alone the two models are within a factor of {} of each other;
  values:
  - from: measurement
    of:
    - column: tip.steady_state_rms
      where: {variant: rig_sat, slaves.tip_sensor.parameters.noise_std: 1.0e-05, slaves.tip_sensor.parameters.counts: 0, slaves.tip_sensor.parameters.delay_steps: 0}
      divide:
        where: {variant: sat, slaves.tip_sensor.parameters.noise_std: 1.0e-05, slaves.tip_sensor.parameters.counts: 0, slaves.tip_sensor.parameters.delay_steps: 0}
    - column: tip.steady_state_rms
      where: {variant: rig_sat, slaves.tip_sensor.parameters.noise_std: 0.0001, slaves.tip_sensor.parameters.counts: 0, slaves.tip_sensor.parameters.delay_steps: 0}
      divide:
        where: {variant: sat, slaves.tip_sensor.parameters.noise_std: 0.0001, slaves.tip_sensor.parameters.counts: 0, slaves.tip_sensor.parameters.delay_steps: 0}
    - column: tip.steady_state_rms
      where: {variant: rig_sat, slaves.tip_sensor.parameters.noise_std: 0.001, slaves.tip_sensor.parameters.counts: 0, slaves.tip_sensor.parameters.delay_steps: 0}
      divide:
        where: {variant: sat, slaves.tip_sensor.parameters.noise_std: 0.001, slaves.tip_sensor.parameters.counts: 0, slaves.tip_sensor.parameters.delay_steps: 0}
    - column: chattering.tip.ptp
      where: {variant: rig_sat, slaves.tip_sensor.parameters.noise_std: 1.0e-05, slaves.tip_sensor.parameters.counts: 0, slaves.tip_sensor.parameters.delay_steps: 0}
      divide:
        where: {variant: sat, slaves.tip_sensor.parameters.noise_std: 1.0e-05, slaves.tip_sensor.parameters.counts: 0, slaves.tip_sensor.parameters.delay_steps: 0}
    - column: chattering.tip.ptp
      where: {variant: rig_sat, slaves.tip_sensor.parameters.noise_std: 0.0001, slaves.tip_sensor.parameters.counts: 0, slaves.tip_sensor.parameters.delay_steps: 0}
      divide:
        where: {variant: sat, slaves.tip_sensor.parameters.noise_std: 0.0001, slaves.tip_sensor.parameters.counts: 0, slaves.tip_sensor.parameters.delay_steps: 0}
    - column: chattering.tip.ptp
      where: {variant: rig_sat, slaves.tip_sensor.parameters.noise_std: 0.001, slaves.tip_sensor.parameters.counts: 0, slaves.tip_sensor.parameters.delay_steps: 0}
      divide:
        where: {variant: sat, slaves.tip_sensor.parameters.noise_std: 0.001, slaves.tip_sensor.parameters.counts: 0, slaves.tip_sensor.parameters.delay_steps: 0}
    - column: chattering.torque.hp_rms
      where: {variant: rig_sat, slaves.tip_sensor.parameters.noise_std: 1.0e-05, slaves.tip_sensor.parameters.counts: 0, slaves.tip_sensor.parameters.delay_steps: 0}
      divide:
        where: {variant: sat, slaves.tip_sensor.parameters.noise_std: 1.0e-05, slaves.tip_sensor.parameters.counts: 0, slaves.tip_sensor.parameters.delay_steps: 0}
    - column: chattering.torque.hp_rms
      where: {variant: rig_sat, slaves.tip_sensor.parameters.noise_std: 0.0001, slaves.tip_sensor.parameters.counts: 0, slaves.tip_sensor.parameters.delay_steps: 0}
      divide:
        where: {variant: sat, slaves.tip_sensor.parameters.noise_std: 0.0001, slaves.tip_sensor.parameters.counts: 0, slaves.tip_sensor.parameters.delay_steps: 0}
    - column: chattering.torque.hp_rms
      where: {variant: rig_sat, slaves.tip_sensor.parameters.noise_std: 0.001, slaves.tip_sensor.parameters.counts: 0, slaves.tip_sensor.parameters.delay_steps: 0}
      divide:
        where: {variant: sat, slaves.tip_sensor.parameters.noise_std: 0.001, slaves.tip_sensor.parameters.counts: 0, slaves.tip_sensor.parameters.delay_steps: 0}
    combine: max
    format: .1f
- doc: docs/controllers.md
  text: '  first-mode motion; the loop then settles in {} s with the default poles (−30 to −45 s⁻¹) and in {} s with'
  values:
  - {from: observer_poles, key: variants.proposed.tip.settling_time, format: .2f}
  - {from: observer_poles_fast, key: variants.proposed.tip.settling_time, format: .2f}
- doc: docs/controllers.md
  text: '  −60 to −90 s⁻¹, instead of {} s. The'
  values:
  - {from: paper_comparison, key: variants.proposed.tip.settling_time, format: .2f}
- doc: README.md
  text: '  with the nested controller diverges from {} rad at h = 1 ms ({} rad at 0.1 ms). On the two-mode'
  values:
  - from: fixed_time
    column: signals.theta_d.value
    where: {time.step: 0.001, status: failed}
    reduce: min
    format: .0e
  - from: fixed_time
    column: signals.theta_d.value
    where: {time.step: 0.0001, status: failed}
    reduce: min
    format: .0e
- doc: docs/sweeps.md
  text: '  controller fails (a NaN after {} to {} steps) from {} rad at h = 1 ms and at {} rad at'
  values:
  - from: fixed_time
    column: run.ticks
    where: {status: failed}
    reduce: min
    format: .0f
  - from: fixed_time
    column: run.ticks
    where: {status: failed}
    reduce: max
    format: .0f
  - from: fixed_time
    column: signals.theta_d.value
    where: {time.step: 0.001, status: failed}
    reduce: min
    format: .0e
  - from: fixed_time
    column: signals.theta_d.value
    where: {time.step: 0.0001, status: failed}
    reduce: min
    format: .0e
- doc: docs/sweeps.md
  text: '  robust: raising φ1''(0) (×{} or ×{}) does not help'
  values:
  - {from: proposed_nominal, key: variants.proposed.robustness.rho_max, format: .3g}
  - {from: model_numbers, file: model.json, key: physical_box.rho.max, format: .2f}
- doc: docs/performance.md
  text: 'native loop, stepping {} million communication steps (`run.ticks` summed: the 60 runs'
  values:
  - from: fixed_time_compiled
    column: run.ticks
    reduce: sum
    scale: 1.0e-6
    format: .1f
- doc: docs/performance.md
  text: 'The Monte Carlo study ({} runs of 10 s at h = 1 ms, {} million steps, and the {} that do'
  values:
  - from: montecarlo_compiled
    column: run.ticks
    reduce: count
    format: .0f
  - from: montecarlo_compiled
    column: run.ticks
    reduce: sum
    scale: 1.0e-6
    format: .1f
  - from: montecarlo_compiled
    column: run.ticks
    where:
      recheck.status: completed
    reduce: count
    format: .0f
