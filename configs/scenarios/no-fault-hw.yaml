# 'no-fault' through the sensor side of the hardware chain (SPEC §17): MX-64 encoders, the
# velocity register and one sample of latency (docs/simulation.md).
name: no-fault-hw
description: Tracking of the thesis trajectories, F = 0.
duration: 60.0                     # s; the thesis does not state it (SPEC §9)
reference:
  kind: sine
  sine:
    - {amplitude_deg: 75.0, omega: 0.1, chirp: 0.0}        # theta1_des = 75° sin(0.1 t)
    - {amplitude_deg: 45.0, omega: 0.2, chirp: -6.6e-3}    # theta2_des = 45° sin(0.2 t − 6.6e-3 t²)
fault:
  magnitude: {kind: none}
noise: {sigma: [0.0, 0.0, 0.0]}    # rad/s, rad, rad on [dtheta2, theta1, theta2]
hardware:
  encoder_counts_per_rev: 4096     # MX-64: 0.088° per count
  velocity: register               # Present Velocity, 0.229 rpm per unit
  latency_samples: 1               # one 10 ms sample between measurement and torque
substeps: 6                        # RK4 sub-steps per 10 ms sample (one-step error < 1e-9 rad)
