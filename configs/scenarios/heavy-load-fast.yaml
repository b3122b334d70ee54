# A heavy load on fast moves: look-around played 1.5× faster (pan up to 1.3 rad/s) with a
# 1.5 kg box (an 8 cm cube) welded 8 cm beside COG2 along the tilt axis from 5 s, in the MuJoCo
# plant. It multiplies the tilt inertia by about 2.7 and the pan's by up to 3: a fault observer
# that compensates the inertial torque it sees as a fault then feeds back acceleration
# (docs/synthesis.md, "Inertia allowance").
name: heavy-load-fast
description: look-around at 1.5× with a 1.5 kg box 8 cm beside COG2, welded from 5 s (MuJoCo plant).
duration: 27.0
reference:
  kind: table
  table:
    csv: look_around
  time_scale: 1.5
fault:
  payloads:
    - {shape: box, mass: 1.5, size: [0.08, 0.08, 0.08], pos: [0.098, 0.0, 0.08], t_on: 5.0}
plant: {engine: mujoco}
controllers: [complete, complete-pio, pid]
