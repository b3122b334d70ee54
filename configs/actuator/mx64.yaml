# MX-64 model used by the controller: maps identified from the shipped samples
# (data/actuator/, generated from mx64_true.yaml) with
#   tiago-ftc actuator identify --data data/actuator/mx64_torque.csv --onset data/actuator/mx64_onset_tilt.csv
#   (and --onset data/actuator/mx64_onset_pan.csv --joint pan for coulomb_pan).
# Replace the maps with your own servo's fit (docs/actuator.md). Output-side values.
name: mx64
# K_τ*(i): current set-point in mA → torque in N·m, numpy.polyval order (degree 5).
torque_map: [2.8939449031622116e-19, 2.312338662738301e-17, 2.0473661512283382e-11,
             -3.2582313845346326e-10, 0.0003478727358056899, 0.0004174807070786322]
current_limit_mA: 4000.0        # mA, largest set-point (3 N·m with this map)
current_resolution_mA: 4.5      # mA, MX-64 current set-point quantum (thesis §8.1)
torque_limit: 3.0               # N·m (thesis ch. 8)
resistance: 12.4                # Ω, winding resistance R (thesis §8.1)
gear_ratio: 200.0               # (thesis §8.1)
rotor_inertia: 0.004            # kg·m², rotor reflected to the output (not identified: a datasheet-class value)
friction:
  static: 0.2                   # N·m, stiction (thesis §8.2)
  coulomb_pan: 0.12030630736239341    # N·m, identified (pan disposition, load 0)
  coulomb_tilt: [-0.015843528620428725, 0.11699346727042538, -0.21803417434325734,
                 0.14787200559213934, 0.03739088816879334, 0.08176020267621063]  # τ_C(load), polyval order
  coulomb_tilt_range: [0.0, 1.3]      # N·m, load range of the tilt fit
  stribeck_velocity: 0.05       # rad/s
  viscous: 0.0                  # N·m·s/rad, neglected (thesis)
  smoothing_velocity: 0.001     # rad/s, smoothing of sign(θ̇) in the model
