# A Dynamixel pan–tilt head with the camera's COM off the axes (dynamixel_pantilt.urdf).
name: dynamixel_pantilt
urdf:
  path: dynamixel_pantilt.urdf
  joints: [pan_joint, tilt_joint]
