# A hand pushing the head sideways: a mocap body on a 500 N/m spring pressing on COG2 along the
# base's y axis with a nominal 3 N (1 s rise, 20-30 s, 1 s fall), while the head tracks the
# thesis's reference. The hand stands where COG2 was when the push began and moves 3 N / 500 N/m
# = 6 mm along y: a head that gives way is pushed less, and it never pulls
# (docs/simulation.md, "MuJoCo plant").
name: pushing-hand
description: a hand on a 500 N/m spring pushes COG2 sideways with a nominal 3 N from 20 s to 30 s (MuJoCo plant).
duration: 60.0
reference:
  kind: sine
  sine:
    - {amplitude_deg: 75.0, omega: 0.1, chirp: 0.0}
    - {amplitude_deg: 45.0, omega: 0.2, chirp: -6.6e-3}
fault:
  pushes:
    - force: {kind: trapezoid, magnitude: 3.0, t_on: 20.0, t_off: 30.0, rise: 1.0, fall: 1.0}
      direction: [0.0, 1.0, 0.0]
      stiffness: 500.0
      damping: 5.0
plant: {engine: mujoco}
controllers: [complete, complete-pio, pid]
