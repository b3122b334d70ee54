# PR2 (Willow Garage), whole robot: the public URDF's head chain (source and licence in pr2.urdf's header).
name: pr2
urdf:
  path: pr2.urdf
  joints: [head_pan_joint, head_tilt_joint]
