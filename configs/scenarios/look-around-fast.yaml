# look-around played 1.5× faster (reference.time_scale): the same targets, shorter moves and
# dwells (pan up to 1.3 rad/s), the mass on the head from 12 s to 30 s as before.
name: look-around-fast
description: The planner trajectory of look-around at 1.5× its speed; 0.5 kg on top from 12 s to 30 s.
duration: 27.0
reference:
  kind: table
  table:
    csv: look_around   # a shipped table by name (or a path relative to this file)
  time_scale: 1.5
fault:
  magnitude: {kind: trapezoid, mass: 0.5, t_on: 12.0, t_off: 30.0, rise: 1.0, fall: 1.0}
