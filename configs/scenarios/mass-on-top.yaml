# Scenario I (thesis §7.3): a mass placed on top of the head.
name: mass-on-top
description: 0.5 kg on COG2 from 10 s to 50 s, raised-cosine edges of 1 s.
duration: 60.0                     # s (docs/simulation.md)
reference:
  kind: sine
  sine:
    - {amplitude_deg: 75.0, omega: 0.1, chirp: 0.0}
    - {amplitude_deg: 45.0, omega: 0.2, chirp: -6.6e-3}
fault:
  magnitude:
    kind: trapezoid
    mass: 0.5                      # kg; the thesis gives no value, 0.5 kg is its bench load
    t_on: 10.0                     # s
    rise: 1.0                      # s, raised cosine
    t_off: 50.0                    # s, start of the fall
    fall: 1.0                      # s
  orientation: {phi_deg: 0.0}      # straight down: loads the tilt joint only
noise: {sigma: [0.0, 0.0, 0.0]}
substeps: 6
