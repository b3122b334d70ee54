# Scenario I with the load as a body: a 0.5 kg box (5 cm cube) welded on the head at COG2 from
# 10 s to 50 s, in the MuJoCo plant (docs/simulation.md, "MuJoCo plant"). Its weight is the
# point-force mass-on-top's; its inertia and the impact of putting it on are what it adds.
name: mass-on-top-body
description: 0.5 kg box welded on the head at COG2 from 10 s to 50 s (MuJoCo plant).
duration: 60.0
reference:
  kind: sine
  sine:
    - {amplitude_deg: 75.0, omega: 0.1, chirp: 0.0}
    - {amplitude_deg: 45.0, omega: 0.2, chirp: -6.6e-3}
fault:
  payloads:
    - {shape: box, mass: 0.5, size: [0.05, 0.05, 0.05], pos: [0.098, 0.0, 0.0], t_on: 10.0, t_off: 50.0}
plant: {engine: mujoco}
controllers: [complete, complete-pio, pid]
