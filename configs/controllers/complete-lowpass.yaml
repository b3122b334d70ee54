# 'complete' with a first-order low-pass (τ = 0.1 s) on the fault estimate, against the quantisation and
# velocity-register noise of the hardware chain (docs/simulation.md).
name: complete-lowpass
law: pdc
variant: weighted-bryson
observer: ruio-tilt                 # R = [0, B22, 0, 0]ᵀ: rejects every tilt load exactly (docs/fidelity.md)
estimator: reference
compensate_gravity: true
compensate_fault: true
reference: trajectory              # x − [dtheta_des, theta_des] (velocity feed-forward), docs/synthesis.md
thesis_counterpart: complete    # thesis column compared with (like for like only in the pose reading)
estimator_lowpass_s: 0.1          # s, time constant of the low-pass on f̂
