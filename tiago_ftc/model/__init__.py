"""Rigid-body model of the head: CasADi Newton–Euler over a modified-DH chain."""

from tiago_ftc.model.chain import Chain, dh_transform
from tiago_ftc.model.dynamics import DynamicsFunctions, HeadDynamics, derive_dynamics, force_vector

__all__ = [
    "Chain",
    "DynamicsFunctions",
    "HeadDynamics",
    "derive_dynamics",
    "dh_transform",
    "force_vector",
]
