# 'complete' in the thesis's reading of the reference (docs/fidelity.md): desired poses injected as equilibria.
# The thesis's scheme (docs/simulation.md): PDC + integral + Apkarian, RUIO-TS, reference-control estimator,
# active compensation of gravity and fault.
name: complete-pose
law: pdc
variant: weighted-bryson-printed      # eq. 4.6 as printed: the analytic centre of the LMIs (docs/fidelity.md)
observer: ruio-tilt                 # R = [0, B22, 0, 0]ᵀ: rejects every tilt load exactly (docs/fidelity.md)
estimator: reference
compensate_gravity: true
compensate_fault: true
reference: pose                    # the thesis's reading (§4.4): desired poses as equilibria, x − [0, 0, θ_des]
thesis_counterpart: complete    # thesis column compared with (like for like only in the pose reading)
