# The thesis's scheme without integral states (6-state weighted-Bryson PDC).
name: no-integral
law: pdc
variant: no-integral
observer: ruio
estimator: reference
compensate_gravity: true
compensate_fault: true
reference: trajectory
