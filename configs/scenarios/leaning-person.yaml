# A person leaning on the head (docs/simulation.md): a recorded-style force profile from a table,
# data/faults/leaning_person.csv (generated, seeded: scripts/make_leaning_profile.py).
name: leaning-person
description: Force and lean angle from a table (t, force, phi_deg), interpolated at the RK4 stage times.
duration: 60.0
reference:
  kind: sine
  sine:
    - {amplitude_deg: 75.0, omega: 0.1, chirp: 0.0}
    - {amplitude_deg: 45.0, omega: 0.2, chirp: -6.6e-3}
fault:
  magnitude:
    kind: table
    csv: leaning_person   # a shipped table by name (or a path relative to this file)
    after_end: zero                             # no force after the last sample
substeps: 6
controllers: [complete, complete-pio, no-integral, pid]
