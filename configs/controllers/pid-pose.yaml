# 'pid' in the thesis's reading of the reference (docs/fidelity.md): position set-points only, the D term acts on −θ̇.
# The robot's stock joint position loop (thesis Table 7.3): a PD per joint in Dynamixel units,
# dtheta1 from the RUIO-TS, gravity compensated so that it tracks without fault.
name: pid-pose
law: pd
variant: null
observer: ruio
estimator: none
compensate_gravity: true
compensate_fault: false
reference: pose                    # position set-points only: the D term acts on −θ̂̇ (docs/fidelity.md)
pd:
  P: [1.0, 5.0]                    # register units, pan and tilt (Table 7.3)
  I: [0.0, 0.0]
  D: [32.0, 34.0]
  kp_per_unit: 0.125               # N·m/rad per unit: MX-64 convention Kp = P/8
  kd_per_unit: 0.004               # N·m·s/rad per unit: MX-64 convention Kd = 4·D/1000
thesis_counterpart: pid    # thesis column compared with (like for like only in the pose reading)
