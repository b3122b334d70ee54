# The thesis's scheme (SPEC §8): PDC + integral + Apkarian, RUIO-TS, reference-control estimator,
# active compensation of gravity and fault.
name: complete
law: pdc
variant: weighted-bryson
observer: ruio
estimator: reference
compensate_gravity: true
compensate_fault: true
reference: trajectory              # x − [dtheta_des, theta_des] (velocity feed-forward), SPEC §5.1
