"""Recursive Newton–Euler algorithm in CasADi SX over a serial chain (thesis eqs. 3.1a–j).

Craig's convention: quantities of link ``i`` are expressed in frame ``i``; ``R[i]`` rotates
frame ``i`` into frame ``i-1`` and ``p[i]`` is the origin of frame ``i`` in frame ``i-1``.
A joint is a modified-DH row (rotation about its z) or a URDF frame
``Trans(xyz)·RPY(rpy)·Rot(axis, q)`` (rotation about ``axis``, docs/robots.md).
The base does not rotate; gravity enters as an upward acceleration of the base, ``v̇0 = -g``.
"""

from __future__ import annotations

from collections.abc import Sequence

import casadi as ca

from tiago_ftc.model.chain import Chain

__all__ = ["joint_angles", "link_transforms", "link_inertials", "rnea", "forward_kinematics"]


#: ``(sin θ_i, cos θ_i)`` of each joint's rotation angle, in place of CasADi's ``sin``/``cos``.
Trig = Sequence[tuple[ca.SX, ca.SX]]


def joint_angles(chain: Chain, q: ca.SX) -> list[ca.SX]:
    """Each joint's rotation angle: ``q_i`` plus the DH offset (URDF joints: ``q_i``)."""
    return [q[i] + float(chain.offset[i]) if chain.is_dh[i] else q[i] for i in range(chain.n)]


def link_transforms(
    chain: Chain, q: ca.SX, *, trig: Trig | None = None
) -> tuple[list[ca.SX], list[ca.SX]]:
    """Rotation ``R_{i-1,i}`` (3×3) and translation ``p_{i-1,i}`` (3×1) of every joint.

    ``trig`` gives the sine and cosine of every :func:`joint_angles` entry (symbols, or the
    simulated plant's arithmetic ones); by default CasADi's ``sin`` and ``cos``.
    """
    angles = joint_angles(chain, q)
    if trig is None:
        trig = [(ca.sin(th), ca.cos(th)) for th in angles]
    rots, trans = [], []
    for i in range(chain.n):
        s, c = trig[i]
        if not chain.is_dh[i]:
            rots.append(ca.DM(chain.frame_rot[i]) @ _axis_rotation(chain.axis[i], s, c))
            trans.append(ca.DM(chain.frame_pos[i].reshape(3, 1)))
            continue
        al, a, d = float(chain.alpha[i]), float(chain.a[i]), float(chain.d[i])
        cal, sal = ca.cos(al), ca.sin(al)
        R = ca.vertcat(
            ca.horzcat(c, -s, 0),
            ca.horzcat(s * cal, c * cal, -sal),
            ca.horzcat(s * sal, c * sal, cal),
        )
        p = ca.vertcat(a, -sal * d, cal * d)
        rots.append(R)
        trans.append(p)
    return rots, trans


def _axis_rotation(axis, s, c) -> ca.SX:
    """Rodrigues: rotation about the unit ``axis`` by the angle of sine ``s`` and cosine ``c``,
    ``c I + s [a]× + (1 − c) a aᵀ``."""
    a = [float(v) for v in axis]
    K = ca.SX(ca.DM([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]]))
    aa = ca.DM([[a[i] * a[j] for j in range(3)] for i in range(3)])
    return c * ca.SX.eye(3) + s * K + (1 - c) * aa


def forward_kinematics(
    chain: Chain, q: ca.SX, *, trig: Trig | None = None
) -> list[tuple[ca.SX, ca.SX]]:
    """Pose (R_0i, p_0i) of every link frame in the base frame (``trig``: see
    :func:`link_transforms`)."""
    rots, trans = link_transforms(chain, q, trig=trig)
    R0 = ca.SX.eye(3)
    p0 = ca.SX.zeros(3, 1)
    out = []
    for R, p in zip(rots, trans, strict=True):
        p0 = p0 + R0 @ p
        R0 = R0 @ R
        out.append((R0, p0))
    return out


def link_inertials(chain: Chain, mismatch: ca.SX | None = None) -> tuple[list, list, list]:
    """Masses, COGs and inertia tensors of the links, optionally scaled symbolically.

    Parameters
    ----------
    chain : Chain
    mismatch : (3, 1) SX, optional
        Relative errors ``[δm, δL, δI]``: the last link's mass ×(1+δm), its COG ×(1+δL), and
        every inertia tensor ×(1+δI) — the plant/model mismatch of a scenario, kept symbolic so
        that one compiled loop serves every value.

    Returns
    -------
    mass, com, inertia : lists of scalars, (3, 1) and (3, 3) CasADi matrices
    """
    n = chain.n
    mass = [ca.DM(float(chain.mass[i])) for i in range(n)]
    com = [ca.DM(chain.com[i].reshape(3, 1)) for i in range(n)]
    inertia = [ca.DM(chain.inertia[i]) for i in range(n)]
    if mismatch is not None:
        mass[-1] = mass[-1] * (1 + mismatch[0])
        com[-1] = com[-1] * (1 + mismatch[1])
        inertia = [Ic * (1 + mismatch[2]) for Ic in inertia]
    return mass, com, inertia


def rnea(
    chain: Chain,
    q: ca.SX,
    qd: ca.SX,
    qdd: ca.SX,
    gravity: bool = True,
    mismatch: ca.SX | None = None,
    *,
    trig: Trig | None = None,
) -> ca.SX:
    """Joint torques ``tau = M(q) qdd + h(q, qd) + G(q)`` by recursive Newton–Euler.

    Parameters
    ----------
    chain : Chain
        The robot.
    q, qd, qdd : (n, 1) SX
        Joint positions (rad), velocities (rad/s), accelerations (rad/s²).
    gravity : bool
        Include gravity (``False`` gives ``M qdd + h``).
    mismatch : (3, 1) SX, optional
        Symbolic relative parameter errors, see :func:`link_inertials`.
    trig : sequence of (SX, SX), optional
        Sine and cosine of every joint angle, see :func:`link_transforms`.

    Returns
    -------
    tau : (n, 1) SX
        N·m.
    """
    n = chain.n
    mass, com, inertia = link_inertials(chain, mismatch)
    rots, trans = link_transforms(chain, q, trig=trig)
    axes = [ca.DM(chain.axis[i].reshape(3, 1)) for i in range(n)]
    w = ca.SX.zeros(3, 1)
    wd = ca.SX.zeros(3, 1)
    vd = ca.SX(-chain.gravity.reshape(3, 1)) if gravity else ca.SX.zeros(3, 1)
    F, N = [], []
    # Outward recursion (3.1a–e): angular velocity/acceleration and linear accelerations.
    for i in range(n):
        z = axes[i]
        Rt = rots[i].T
        p = trans[i]
        vd = Rt @ (ca.cross(wd, p) + ca.cross(w, ca.cross(w, p)) + vd)
        w_new = Rt @ w + qd[i] * z
        wd = Rt @ wd + ca.cross(Rt @ w, qd[i] * z) + qdd[i] * z
        w = w_new
        pc = com[i]
        vdc = ca.cross(wd, pc) + ca.cross(w, ca.cross(w, pc)) + vd
        Ic = inertia[i]
        F.append(mass[i] * vdc)
        N.append(Ic @ wd + ca.cross(w, Ic @ w))
    # Inward recursion (3.1f–j): forces and moments, joint torque = n_i · z_i.
    f = ca.SX.zeros(3, 1)
    nm = ca.SX.zeros(3, 1)
    tau = [None] * n
    for i in reversed(range(n)):
        pc = com[i]
        if i + 1 < n:
            R_next, p_next = rots[i + 1], trans[i + 1]
            f_child = R_next @ f
            n_child = R_next @ nm + ca.cross(p_next, f_child)
        else:
            f_child = ca.SX.zeros(3, 1)
            n_child = ca.SX.zeros(3, 1)
        f = f_child + F[i]
        nm = N[i] + n_child + ca.cross(pc, F[i])
        tau[i] = nm[2] if chain.is_dh[i] else ca.dot(nm, axes[i])
    return ca.vertcat(*tau)
