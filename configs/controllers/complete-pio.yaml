# The project's scheme: as 'complete' with the TS PI observer estimating dtheta1 and both
# joint fault torques (docs/synthesis.md).
name: complete-pio
law: pdc
variant: weighted-bryson
observer: pio
estimator: pio
compensate_gravity: true
compensate_fault: true
reference: trajectory
