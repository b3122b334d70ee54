# Step-test controller for the 'weighted-bryson-bounded' tuning (configs/synthesis/step-limits.yaml):
# the weighted-Bryson LQR with |u_f| bounded over an invariant ellipsoid that contains the step.
# Full state, no observer, gravity compensated, desired pose as equilibrium (as the thesis's tunings).
name: tuning-weighted-bryson-bounded
law: pdc
variant: weighted-bryson-bounded
observer: none
estimator: none
compensate_gravity: true
compensate_fault: false
reference: pose
