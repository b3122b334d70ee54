# Physical loads on the head designed with an inertia allowance (docs/synthesis.md, "Inertia
# allowance"): the thesis's synthesis with 0.75 kg more inertia at COG2. The load scenarios on
# the MuJoCo plant beside the point-force scenarios they stand for;
# benchmarks/bench_inertia_allowance.py compares the same runs designed without the allowance.
name: loads
title: "tiago-ftc: physical loads, designed with an inertia allowance"
robot: tiago_head
synthesis: payload
seed: 0
runs:
  - scenario: mass-on-top
    controllers: &loads [complete, complete-pio, pid]
  - scenario: look-around-fast
    controllers: *loads
  - scenario: mass-on-top-body
    controllers: *loads
  - scenario: offset-load-body
    controllers: *loads
  - scenario: sliding-load
    controllers: *loads
  - scenario: heavy-load-fast
    controllers: *loads
report:
  thesis_comparison: true          # the point-force mass is the thesis's: its complete scheme is the bar
  candidate_controller: complete-pio
  baseline_controller: pid
  load_counterparts:
    mass-on-top-body: mass-on-top
    offset-load-body: mass-on-top
    sliding-load: mass-on-top
    heavy-load-fast: look-around-fast
