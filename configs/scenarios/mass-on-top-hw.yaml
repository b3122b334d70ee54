# Scenario I through the whole hardware chain (docs/simulation.md): MX-64 encoders (4096 counts
# per revolution), the Present Velocity register (0.229 rpm units) for the measured tilt
# velocity, and one sample between measurement and applied torque. And the MX-64 itself: the
# law's torque becomes a quantised Goal Current through the identified model, and the plant feels
# the true servo's torque map, back-EMF and friction (pan and tilt dispositions).
name: mass-on-top-hw
description: Mass on top, measured through MX-64 encoders and velocity register, 1-sample latency.
duration: 60.0
reference:
  kind: sine
  sine:
    - {amplitude_deg: 75.0, omega: 0.1, chirp: 0.0}
    - {amplitude_deg: 45.0, omega: 0.2, chirp: -6.6e-3}
fault:
  magnitude: {kind: trapezoid, mass: 0.5, t_on: 10.0, t_off: 50.0, rise: 1.0, fall: 1.0}
hardware:
  encoder_counts_per_rev: 4096     # MX-64: 0.088° per count
  velocity: register               # Present Velocity, 0.229 rpm per unit (0.0240 rad/s)
  velocity_unit_rpm: 0.229
  latency_samples: 1               # one 10 ms sample between measurement and torque
  actuator: mx64_true     # a shipped actuator by name: the servo in the plant (documented stand-in, docs/actuator.md)
  identified: mx64        # the model the controller believes (fitted by 'actuator identify')
  compensate_actuator: true        # inverse torque map (thesis §8.3) ...
  friction_feedforward: true       # ... with back-EMF and friction at the estimated velocities
  friction_smoothing_velocity: 0.02   # rad/s, sign smoothing of the plant's friction (stiffness)
substeps: 14                       # the servo's friction is stiff (see docs/simulation.md)
controllers: [complete, complete-pio, complete-literal, pid]
