# NAO V5 (Aldebaran): the public URDF's head chain (source and licence in nao.urdf's header).
name: nao
urdf:
  path: nao.urdf
  joints: [HeadYaw, HeadPitch]
