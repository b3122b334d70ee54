# Step tests of the PDC tunings (thesis §7.1, Table 7.2): half-lower to half-upper limit.
name: step
description: Steps from half the lower to half the upper limit, no fault, full state.
duration: 10.0                     # s; long enough for every tuning to settle
reference:
  kind: step
  step:
    - {from_deg: -37.5, to_deg: 37.5}   # theta1: limits ±75°
    - {from_deg: -30.0, to_deg: 22.5}   # theta2: limits −60°, 45°
fault:
  magnitude: {kind: none}
substeps: 6
controllers: [tuning-stable, tuning-identity-lqr, tuning-bryson, tuning-weighted-bryson]
