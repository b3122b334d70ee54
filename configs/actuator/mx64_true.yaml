# The documented "true" MX-64 used to generate the shipped sample CSVs (data/actuator/) — the
# thesis's measurements are not available. Output-side values; current in mA, torque in N·m.
name: mx64-true
# K_τ*(i) = 3.5e-4 i + 2e-11 i³ + 3.125e-19 i⁵: soft below ~1.5 A (not linear at low torque,
# as the thesis's Fig 8.4 shows), 3.0 N·m at the 4,000 mA limit. numpy.polyval order.
torque_map: [3.125e-19, 0.0, 2.0e-11, 0.0, 3.5e-4, 0.0]
current_limit_mA: 4000.0
current_resolution_mA: 4.5      # mA, MX-64 current set-point quantum (thesis §8.1)
torque_limit: 3.0               # N·m
resistance: 12.4                # Ω (thesis §8.1)
gear_ratio: 200.0
rotor_inertia: 0.004            # kg·m², rotor reflected through the 200:1 gear
friction:
  static: 0.2                   # N·m, stiction (thesis §8.2)
  coulomb_pan: 0.12             # N·m, constant in the pan disposition
  coulomb_tilt: [-0.01, 0.08, 0.08]   # τ_C(load) = 0.08 + 0.08 load − 0.01 load², N·m, on [0, 1.3] N·m
  coulomb_tilt_range: [0.0, 1.3]
  stribeck_velocity: 0.05       # rad/s
  viscous: 0.0                  # N·m·s/rad, neglected (thesis)
  smoothing_velocity: 0.001     # rad/s
