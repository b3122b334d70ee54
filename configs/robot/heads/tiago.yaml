# TIAGo (PAL Robotics), whole robot: the public URDF's head chain (source and licence in tiago.urdf's header).
name: tiago
urdf:
  path: tiago.urdf
  joints: [head_1_joint, head_2_joint]
