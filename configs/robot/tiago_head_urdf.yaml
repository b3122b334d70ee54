# The public TIAGo head (PAL Robotics tiago_description, Apache-2.0) read from its URDF
# (docs/robots.md): off-axis tilt COM, products of inertia, the front camera lumped into the tilt body.
# Limits and torque limits come from the URDF (efforts 5.197 / 2.77 N·m); override them here.
name: tiago_head_urdf
urdf:
  path: tiago_head_urdf.urdf       # relative to this file
  joints: [head_1_joint, head_2_joint]   # pan, tilt
servo: mx64_true                   # the TIAGo head's Dynamixel MX-64s (thesis ch. 8; docs/actuator.md)
