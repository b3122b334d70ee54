# 'no-integral' in the thesis's reading of the reference (docs/fidelity.md): desired poses injected as equilibria.
# The thesis's scheme without integral states (6-state weighted-Bryson PDC).
name: no-integral-pose
law: pdc
variant: no-integral-printed      # eq. 4.6 as printed: the analytic centre of the LMIs (docs/fidelity.md)
observer: ruio-tilt                 # R = [0, B22, 0, 0]ᵀ: rejects every tilt load exactly (docs/fidelity.md)
estimator: reference
compensate_gravity: true
compensate_fault: true
reference: pose                    # the thesis's reading (§4.4): desired poses as equilibria, x − [0, 0, θ_des]
thesis_counterpart: no-integral    # thesis column compared with (like for like only in the pose reading)
