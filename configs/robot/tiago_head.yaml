# TIAGo head: 2R pan–tilt unit (thesis §3.1, Tables 3.2 and 3.3; docs/model.md).
# Modified DH (Craig): T_{i-1,i} = RotX(alpha) TransX(a) RotZ(theta_i + offset) TransZ(d).
name: tiago_head
gravity: [0.0, 0.0, -9.8]        # m/s², base frame; the thesis uses g = 9.8
torque_limit: 3.0                # N·m, Dynamixel MX-64 stall range used in thesis ch. 8
servo: mx64_true                 # its joints are Dynamixel MX-64s (thesis ch. 8; docs/actuator.md)
joint_stops: null                # the thesis simulates no stops (its PID reaches 89° on the 45° tilt, Table 7.5)
joints:
  - name: pan                    # joint 1: rotates about the vertical base axis z0
    dh: {alpha_deg: 0.0, a: 0.0, d: 0.0, theta_offset_deg: 0.0}
    link:
      name: link1
      mass: 0.622                # kg, Table 3.2
      com: [0.0, 0.0, 0.0]       # m, on the pan axis (offsets along it do not change the dynamics)
      inertia: {ixx: 0.001192, iyy: 0.001402, izz: 0.000889}   # kg·m² about COG1, Table 3.2
    limits:
      position_deg: [-75.0, 75.0]  # deg, Table 3.3 (minus sign restored)
      velocity: 3.0                # rad/s, Table 3.3
  - name: tilt                   # joint 2: horizontal axis; R12 = [[-s2,-c2,0],[0,0,-1],[c2,-s2,0]]
    dh: {alpha_deg: 90.0, a: 0.0, d: 0.0, theta_offset_deg: 90.0}
    link:
      name: link2
      mass: 0.661                # kg, Table 3.2
      com: [0.098, 0.0, 0.0]     # m, P_C2 = (L, 0, 0): L above the tilt axis at theta2 = 0
      inertia: {ixx: 0.004620, iyy: 0.004861, izz: 0.003132}   # kg·m² about COG2, Table 3.2
    limits:
      position_deg: [-60.0, 45.0]  # deg, Table 3.3 (minus sign restored)
      velocity: 3.0                # rad/s, Table 3.3
fault_point: {link: -1, point: com}  # the external force acts at COG2 (docs/model.md)
fault_axis: x                    # phi leans the force about the base x-axis: F = |F|(0, sin phi, -cos phi)
