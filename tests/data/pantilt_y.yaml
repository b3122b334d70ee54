# The test head: three movable joints in the URDF, so the head joints are named here.
name: pantilt_y
urdf:
  path: pantilt_y.urdf
  joints: [pan_joint, tilt_joint]
