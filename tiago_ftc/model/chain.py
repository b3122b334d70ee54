"""Numeric description of a serial revolute chain, built from a :class:`RobotConfig`."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tiago_ftc.config.models import RobotConfig

__all__ = ["Chain", "dh_transform", "rpy_matrix"]


def rpy_matrix(rpy) -> np.ndarray:
    """URDF fixed-axis roll–pitch–yaw: ``Rz(yaw) Ry(pitch) Rx(roll)``, (3, 3)."""
    r, p, y = (float(v) for v in rpy)
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    Rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    Ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    Rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return Rz @ Ry @ Rx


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
        Modified-DH rows (rad, m, m, rad); zeros for URDF-frame joints.
    is_dh : (n,) bool ndarray
        Whether joint i is a DH row (else a URDF frame).
    frame_rot, frame_pos : (n, 3, 3), (n, 3) ndarray
        Fixed part of every joint transform, ``T_{i-1,i}(q) = [frame_rot, frame_pos]·Rot(axis, q)``
        (for a DH row ``RotX(α) RotZ(offset)`` and ``[a, −sα d, cα d]``).
    axis : (n, 3) ndarray
        Joint axes in their own frames (z for DH rows).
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
        N·m, the smallest of the joints' limits.
    torque_limits : (n,) ndarray
        Per-joint torque limits, N·m.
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
    is_dh: np.ndarray
    frame_rot: np.ndarray
    frame_pos: np.ndarray
    axis: np.ndarray
    torque_limits: np.ndarray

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
        alpha, a, d, off = np.zeros(n), np.zeros(n), np.zeros(n), np.zeros(n)
        is_dh = np.array([jt.dh is not None for jt in j])
        frame_rot, frame_pos, axis = np.zeros((n, 3, 3)), np.zeros((n, 3)), np.zeros((n, 3))
        for i, jt in enumerate(j):
            if jt.dh is not None:
                alpha[i], a[i], d[i] = rad(jt.dh.alpha_deg), jt.dh.a, jt.dh.d
                off[i] = rad(jt.dh.theta_offset_deg)
                ca_, sa = np.cos(alpha[i]), np.sin(alpha[i])
                co, so = np.cos(off[i]), np.sin(off[i])
                Rx = np.array([[1, 0, 0], [0, ca_, -sa], [0, sa, ca_]])
                Rz = np.array([[co, -so, 0], [so, co, 0], [0, 0, 1]])
                frame_rot[i], frame_pos[i] = Rx @ Rz, [a[i], -sa * d[i], ca_ * d[i]]
                axis[i] = [0.0, 0.0, 1.0]
            else:
                frame_rot[i] = rpy_matrix(jt.frame.rpy)
                frame_pos[i] = jt.frame.xyz
                axis[i] = jt.frame.axis
        limits = cfg.torque_limits
        return cls(
            names=tuple(jt.name for jt in j),
            alpha=alpha,
            a=a,
            d=d,
            offset=off,
            mass=np.array([jt.link.mass for jt in j], dtype=float),
            com=com,
            inertia=np.array([jt.link.inertia_matrix() for jt in j]),
            gravity=np.array(cfg.gravity, dtype=float),
            q_min=rad([jt.limits.position_deg[0] for jt in j]),
            q_max=rad([jt.limits.position_deg[1] for jt in j]),
            qd_max=np.array([jt.limits.velocity for jt in j], dtype=float),
            torque_limit=float(limits.min()),
            fault_link=fl,
            fault_point=np.asarray(point, dtype=float),
            fault_axis=cfg.fault_axis,
            is_dh=is_dh,
            frame_rot=frame_rot,
            frame_pos=frame_pos,
            axis=axis,
            torque_limits=limits,
        )
