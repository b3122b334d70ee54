# A gaze planner's trajectory (a recorded reference, configs/scenarios/look-around.yaml): the
# head looks at seven targets along minimum-jerk moves while a 0.5 kg mass sits on it from 12 s
# to 30 s; the same trajectory played 1.5× faster. The figures are the default ones
# (config.experiment.default_figures): errors, states, torques, compensation and force.
name: look-around
title: "tiago-ftc: tracking a planner's trajectory under a mass on the head"
robot: ../configs/robot/tiago_head.yaml
synthesis: ../configs/synthesis/thesis.yaml
runs:
  - scenario: look-around
    controllers: [complete, complete-pio, no-integral, pid]
  - scenario: look-around-fast
    controllers: [complete, complete-pio, pid]
report:
  thesis_comparison: false         # not a scenario of the thesis: no thesis columns
