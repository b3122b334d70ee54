# Step-test controller for the 'identity-lqr' tuning (thesis §7.1): full state, no observer, gravity
# compensated, desired pose as equilibrium.
name: tuning-identity-lqr
law: pdc
variant: identity-lqr
observer: none
estimator: none
compensate_gravity: true
compensate_fault: false
reference: pose
