# Ablation (docs/simulation.md): Scenario I with one effect of the hardware chain, register.
name: mass-on-top-hw-register
description: Mass on top with only the register effect of the hardware chain.
duration: 60.0
reference:
  kind: sine
  sine:
    - {amplitude_deg: 75.0, omega: 0.1, chirp: 0.0}
    - {amplitude_deg: 45.0, omega: 0.2, chirp: -6.6e-3}
fault:
  magnitude: {kind: trapezoid, mass: 0.5, t_on: 10.0, t_off: 50.0, rise: 1.0, fall: 1.0}
hardware:
  velocity: register               # only the velocity register (0.229 rpm units)
substeps: 6
controllers: [complete-pio]
