# 'no-fault' through the whole hardware chain (docs/simulation.md): MX-64 encoders, the
# velocity register, one sample of latency and the servo itself (docs/simulation.md).
name: no-fault-hw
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
hardware:
  encoder_counts_per_rev: 4096     # MX-64: 0.088° per count
  velocity: register               # Present Velocity, 0.229 rpm per unit
  latency_samples: 1               # one 10 ms sample between measurement and torque
  actuator: mx64_true     # a shipped actuator by name: the servo in the plant (documented stand-in, docs/actuator.md)
  identified: mx64        # the model the controller believes (fitted by 'actuator identify')
  compensate_actuator: true        # inverse torque map (thesis §8.3) ...
  friction_feedforward: true       # ... with back-EMF and friction at the estimated velocities
  friction_smoothing_velocity: 0.02   # rad/s, sign smoothing of the plant's friction (stiffness)
substeps: 14                       # the servo's friction is stiff (see docs/simulation.md)
