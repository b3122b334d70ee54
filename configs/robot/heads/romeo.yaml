# Romeo (Aldebaran); HeadPitch and HeadRoll locked at zero: the public URDF's head chain (source and licence in romeo.urdf's header).
name: romeo
urdf:
  path: romeo.urdf
  joints: [NeckYaw, NeckPitch]
