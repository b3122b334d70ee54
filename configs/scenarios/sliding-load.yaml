# A load that rests on the head instead of being fixed to it: the mass-on-top-body box set on a
# support plate on top of the head (its own z along the tilt link's x, up at theta2 = 0), put on at
# 30 s as the tilt reference crosses zero, held by contact and friction only (mu = 0.6). When the
# tilt passes atan(0.6) = 31 deg the box slides, and on the way to the reference's -44 deg it falls
# off; `simulate` says when (docs/simulation.md, "MuJoCo plant").
name: sliding-load
description: 0.5 kg box resting on the head (mu = 0.6) from 30 s; it slides off past atan(mu) of tilt (MuJoCo plant).
duration: 60.0
reference:
  kind: sine
  sine:
    - {amplitude_deg: 75.0, omega: 0.1, chirp: 0.0}
    - {amplitude_deg: 45.0, omega: 0.2, chirp: -6.6e-3}
fault:
  payloads:
    - {shape: box, mass: 0.5, size: [0.05, 0.05, 0.05], pos: [0.098, 0.0, 0.0], rpy_deg: [0.0, 90.0, 0.0],
       t_on: 30.0, attach: rest, friction: 0.6}
plant: {engine: mujoco}
controllers: [complete, complete-pio, pid]
