# 'complete-literal' in the thesis's reading of the reference (docs/fidelity.md): desired poses injected as equilibria.
# The thesis's scheme with the RUIO decoupling the literal eq. 5.10 direction R̄ = [B11, B22, 0, 0]ᵀ
# (B11 at the vertex mean). A tilt-only load is not along R̄ and leaks into the θ̇1 estimate
# (docs/fidelity.md); kept to show what the direction costs.
name: complete-literal-pose
law: pdc
variant: weighted-bryson-printed      # eq. 4.6 as printed: the analytic centre of the LMIs (docs/fidelity.md)
observer: ruio-literal
estimator: reference
compensate_gravity: true
compensate_fault: true
reference: pose                    # the thesis's reading (§4.4): desired poses as equilibria, x − [0, 0, θ_des]
thesis_counterpart: complete    # thesis column compared with (like for like only in the pose reading)
