# 'complete-pio' with a first-order low-pass (τ = 0.05 s) on the fault estimate, against the quantisation and
# velocity-register noise of the hardware chain (docs/simulation.md).
name: complete-pio-lowpass
law: pdc
variant: weighted-bryson
observer: pio
estimator: pio
compensate_gravity: true
compensate_fault: true
reference: trajectory
estimator_lowpass_s: 0.05          # s, time constant of the low-pass on f̂
