# Step-test controller for the 'stable' tuning (thesis §7.1): full state, no observer, gravity
# compensated, desired pose as equilibrium.
name: tuning-stable
law: pdc
variant: stable
observer: none
estimator: none
compensate_gravity: true
compensate_fault: false
reference: pose
