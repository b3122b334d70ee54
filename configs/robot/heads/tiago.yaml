# TIAGo (PAL Robotics), whole robot: the public URDF's head chain (source and licence in tiago.urdf's header).
name: tiago
urdf:
  path: tiago.urdf
  joints: [head_1_joint, head_2_joint]
servo: mx64_true                   # the TIAGo head's Dynamixel MX-64s (thesis ch. 8; docs/actuator.md)
