# The thesis's synthesis (every value not given here is the default, which is the thesis's: Table
# 7.1 weights, the strip 0.9 < Re z < 0.993, Ts = 10 ms) with Σ e·Ts integral states as in
# configs/synthesis/thesis.yaml, plus a weighted-Bryson design that bounds its own step response
# (docs/synthesis.md, "Operating limits over an invariant ellipsoid").
integral: time
variants:
  weighted-bryson: {tuning: weighted-bryson}
  weighted-bryson-bounded:
    tuning: weighted-bryson
    envelope:
      step_deg: [75.0, 52.5]   # deg, the step test's position errors (configs/scenarios/step.yaml)
      input_Nm: 0.4            # N·m, |u_f| over the invariant ellipsoid that contains that step
