# The thesis's scheme with the RUIO decoupling the literal eq. 5.10 direction R̄ = [B11, B22, 0, 0]ᵀ
# (B11 at the vertex mean). A tilt-only load is not along R̄ and leaks into the θ̇1 estimate
# (docs/fidelity.md); kept to show what the direction costs. Its integral state is eq. 4.10 as printed
# too (the per-sample sum, variant weighted-bryson-sample): the thesis's equations as printed,
# the controller the project ran before the tilt direction and the Σ e·Ts integral.
name: complete-literal
law: pdc
variant: weighted-bryson-sample
observer: ruio-literal
estimator: reference
compensate_gravity: true
compensate_fault: true
reference: trajectory
thesis_counterpart: complete    # thesis column compared with (like for like only in the pose reading)
