# 'time-varying-force' through the whole hardware chain (docs/simulation.md): MX-64 encoders, the
# velocity register, one sample of latency and the servo itself (docs/simulation.md).
name: time-varying-force-hw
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
