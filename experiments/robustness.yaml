# Robustness campaign: the mass-on-top family with heavier and lighter masses, other onsets and
# directions of the force, and sensor noise. 1,000 draws × 3 controllers.
name: robustness
description: Mass, onset, orientation and noise varied around Scenario I.
scenario: mass-on-top                 # base scenario (name or path)
controllers: [complete, complete-pio, pid]
robot: ../configs/robot/tiago_head.yaml
synthesis: ../configs/synthesis/thesis.yaml
runs: 1000                            # random draws
seed: 20261212                        # root SeedSequence; run i uses child i
shard_size: 50                        # runs per shard file (resume granularity)
duration: null                        # s; null = the scenario's 60 s
failure_mse_deg2: 10.0                # a run fails when either joint's MSE exceeds this (or it diverges)
dimensions:
  fault.mass: {dist: uniform, low: 0.0, high: 3.0}          # kg
  fault.t_on: {dist: uniform, low: 5.0, high: 25.0}         # s (the fault lasts 40 s as in Scenario I)
  fault.phi_deg: {dist: uniform, low: -60.0, high: 60.0}    # deg about the base x-axis
  noise.position: {dist: uniform, low: 0.0, high: 1.0e-3}   # rad, σ on both angle channels
  noise.dtheta2: {dist: uniform, low: 0.0, high: 1.0e-2}    # rad/s, σ on the tilt velocity
heatmap: [fault.mass, fault.phi_deg]
worst: 3
