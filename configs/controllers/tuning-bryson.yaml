# Step-test controller for the 'bryson' tuning (thesis §7.1): full state, no observer, gravity
# compensated, desired pose as equilibrium.
name: tuning-bryson
law: pdc
variant: bryson
observer: none
estimator: none
compensate_gravity: true
compensate_fault: false
reference: pose
