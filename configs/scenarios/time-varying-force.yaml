# Scenario II (thesis §7.3): a force of varying magnitude and orientation from 20 s on.
name: time-varying-force
description: "|F| = 0.05 (t-20) + 3 sin(t-20)/(t-20) N for t >= 20 s, phi = 45° sin(0.17 t)."
duration: 60.0
reference:
  kind: sine
  sine:
    - {amplitude_deg: 75.0, omega: 0.1, chirp: 0.0}
    - {amplitude_deg: 45.0, omega: 0.2, chirp: -6.6e-3}
fault:
  magnitude:
    kind: scenario2
    t_on: 20.0                     # s; 3 N at t_on by continuity of sin(x)/x
    slope: 0.05                    # N/s
    amplitude: 3.0                 # N
  orientation: {phi_deg: 0.0, amplitude_deg: 45.0, omega: 0.17}   # about the base x-axis
noise: {sigma: [0.0, 0.0, 0.0]}
substeps: 6
