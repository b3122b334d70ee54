# Thesis §7.3 reference trajectories without any external force.
name: no-fault
description: Tracking of the thesis trajectories, F = 0.
duration: 60.0                     # s; the thesis does not state it (docs/simulation.md)
reference:
  kind: sine
  sine:
    - {amplitude_deg: 75.0, omega: 0.1, chirp: 0.0}        # theta1_des = 75° sin(0.1 t)
    - {amplitude_deg: 45.0, omega: 0.2, chirp: -6.6e-3}    # theta2_des = 45° sin(0.2 t − 6.6e-3 t²)
fault:
  magnitude: {kind: none}
noise: {sigma: [0.0, 0.0, 0.0]}    # rad/s, rad, rad on [dtheta2, theta1, theta2]
substeps: 6                        # RK4 sub-steps per 10 ms sample (one-step error < 1e-9 rad)
