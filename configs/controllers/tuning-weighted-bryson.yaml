# Step-test controller for the 'weighted-bryson' tuning (thesis §7.1): full state, no observer, gravity
# compensated, desired pose as equilibrium.
name: tuning-weighted-bryson
law: pdc
variant: weighted-bryson
observer: none
estimator: none
compensate_gravity: true
compensate_fault: false
reference: pose
