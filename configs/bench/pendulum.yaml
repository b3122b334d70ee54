# The single-joint test bench of thesis §8.4: one MX-64, a pendulum mass giving the head's
# gravity torque, the thesis's θ2 chirp as reference (tiago_ftc.config.actuator.BenchConfig).
mass: 0.5                  # kg, pendulum mass (the thesis's test load)
distance: null             # m; null = m2·L/mass, i.e. m·g·d equals the head's m2·g·L
duration: 60.0             # s
ts: 0.01                   # s, controller sample time
substeps: 20               # plant sub-steps per sample (stick–slip friction is stiff)
velocity_noise: 0.01       # rad/s, σ of the measured velocity (no RUIO for one joint)
position_noise: 0.0        # rad, σ of the measured angle
seed: 0
settle_time: 5.0           # s excluded from the tracking-band check
band_deg: 2.0              # ± tracking band, deg (thesis: ±2° chattering on hardware)
reference: {amplitude_deg: 45.0, omega: 0.2, chirp: -6.6e-3}   # θ_des = A sin(ω t + c t²)
