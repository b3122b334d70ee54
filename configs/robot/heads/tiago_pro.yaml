# TIAGo Pro (PAL Robotics), whole robot: the public URDF's head chain (source and licence in tiago_pro.urdf's header).
name: tiago_pro
urdf:
  path: tiago_pro.urdf
  joints: [head_1_joint, head_2_joint]
