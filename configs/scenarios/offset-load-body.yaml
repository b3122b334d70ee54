# A heavier load off-centre: 0.8 kg (a 6 cm cube) 4 cm beside COG2 along the tilt axis, welded
# from 10 s to 50 s, in the MuJoCo plant. It adds pan inertia as well as tilt torque: the pan
# torque it exerts is then mostly inertial (docs/simulation.md, "MuJoCo plant").
name: offset-load-body
description: 0.8 kg box 4 cm off-centre along the tilt axis, welded from 10 s to 50 s (MuJoCo plant).
duration: 60.0
reference:
  kind: sine
  sine:
    - {amplitude_deg: 75.0, omega: 0.1, chirp: 0.0}
    - {amplitude_deg: 45.0, omega: 0.2, chirp: -6.6e-3}
fault:
  payloads:
    - {shape: box, mass: 0.8, size: [0.06, 0.06, 0.06], pos: [0.098, 0.0, 0.04], t_on: 10.0, t_off: 50.0}
plant: {engine: mujoco}
controllers: [complete, complete-pio, pid]
