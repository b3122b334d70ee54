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
