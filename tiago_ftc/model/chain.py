"""Numeric description of a serial revolute chain, built from a :class:`RobotConfig`."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tiago_ftc.config.models import RobotConfig

__all__ = ["Chain", "dh_transform"]


def dh_transform(alpha: float, a: float, d: float, theta: float) -> np.ndarray:
    """Modified-DH homogeneous transform ``RotX(alpha) TransX(a) RotZ(theta) TransZ(d)``.

    Parameters
    ----------
    alpha, theta : float
        Angles, rad.
    a, d : float
        Lengths, m.

    Returns
    -------
    T : (4, 4) ndarray
    """
    ca, sa, ct, st = np.cos(alpha), np.sin(alpha), np.cos(theta), np.sin(theta)
    return np.array(
        [
            [ct, -st, 0.0, a],
            [st * ca, ct * ca, -sa, -sa * d],
            [st * sa, ct * sa, ca, ca * d],
            [0.0, 0.0, 0.0, 1.0],
        ]
    )


@dataclass(frozen=True)
class Chain:
    """Plain-array form of the robot: everything the symbolic derivation needs.

    Attributes
    ----------
    alpha, a, d, offset : (n,) ndarray
        Modified-DH rows (rad, m, m, rad).
    mass : (n,) ndarray
        Link masses, kg.
    com : (n, 3) ndarray
        Centres of gravity in the link frames, m.
    inertia : (n, 3, 3) ndarray
        Inertia tensors about the COG in the link frames, kg·m².
    gravity : (3,) ndarray
        Gravity in the base frame, m/s².
    q_min, q_max, qd_max : (n,) ndarray
        Operating box, rad and rad/s.
    torque_limit : float
        N·m.
    fault_link : int
        Index of the link the external force acts on.
    fault_point : (3,) ndarray
        Point of application in that link's frame, m.
    fault_axis : str
        ``"x"`` or ``"y"``: base axis of the orientation angle phi.
    """

    names: tuple[str, ...]
    alpha: np.ndarray
    a: np.ndarray
    d: np.ndarray
    offset: np.ndarray
    mass: np.ndarray
    com: np.ndarray
    inertia: np.ndarray
    gravity: np.ndarray
    q_min: np.ndarray
    q_max: np.ndarray
    qd_max: np.ndarray
    torque_limit: float
    fault_link: int
    fault_point: np.ndarray
    fault_axis: str

    @property
    def n(self) -> int:
        """Number of joints."""
        return len(self.names)

    @classmethod
    def from_config(cls, cfg: RobotConfig) -> Chain:
        """Convert a validated robot config (degrees in YAML) to SI arrays."""
        j = cfg.joints
        rad = np.deg2rad
        n = len(j)
        fl = cfg.fault_point.link % n
        com = np.array([jt.link.com for jt in j], dtype=float)
        point = com[fl] if cfg.fault_point.point == "com" else np.array(cfg.fault_point.point)
        return cls(
            names=tuple(jt.name for jt in j),
            alpha=rad([jt.dh.alpha_deg for jt in j]),
            a=np.array([jt.dh.a for jt in j], dtype=float),
            d=np.array([jt.dh.d for jt in j], dtype=float),
            offset=rad([jt.dh.theta_offset_deg for jt in j]),
            mass=np.array([jt.link.mass for jt in j], dtype=float),
            com=com,
            inertia=np.array([jt.link.inertia.matrix() for jt in j]),
            gravity=np.array(cfg.gravity, dtype=float),
            q_min=rad([jt.limits.position_deg[0] for jt in j]),
            q_max=rad([jt.limits.position_deg[1] for jt in j]),
            qd_max=np.array([jt.limits.velocity for jt in j], dtype=float),
            torque_limit=float(cfg.torque_limit),
            fault_link=fl,
            fault_point=np.asarray(point, dtype=float),
            fault_axis=cfg.fault_axis,
        )
