# The thesis's scheme without integral states (6-state weighted-Bryson PDC).
name: no-integral
law: pdc
variant: no-integral
observer: ruio-tilt                 # R = [0, B22, 0, 0]ᵀ: rejects every tilt load exactly (docs/fidelity.md)
estimator: reference
compensate_gravity: true
compensate_fault: true
reference: trajectory
thesis_counterpart: no-integral    # thesis column compared with (like for like only in the pose reading)
