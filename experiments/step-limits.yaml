# A tuning that respects the operating limits in its own step test (thesis §7.1, Table 7.2):
# weighted Bryson as the thesis designs it, beside the same cost with its filter input bounded by
# the synthesis over an invariant ellipsoid that contains the step (docs/synthesis.md).
name: step-limits
title: "tiago-ftc: the step test with the operating limits in the synthesis"
synthesis: ../configs/synthesis/step-limits.yaml
runs:
  - scenario: step
    controllers: [tuning-weighted-bryson, tuning-weighted-bryson-bounded]
report:
  thesis_comparison: true          # Table 7.2 beside the unbounded tuning
  figures:
    - {kind: step_maxima, stem: fig_step_maxima,
       caption: "Step-test maxima of both designs beside the thesis's Table 7.2 (diamonds: weighted Bryson only)."}
    - {kind: step_responses, stem: fig_step_responses, scenario: step,
       controllers: [tuning-weighted-bryson, tuning-weighted-bryson-bounded],
       caption: "Step responses with the position and velocity limits dotted."}
