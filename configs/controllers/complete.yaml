# The thesis's scheme (docs/simulation.md): PDC + integral + Apkarian, RUIO-TS, reference-control estimator,
# active compensation of gravity and fault.
name: complete
law: pdc
variant: weighted-bryson
observer: ruio-tilt                 # R = [0, B22, 0, 0]ᵀ: rejects every tilt load exactly (docs/fidelity.md)
estimator: reference
compensate_gravity: true
compensate_fault: true
reference: trajectory              # x − [dtheta_des, theta_des] (velocity feed-forward), docs/synthesis.md
thesis_counterpart: complete    # thesis column compared with (like for like only in the pose reading)
