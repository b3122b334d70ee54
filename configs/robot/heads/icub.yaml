# iCub (IIT); neck_roll locked at zero, the first joint is a pitch: the public URDF's head chain (source and licence in icub.urdf's header).
name: icub
urdf:
  path: icub.urdf
  joints: [neck_pitch, neck_yaw]
