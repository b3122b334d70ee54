# The chapter-7 experiment of the thesis: every tracking scenario × controller, plus the step
# tests of the four PDC tunings (Tables 7.2, 7.4–7.7, Figs 7.1–7.15).
name: thesis
title: "tiago-ftc: thesis chapter 7 reproduced"
robot: ../configs/robot/tiago_head.yaml          # relative to this file
synthesis: ../configs/synthesis/thesis.yaml
seed: 0                                          # seed of the measurement noise (none by default)
duration: null                                   # s; null = each scenario's own duration
runs:                                            # the thesis's reading (-pose) beside ours (docs/fidelity.md)
  - scenario: no-fault
    controllers: &tracking [complete-pose, complete-literal-pose, no-integral-pose, pid-pose,
                            complete, complete-literal, no-integral, pid, complete-pio]
  - scenario: mass-on-top
    controllers: *tracking
  - scenario: time-varying-force
    controllers: *tracking
  - scenario: step
    controllers: [tuning-stable, tuning-identity-lqr, tuning-bryson, tuning-weighted-bryson]
  # The hardware chain (docs/simulation.md): MX-64 encoders, velocity register, one sample of latency and
  # the servo (quantised current, torque map, friction); then the ablation under the mass, one
  # effect at a time (the servo also without friction feed-forward and uncompensated).
  - scenario: no-fault-hw
    controllers: &hardware [complete, complete-pio, complete-literal, pid, complete-lowpass,
                            complete-pio-lowpass]
  - scenario: mass-on-top-hw
    controllers: *hardware
  - scenario: time-varying-force-hw
    controllers: *hardware
  - scenario: mass-on-top-hw-encoder
    controllers: [complete-pio]
  - scenario: mass-on-top-hw-register
    controllers: [complete-pio]
  - scenario: mass-on-top-hw-latency
    controllers: [complete-pio]
  - scenario: mass-on-top-hw-servo
    controllers: [complete-pio, complete]
  - scenario: mass-on-top-hw-servo-noff
    controllers: [complete-pio, complete]
  - scenario: mass-on-top-hw-servo-raw
    controllers: [complete-pio, complete]
  # Structural mismatch (docs/robots.md): designed on the thesis model, run on the published TIAGo head
  # (URDF: off-axis COM, products of inertia, camera lumped in); runs named <controller>@<plant>.
  - scenario: no-fault
    controllers: &mismatch [complete, complete-pio, pid]
    plant: ../configs/robot/tiago_head_urdf.yaml
  - scenario: mass-on-top
    controllers: *mismatch
    plant: ../configs/robot/tiago_head_urdf.yaml
  - scenario: time-varying-force
    controllers: *mismatch
    plant: ../configs/robot/tiago_head_urdf.yaml
  # Physical loads (docs/simulation.md, "MuJoCo plant"): the mass as a body welded on the head, a
  # heavier one off-centre, and one resting on the plate that slides off; beside the point force.
  - scenario: mass-on-top-body
    controllers: &loads [complete, complete-pio, pid]
  - scenario: offset-load-body
    controllers: *loads
  - scenario: sliding-load
    controllers: *loads
# What the report shows and against what it is judged (tiago_ftc.config.experiment.ReportSpec).
report:
  thesis_comparison: true          # these scenarios are the thesis's: its numbers go beside ours
  thesis_controller: complete-pose # our run of the thesis's scheme, in the thesis's reading
  trajectory_controller: complete  # our reading: velocity feed-forward, the γ-optimal design of docs/synthesis.md
  literal_controller: complete-literal   # eqs. 4.10 and 5.10 as printed (per-sample integral, literal RUIO direction)
  candidate_controller: complete-pio
  baseline_controller: pid-pose    # the robot's stock loop with position set-points
  ratio_tolerance: 2.0             # a like-for-like row reproduces the thesis within 2x ...
  ratio_floor: 3.0                 # ... and does not at all beyond 3x
  mismatch_tolerance_deg2: 1.0     # runs on the URDF head pass below 1 deg² (stock loop not judged)
  load_counterparts:               # each physical load beside the point force it stands for
    mass-on-top-body: mass-on-top
    offset-load-body: mass-on-top
    sliding-load: mass-on-top
  figures:
    - {kind: mse_vs_thesis, stem: fig_mse_vs_thesis,
       caption: "Tracking MSE of every controller in the thesis's three scenarios beside its Tables 7.4–7.6; filled diamonds where the run reads the reference as the thesis does (pose)."}
    - {kind: step_maxima, stem: fig_step_maxima,
       caption: "Step-test maxima of the four tunings beside the thesis's Table 7.2 (diamonds)."}
    - {kind: step_responses, stem: fig7_01_step_responses, scenario: step,
       controllers: [tuning-stable, tuning-identity-lqr, tuning-bryson, tuning-weighted-bryson],
       caption: "Step responses of the four PDC tunings with the position and velocity limits dotted (thesis Fig 7.1)."}
    - {kind: premises, stem: fig7_02_premises_memberships, scenario: time-varying-force,
       controllers: [complete-pio, complete],
       caption: "Premises and rule memberships along the time-varying-force run (Fig 7.2)."}
    - {kind: ts_matrices, stem: fig7_03_ts_matrices, scenario: time-varying-force,
       controllers: [complete-pio, complete],
       caption: "Scheduled TS matrix entries along the same run (Fig 7.3)."}
    - {kind: pole_maps, stem: fig7_04_pole_maps,
       caption: "Vertex closed-loop poles of every design inside its LMI region (Fig 7.4)."}
    - {kind: states, stem: fig7_06_states_mass-on-top, scenario: mass-on-top, controllers: [complete-pose],
       caption: "States and references of the thesis's scheme in its reading, mass on top (Fig 7.6)."}
    - {kind: torques, stem: fig7_07_torques_mass-on-top, scenario: mass-on-top, controllers: [complete-pose],
       caption: "Torque split τ' = τ + G − f̂ of the thesis's scheme, mass on top (Fig 7.7)."}
    - {kind: compensation, stem: fig7_08_compensation_mass-on-top, scenario: mass-on-top,
       controllers: [complete-pose, complete-literal-pose, complete-pio],
       caption: "True and estimated fault torques, mass on top: tilt and literal RUIO directions, and the PI observer (Fig 7.8)."}
    - {kind: errors, stem: fig7_09_errors_mass-on-top, scenario: mass-on-top,
       controllers: [complete-pose, no-integral-pose, pid-pose, complete, complete-pio],
       caption: "Absolute tracking errors and their normalised cumulative sums, mass on top; dashed: the thesis's reading (Fig 7.9)."}
    - {kind: force, stem: fig7_10_force_mass-on-top, scenario: mass-on-top,
       controllers: [complete-pio, complete],
       caption: "Force magnitude and orientation reconstructed from the PI observer's fault estimate, mass on top (Fig 7.10)."}
    - {kind: states, stem: fig7_11_states_time-varying-force, scenario: time-varying-force,
       controllers: [complete-pose], caption: "States and references of the thesis's scheme in its reading, time-varying force (Fig 7.11)."}
    - {kind: torques, stem: fig7_12_torques_time-varying-force, scenario: time-varying-force,
       controllers: [complete-pose], caption: "Torque split τ' = τ + G − f̂ of the thesis's scheme, time-varying force (Fig 7.12)."}
    - {kind: compensation, stem: fig7_13_compensation_time-varying-force, scenario: time-varying-force,
       controllers: [complete-pose, complete-literal-pose, complete-pio],
       caption: "True and estimated fault torques, time-varying force (Fig 7.13)."}
    - {kind: errors, stem: fig7_14_errors_time-varying-force, scenario: time-varying-force,
       controllers: [complete-pose, no-integral-pose, pid-pose, complete, complete-pio],
       caption: "Absolute tracking errors and their normalised cumulative sums, time-varying force; dashed: the thesis's reading (Fig 7.14)."}
    - {kind: force, stem: fig7_15_force_time-varying-force, scenario: time-varying-force,
       controllers: [complete-pio, complete],
       caption: "Force magnitude and orientation reconstructed from the PI observer's fault estimate, time-varying force (Fig 7.15)."}
    - {kind: observer_error, stem: fig_observer_error, scenarios: [no-fault, mass-on-top, time-varying-force],
       controllers: [complete-pose, complete-literal-pose, pid-pose, complete, complete-literal, complete-pio],
       caption: "Error of the estimated pan velocity θ̂̇1 − θ̇1 in the thesis's three scenarios: the tilt and literal RUIO directions and the PI observer; dashed: the thesis's reading."}
    - {kind: observer_error, stem: fig_observer_error_hw, scenarios: [mass-on-top-hw],
       controllers: [complete, complete-literal, complete-pio, complete-lowpass, complete-pio-lowpass],
       caption: "The same error through the hardware chain (encoders, velocity register, latency, servo), mass on top: the literal direction's leak and the low-pass variants."}
