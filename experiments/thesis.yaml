# The chapter-7 experiment of the thesis: every tracking scenario × controller, plus the step
# tests of the four PDC tunings (Tables 7.2, 7.4–7.7, Figs 7.1–7.15).
name: thesis
title: "tiago-ftc: thesis chapter 7 reproduced"
robot: ../configs/robot/tiago_head.yaml          # relative to this file
synthesis: ../configs/synthesis/thesis.yaml
seed: 0                                          # seed of the measurement noise (none by default)
duration: null                                   # s; null = each scenario's own duration
runs:
  - scenario: no-fault
    controllers: [complete, complete-pio, no-integral, pid]
  - scenario: mass-on-top
    controllers: [complete, complete-pio, no-integral, pid]
  - scenario: time-varying-force
    controllers: [complete, complete-pio, no-integral, pid]
  - scenario: step
    controllers: [tuning-stable, tuning-identity-lqr, tuning-bryson, tuning-weighted-bryson]
# What the report shows and against what it is judged (tiago_ftc.config.experiment.ReportSpec).
report:
  thesis_comparison: true          # these scenarios are the thesis's: its numbers go beside ours
  thesis_controller: complete      # our run of the thesis's scheme
  candidate_controller: complete-pio
  baseline_controller: pid         # the robot's stock loop
  figures:
    - {kind: step_responses, stem: fig7_01_step_responses, scenario: step,
       controllers: [tuning-stable, tuning-identity-lqr, tuning-bryson, tuning-weighted-bryson],
       caption: "Step responses of the four PDC tunings (thesis Fig 7.1)."}
    - {kind: premises, stem: fig7_02_premises_memberships, scenario: time-varying-force,
       controllers: [complete-pio, complete],
       caption: "Premises and rule memberships along the time-varying-force run (Fig 7.2)."}
    - {kind: ts_matrices, stem: fig7_03_ts_matrices, scenario: time-varying-force,
       controllers: [complete-pio, complete],
       caption: "Scheduled TS matrix entries along the same run (Fig 7.3)."}
    - {kind: pole_maps, stem: fig7_04_pole_maps,
       caption: "Vertex closed-loop poles of every design inside its LMI region (Fig 7.4)."}
    - {kind: states, stem: fig7_06_states_mass-on-top, scenario: mass-on-top, controllers: [complete],
       caption: "States and references, complete, mass on top (Fig 7.6)."}
    - {kind: torques, stem: fig7_07_torques_mass-on-top, scenario: mass-on-top, controllers: [complete],
       caption: "Torques, complete, mass on top (Fig 7.7)."}
    - {kind: compensation, stem: fig7_08_compensation_mass-on-top, scenario: mass-on-top,
       controllers: [complete, complete-pio, no-integral],
       caption: "True and estimated fault torques, mass on top (Fig 7.8)."}
    - {kind: errors, stem: fig7_09_errors_mass-on-top, scenario: mass-on-top,
       controllers: [complete, complete-pio, no-integral, pid],
       caption: "Tracking errors of every controller, mass on top (Fig 7.9)."}
    - {kind: force, stem: fig7_10_force_mass-on-top, scenario: mass-on-top,
       controllers: [complete-pio, complete],
       caption: "Force reconstructed from the fault-torque estimate, mass on top (Fig 7.10)."}
    - {kind: states, stem: fig7_11_states_time-varying-force, scenario: time-varying-force,
       controllers: [complete], caption: "States and references, complete, time-varying force (Fig 7.11)."}
    - {kind: torques, stem: fig7_12_torques_time-varying-force, scenario: time-varying-force,
       controllers: [complete], caption: "Torques, complete, time-varying force (Fig 7.12)."}
    - {kind: compensation, stem: fig7_13_compensation_time-varying-force, scenario: time-varying-force,
       controllers: [complete, complete-pio, no-integral],
       caption: "True and estimated fault torques, time-varying force (Fig 7.13)."}
    - {kind: errors, stem: fig7_14_errors_time-varying-force, scenario: time-varying-force,
       controllers: [complete, complete-pio, no-integral, pid],
       caption: "Tracking errors of every controller, time-varying force (Fig 7.14)."}
    - {kind: force, stem: fig7_15_force_time-varying-force, scenario: time-varying-force,
       controllers: [complete-pio, complete],
       caption: "Force reconstructed from the fault-torque estimate, time-varying force (Fig 7.15)."}
    - {kind: observer_error, stem: fig_observer_error,
       caption: "Error of the estimated pan velocity for every observer run."}
