# Ablation (docs/simulation.md): Scenario I with one effect of the hardware chain: the servo alone, compensated through the identified model (thesis §8.3).
name: mass-on-top-hw-servo
description: Mass on top with the servo alone, compensated through the identified model (thesis §8.3).
duration: 60.0
reference:
  kind: sine
  sine:
    - {amplitude_deg: 75.0, omega: 0.1, chirp: 0.0}
    - {amplitude_deg: 45.0, omega: 0.2, chirp: -6.6e-3}
fault:
  magnitude: {kind: trapezoid, mass: 0.5, t_on: 10.0, t_off: 50.0, rise: 1.0, fall: 1.0}
hardware:
  actuator: mx64_true     # a shipped actuator by name: the servo in the plant (documented stand-in, docs/actuator.md)
  identified: mx64        # the model the controller believes (fitted by 'actuator identify')
  compensate_actuator: true        # inverse torque map ...
  friction_feedforward: true       # ... with back-EMF and friction at the estimated velocities
  friction_smoothing_velocity: 0.02   # rad/s, sign smoothing of the plant's friction (stiffness)
substeps: 14                       # the servo's friction is stiff (see docs/simulation.md)
controllers: [complete-pio, complete]
