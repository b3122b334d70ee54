# A gaze planner's output (a recorded reference): the head looks at seven targets, moving to each
# along a minimum-jerk profile and dwelling there, while a 0.5 kg mass is put on it from 12 s to
# 30 s. data/references/look_around.csv (generated: scripts/make_look_around.py).
name: look-around
description: Planner trajectory (t, positions, velocities) from a table; 0.5 kg on top from 12 s to 30 s.
duration: 40.0
reference:
  kind: table
  table:
    csv: look_around   # a shipped table by name (or a path relative to this file); Hermite through its velocities
fault:
  magnitude: {kind: trapezoid, mass: 0.5, t_on: 12.0, t_off: 30.0, rise: 1.0, fall: 1.0}
controllers: [complete, complete-pio, no-integral, pid]
