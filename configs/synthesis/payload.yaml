# The thesis's synthesis with an inertia allowance for the loads the head carries
# (docs/synthesis.md, "Inertia allowance"): the TS model, the designs and the observers are
# built on the head with 0.75 kg more at COG2 (its inertia, not its weight: the controller
# compensates the robot's own gravity and a load's weight stays the fault it estimates). The
# PI observer's disk is searched (region: auto), as the fixed thesis disk is certified
# infeasible on the heavier model.
ts: 0.01                 # s, sample time (thesis §7: Ts = 10 ms)
premises: exact          # exact: zeta1 = 1/M11, zeta2 = C21*dtheta1 (docs/model.md); thesis: z1 = M11
integral: time           # x_I⁺ = x_I + Ts·(θ − θ_des): Σ e·Ts, the scale of Table 7.2 (docs/fidelity.md); sample = eq. 4.10 as printed
psi: null                # 1/s, Apkarian filter gain; null = 1/ts (one-sample delay; thesis: psi <= 1/Ts)
weights:                 # Bryson-style weights, thesis Table 7.1; Q_ii = rho_i / e_i**exponent
  e_integral_deg: [150.0, 105.0]   # deg (deg·s with integral: time; converted to rad), x_I: each joint's full range
  e_velocity: [3.0, 3.0]           # rad/s
  e_position_deg: [75.0, 60.0]     # deg (converted to rad)
  e_torque: [1.0, 1.0]             # N·m, Apkarian filter states tau
  e_input: [1.0, 1.0]              # N·m, filter input u_f
  rho_integral: 1.0e-6
  rho_velocity: 0.999
  rho_position: 0.01
  rho_torque: 0.05
  rho_input: 0.05
  exponent: 2.0          # the thesis prints rho/e (exponent 1); our default is 2
region:                  # D-stability strip beta < Re(z) < alpha (thesis §4.3, §7.1)
  alpha: 0.993
  beta: 0.9
solver:
  name: CLARABEL         # CLARABEL (default) or SCS
  eps: 1.0e-6            # strict LMIs imposed as >= eps*I; verified with margin >= eps/2
  cost_scale: dare       # LQR cost normalised by vertex 1's DARE (the other heads' default: region-dare)
  options: {}            # passed to the solver, e.g. {max_iter: 200}; Clarabel runs single-threaded unless max_threads is set
variants:                # PDC tunings (thesis Tables 7.1, 7.2)
  stable: {tuning: stable}
  identity-lqr: {tuning: identity}
  bryson: {tuning: bryson}
  weighted-bryson: {tuning: weighted-bryson}
  no-integral: {tuning: weighted-bryson, integral: false}
  # The thesis's own reading of eq. 4.6 (its pose-reading controllers): the printed bound
  # [[γI, 0], [0, Y]] > 0 ("assuming zero initial state") leaves γ free, so the LQR problem is
  # one of feasibility and the design is the analytic centre of its LMIs (docs/fidelity.md).
  weighted-bryson-printed: {tuning: weighted-bryson, objective: centre}
  no-integral-printed: {tuning: weighted-bryson, integral: false, objective: centre}
  # eq. 4.10 as printed (x_I⁺ = x_I + θ − θ_des, per sample): the literal controller's tuning,
  # complete-literal = eqs. 4.10 and 5.10 as printed (docs/fidelity.md)
  weighted-bryson-sample: {tuning: weighted-bryson, integral_convention: sample}
ruio:
  region: {sigma: 0.2391, r: 0.2391}   # disk D(sigma, r), thesis eq. 7.4
  fault_direction: tilt                # observer "ruio": tilt R = [0, B22, 0, 0]ᵀ (default), literal (eq. 5.10 at nominal B11) or rule-dependent (least squares); all three are synthesised
  nominal: mean                        # B(1,1) of R̄: mean of the vertices
pio:
  region: auto                         # the tightest disk that verifies (the thesis disk is infeasible here)
inertia_allowance:       # a point mass on the fault link (the robot's fault point, COG2)
  mass: 0.75             # kg
