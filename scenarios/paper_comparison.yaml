# The paper's comparison (Tables 1 and 2, Figs. 2, 7, 8): the proposed controller against linear-
# surface SMCs with the same observer (stand-ins for FOSMC / "SMC 2-Mode", whose surface and gains
# are not public) and a collocated joint PD. Same plant, observer and assumptions as
# paper_regulation.yaml.
extends: paper_regulation.yaml
name: paper_comparison
description: Proposed controller vs linear-surface SMCs vs joint PD, paper preset.

plots:
  - {name: outputs, title: "Tip and joint angle (paper Fig. 2)", signals: [plant.theta_t, plant.theta_c]}
  # Fig. 7: the proposed scheme's s0 = e against the baseline's sliding variable s (each variant's
  # own `sliding` plot gives its signal to this panel of compare_sliding.png)
  - {name: sliding, title: "Sliding variable: proposed s0 = e, SMC s (paper Fig. 7)", signals: [controller.s0]}
  - {name: control, title: "Control input (paper Fig. 8)", signals: [controller.tau]}

variants:
  proposed: {}
  smc:
    # Stand-in for FOSMC: the paper's surface is not public. This is the classical linear surface
    # on the hub measurement, s = de_c/dt + lam_s e_c, with u = -(cB)^-1 (cA x + lam s + k sgn s).
    slaves.controller:
      type: python
      class: controllers.smc:LinearSMC
      parameters: {surface: joint, lam_s: 2.0, k: 0.5, lam: 5.0, switching: sign}
    plots: &smc_plots
      - {name: outputs, title: "Tip and joint angle", signals: [plant.theta_t, plant.theta_c]}
      - {name: sliding, title: "Sliding variable s", signals: [controller.s]}
      - {name: control, title: "Control input", signals: [controller.tau]}
  smc_canonical:
    # The best a linear surface does on this model: s on the flat-output error and its derivatives,
    # roots of s^3 + c2 s^2 + c1 s + c0 at -2, -2.5, -3.
    slaves.controller:
      type: python
      class: controllers.smc:LinearSMC
      parameters: {surface: canonical, poles: [-2.0, -2.5, -3.0], k: 0.5, lam: 5.0, switching: sign}
    plots: *smc_plots
  pd:
    slaves.controller:
      type: python
      class: controllers.pd:JointPD
      parameters: {kp: 0.2, kd: 0.3, tau_f: 0.01}
    connections:
      - plant.theta_t -> observer.y1
      - plant.theta_c -> observer.y2
      - plant.tau_cmd -> observer.u
      - plant.theta_c -> controller.theta_c
      - theta_d -> controller.theta_d
      - controller.tau -> plant.tau
    plots:
      - {name: outputs, title: "Tip and joint angle", signals: [plant.theta_t, plant.theta_c]}
      - {name: control, title: "Control input", signals: [controller.tau]}
