# Talos (PAL Robotics), reduced model; the first head joint is a pitch: the public URDF's head chain (source and licence in talos.urdf's header).
name: talos
urdf:
  path: talos.urdf
  joints: [head_1_joint, head_2_joint]
