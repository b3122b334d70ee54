"""The head in MuJoCo: the same robot description as the compiled plant, loads that are bodies.

The model is built with ``mujoco.MjSpec`` from the robot's :class:`~tiago_ftc.model.chain.Chain`
(the thesis YAML or a URDF, the frames the symbolic dynamics use): one body per joint at the
joint's fixed transform, a hinge about its axis (its stops, when the robot has them, as
MuJoCo's limit constraint with the stops' ω and ζ), the
link's mass, COM and full inertia, a motor actuator per joint; the base is fixed, there are no
contacts, no armature, damping or friction, gravity is the robot's. MuJoCo integrates with RK4
at 1 ms; the controller steps every Ts with its torque held in between (docs/simulation.md,
"MuJoCo plant").

A point-force fault (``fault.magnitude``) acts on a massless body fixed on the fault link at
the robot's fault point (``xfrc_applied`` at its COM), so MuJoCo maps it through each RK4
stage's Jacobian as the compiled plant maps its Jᵀ(q)F; each 1 ms step holds the force of its
midpoint. A payload (``fault.payloads``) is a free body welded to the
world far from the head until its ``t_on``; then it is put at its pose on the fault link with
the link's velocity and welded to it (``attach: weld``), or set on a support plate fixed to the
link under it (``attach: rest``: held by contact and Coulomb friction, so it slides and falls
off when the head tilts past atan μ; let go ``drop_height`` above its rest pose), and at
``t_off`` welded back. A trace logs ``load<k>_on`` (1 while the payload is on the head). The **true fault torque**
``f`` is what the loads exert on the head's joints: the weld constraints' forces projected on
the head's two DOFs (and those of a resting payload's contacts), plus the point force's
``Jᵀ F``, at the start of each sample.

``mujoco`` is an optional dependency (the ``mujoco`` extra, installed by ``make test``); this
module imports it when a model is built.
"""

from __future__ import annotations

import dataclasses
import functools
import time
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from tiago_ftc.config.models import RobotConfig
from tiago_ftc.config.scenario import ScenarioConfig
from tiago_ftc.errors import ConfigError
from tiago_ftc.model.chain import Chain, rpy_matrix
from tiago_ftc.model.dynamics import force_vector
from tiago_ftc.sim.scenario import (
    fault_angle,
    fault_magnitude,
    initial_position,
    reference,
    starts_at_fit_centre,
)

__all__ = ["MUJOCO_DT", "MujocoHead", "build_head", "load_events", "simulate_mujoco"]

#: MuJoCo's step, s: the controller's torque is held over Ts / MUJOCO_DT steps.
MUJOCO_DT = 1e-3
#: Where a payload waits before it is put on, and after it is taken off (m, world frame).
_PARKED = np.array([10.0, 10.0, 10.0])


@functools.cache  # called from the per-step paths: the import is looked up once
def _mujoco():
    try:
        import mujoco
    except ImportError:  # an optional extra: say how to get it
        raise ConfigError(
            "plant.engine 'mujoco' needs the mujoco package: pip install 'tiago-ftc[mujoco]' "
            "(make test installs it)",
            key_path="plant.engine",
        ) from None
    return mujoco


@dataclass
class MujocoHead:
    """A compiled MuJoCo model of the head and the indices the loop uses.

    Attributes
    ----------
    model, data : mujoco.MjModel, mujoco.MjData
    head_dofs : (2,) int ndarray
        The head joints' DOF (and qpos) addresses.
    fault_body : int
        Body the fault point and the payloads are on.
    force_body : int
        The massless body at the fault point, fixed on the fault link (the point force's).
    payloads : list of dict
        Per payload: its body, free joint's qpos/qvel addresses, its park and link welds.
    is_weld, is_rest_geom, weld_row, contact_row : bool ndarray
        Lookup tables by equality id (a link weld), geom id (a resting payload's) and
        constraint type (equality; contact): what :func:`_load_torque` picks the load's
        constraint rows by.
    """

    model: object
    data: object
    head_dofs: np.ndarray
    fault_body: int
    payloads: list
    force_body: int = 0
    is_weld: np.ndarray = field(default_factory=lambda: np.zeros(1, bool))
    is_rest_geom: np.ndarray = field(default_factory=lambda: np.zeros(1, bool))
    weld_row: np.ndarray = field(default_factory=lambda: np.zeros(1, bool))
    contact_row: np.ndarray = field(default_factory=lambda: np.zeros(1, bool))


def _quat(R: np.ndarray) -> np.ndarray:
    mujoco = _mujoco()
    q = np.zeros(4)
    mujoco.mju_mat2Quat(q, np.ascontiguousarray(R, float).ravel())
    return q


def build_head(robot: RobotConfig, scenario: ScenarioConfig | None = None) -> MujocoHead:
    """The MuJoCo model of ``robot`` (module docstring), with ``scenario``'s payload bodies
    and pushing hands."""
    mujoco = _mujoco()
    ch = Chain.from_config(robot)
    spec = mujoco.MjSpec()
    spec.modelname = robot.name
    spec.compiler.degree = False  # ranges in rad (MJCF's default unit is the degree)
    spec.option.timestep = MUJOCO_DT
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_RK4
    # A resting load must stick below atan μ. Soft pyramidal contacts creep under a tangential
    # load (a 0.5 kg box on a 20° slope with μ = 0.6: 2.5 mm/s, its torque 20 % off its weight's);
    # the elliptic cone with friction 100 times stiffer than the normal force keeps it within
    # 0.03 mm/s and its torque within 0.2 %. Both touch contacts only: the head without a
    # resting load steps exactly as before.
    spec.option.cone = mujoco.mjtCone.mjCONE_ELLIPTIC
    spec.option.impratio = 100.0
    spec.option.gravity = ch.gravity
    names = _add_chain(spec, ch, robot)
    fault_link = names[ch.fault_link]
    # the point force's body: massless, fixed on the fault link at the fault point, so that the
    # force applied at its COM (xfrc_applied) acts at that point in every RK4 stage
    spec.body(fault_link).add_body(
        name="fault_point", pos=ch.fault_point, ipos=[0.0, 0.0, 0.0], explicitinertial=True
    )
    loads: list[dict] = []
    n_eq = 0  # the equalities so far: a park weld per payload, and a welded one's weld
    for k, p in enumerate(scenario.fault.payloads if scenario is not None else []):
        loads.append(_add_payload(spec, k, p, fault_link, n_eq))
        n_eq += 1 + (loads[-1]["weld"] is not None)
    for j, _ in enumerate(scenario.fault.pushes if scenario is not None else []):
        # the hand: a kinematic (mocap) body the push's spring is anchored to
        spec.worldbody.add_body(name=f"hand{j}", mocap=True, pos=_PARKED - 1.0 - j)
    model = spec.compile()
    if not model.jnt_limited.any() and model.neq == 0 and model.ngeom == 0:
        # no stop, weld or contact can ever make a constraint row: skipping the constraint
        # stage gives the same steps, 13 % faster
        model.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONSTRAINT
    data = mujoco.MjData(model)
    dofs = np.array([model.jnt_dofadr[model.joint(n).id] for n in ch.names[:2]])
    for ld in loads:
        b = model.body(ld["body"]).id
        jnt = model.body_jntadr[b]
        ld |= {"id": b, "qpos": model.jnt_qposadr[jnt], "qvel": model.jnt_dofadr[jnt]}
        ld["geom"] = model.geom(f"{ld['body']}_geom").id
    return MujocoHead(
        model, data, dofs, model.body(fault_link).id, loads, model.body("fault_point").id,
        **_constraint_tables(model, loads),
    )  # fmt: skip


def _add_chain(spec, ch: Chain, robot: RobotConfig) -> list[str]:
    """The head's bodies, hinges (with the robot's stops) and motors; returns the bodies'
    names, base first."""
    mujoco = _mujoco()
    parent = spec.worldbody
    names = []
    for i in range(ch.n):
        body = parent.add_body(
            name=f"link{i + 1}", pos=ch.frame_pos[i], quat=_quat(ch.frame_rot[i])
        )
        I = ch.inertia[i]
        body.explicitinertial = True
        body.mass = float(ch.mass[i])
        body.ipos = ch.com[i]
        body.fullinertia = [I[0, 0], I[1, 1], I[2, 2], I[0, 1], I[0, 2], I[1, 2]]
        j = body.add_joint(
            name=ch.names[i],
            type=mujoco.mjtJoint.mjJNT_HINGE,
            axis=ch.axis[i],
            range=[ch.q_min[i], ch.q_max[i]],
        )
        stops = robot.joint_stops
        if stops is None:  # the operating limits are judged, not enforced
            j.limited = mujoco.mjtLimited.mjLIMITED_FALSE
        else:  # the robot's stops as MuJoCo's limit constraint with the same ω and ζ
            margin = np.deg2rad(stops.margin_deg)
            j.limited = mujoco.mjtLimited.mjLIMITED_TRUE
            j.range = [ch.q_min[i] - margin, ch.q_max[i] + margin]
            # MuJoCo's constraint spring: ω ≈ 1/(d·timeconst·ζ) at impedance d ≈ 0.95
            j.solref_limit = [1.0 / (0.95 * stops.omega * max(stops.damping_ratio, 1e-3)),
                              max(stops.damping_ratio, 1e-3)]  # fmt: skip
        spec.add_actuator(
            name=f"motor{i + 1}",
            target=ch.names[i],
            trntype=mujoco.mjtTrn.mjTRN_JOINT,
            gainprm=[1.0] + [0.0] * 9,
        )
        names.append(body.name)
        parent = body
    return names


#: Contact bits: a resting payload touches its support plate and any other payload; a welded
#: one touches other payloads only (so loads that meet push each other, through a weld into
#: the head or along the plate).
_SUPPORT_BIT, _REST_BIT, _LOAD_BIT = 1, 2, 4


def _add_payload(spec, k: int, p, fault_link: str, n_eq: int) -> dict:
    """Payload ``k``: a free body parked by a weld to the world, its support plate on the
    fault link (``attach: rest``) or its weld to the link (``weld``, inactive until ``t_on``);
    ``n_eq`` is the index its first equality gets. Returns its record (:class:`MujocoHead`)."""
    mujoco = _mujoco()
    rest = p.attach == "rest"
    body = spec.worldbody.add_body(name=f"payload{k}", pos=_PARKED + k)
    body.add_freejoint(name=f"payload{k}_free")
    body.add_geom(
        name=f"payload{k}_geom",
        type=mujoco.mjtGeom.mjGEOM_BOX if p.shape == "box" else mujoco.mjtGeom.mjGEOM_CYLINDER,
        size=[s / 2 for s in p.size] if p.shape == "box" else [p.size[0], p.size[1] / 2, 0],
        mass=p.mass,
        contype=(_REST_BIT if rest else 0) | _LOAD_BIT,
        conaffinity=(_SUPPORT_BIT if rest else 0) | _LOAD_BIT,
        friction=[p.friction, 0.005, 0.0001],
    )
    support = None
    if rest:
        support = _support(p)
        spec.body(fault_link).add_geom(
            name=f"support{k}",
            type=mujoco.mjtGeom.mjGEOM_BOX,
            size=support["half"],
            pos=support["pos"],
            quat=_quat(support["R"]),
            density=0.0,  # the link's inertia is the robot's: the plate adds none
            contype=_SUPPORT_BIT,
            conaffinity=_REST_BIT,
            friction=[p.friction, 0.005, 0.0001],
        )
    park = spec.add_equality(
        type=mujoco.mjtEq.mjEQ_WELD,
        name1="world",
        name2=body.name,
        objtype=mujoco.mjtObj.mjOBJ_BODY,
    )
    park.data[0:3] = 0.0  # the anchor, in the payload's frame: its centre
    park.data[3:6] = _PARKED + k
    park.data[6:10] = [1, 0, 0, 0]
    park.data[10] = 1.0
    ld = {"config": p, "body": body.name, "park": n_eq, "weld": None, "support": support}
    if not rest:
        weld = spec.add_equality(
            type=mujoco.mjtEq.mjEQ_WELD,
            name1=fault_link,
            name2=body.name,
            objtype=mujoco.mjtObj.mjOBJ_BODY,
            active=False,
        )
        weld.data[0:3] = 0.0
        weld.data[3:6] = p.pos
        weld.data[6:10] = _quat(rpy_matrix(np.deg2rad(p.rpy_deg)))
        weld.data[10] = 1.0
        ld["weld"] = n_eq + 1
    return ld


def _constraint_tables(model, loads: list[dict]) -> dict[str, np.ndarray]:
    """The lookup tables :func:`_load_torque` reads the constraint rows with: which equality is
    a payload's weld, which geom a resting payload's, which row types are equality / contact."""
    mujoco = _mujoco()
    c = mujoco.mjtConstraint
    contact = [
        c.mjCNSTR_CONTACT_FRICTIONLESS,
        c.mjCNSTR_CONTACT_PYRAMIDAL,
        c.mjCNSTR_CONTACT_ELLIPTIC,
    ]
    types = 1 + max(int(k) for k in (*contact, c.mjCNSTR_EQUALITY))
    is_weld = np.zeros(max(model.neq, 1), bool)
    is_weld[[ld["weld"] for ld in loads if ld["weld"] is not None]] = True
    is_rest = np.zeros(max(model.ngeom, 1), bool)
    is_rest[[ld["geom"] for ld in loads if ld["weld"] is None]] = True
    weld_row, contact_row = np.zeros(types, bool), np.zeros(types, bool)
    weld_row[int(c.mjCNSTR_EQUALITY)] = True
    contact_row[[int(k) for k in contact]] = True
    return {
        "is_weld": is_weld,
        "is_rest_geom": is_rest,
        "weld_row": weld_row,
        "contact_row": contact_row,
    }


#: Thickness of a resting payload's support plate, m.
SUPPORT_THICKNESS = 0.005


def _support(p) -> dict:
    """The plate a resting payload sits on, in the fault link's frame: right under the
    payload's bottom face (its own −z), as wide as ``support_size`` (default 1.5 × its
    footprint). ``half``: half edge lengths, ``pos``: centre, ``R``: orientation, ``top``: the
    centre of its top face."""
    R = rpy_matrix(np.deg2rad(p.rpy_deg))
    fx, fy, fz = p.footprint()
    sx, sy = p.support_size if p.support_size is not None else (1.5 * fx, 1.5 * fy)
    top = np.asarray(p.pos) - R @ np.array([0.0, 0.0, fz / 2])
    return {
        "half": [sx / 2, sy / 2, SUPPORT_THICKNESS / 2],
        "pos": top - R @ np.array([0.0, 0.0, SUPPORT_THICKNESS / 2]),
        "R": R,
        "top": top,
    }


def _on_support(head: MujocoHead, ld: dict) -> bool:
    """Whether a resting payload's centre is over its support and above its top face (its
    centre not more than half its height below the rest height)."""
    d, sup = head.data, ld["support"]
    R_link = d.xmat[head.fault_body].reshape(3, 3)
    top_w = d.xpos[head.fault_body] + R_link @ sup["top"]
    local = (R_link @ sup["R"]).T @ (d.xpos[ld["id"]] - top_w)
    hx, hy, _ = sup["half"]
    return bool(abs(local[0]) <= hx and abs(local[1]) <= hy and local[2] >= 0.0)


def _put_on(head: MujocoHead, ld: dict) -> None:
    """Put a payload at its pose on the fault link, moving with it, and weld it there."""
    mujoco = _mujoco()
    m, d = head.model, head.data
    mujoco.mj_kinematics(m, d)
    mujoco.mj_comPos(m, d)
    p = ld["config"]
    R = d.xmat[head.fault_body].reshape(3, 3)
    Rp = R @ rpy_matrix(np.deg2rad(p.rpy_deg))
    pos = d.xpos[head.fault_body] + R @ np.asarray(p.pos) + Rp[:, 2] * p.drop_height
    vel = np.zeros(6)  # [ω; v] of the link, v at its COM (world frame)
    mujoco.mj_objectVelocity(m, d, mujoco.mjtObj.mjOBJ_BODY, head.fault_body, vel, 0)
    omega, v_com = vel[:3], vel[3:]
    v = v_com + np.cross(omega, pos - d.xipos[head.fault_body])
    d.qpos[ld["qpos"] : ld["qpos"] + 3] = pos
    d.qpos[ld["qpos"] + 3 : ld["qpos"] + 7] = _quat(Rp)
    d.qvel[ld["qvel"] : ld["qvel"] + 3] = v
    d.qvel[ld["qvel"] + 3 : ld["qvel"] + 6] = Rp.T @ omega  # a free joint's ω is local
    d.eq_active[ld["park"]] = 0
    if ld["weld"] is not None:  # a resting payload is held by its contacts only
        d.eq_active[ld["weld"]] = 1


def _take_off(head: MujocoHead, ld: dict) -> None:
    d = head.data
    if ld["weld"] is not None:
        d.eq_active[ld["weld"]] = 0
    d.eq_active[ld["park"]] = 1
    d.qpos[ld["qpos"] : ld["qpos"] + 3] = _PARKED
    d.qvel[ld["qvel"] : ld["qvel"] + 6] = 0.0


def _load_torque(head: MujocoHead) -> np.ndarray:
    """The torque the payloads exert on the head's joints, N·m: the constraint forces of the
    active welds and of the contacts between a payload and its support, projected on the
    head's DOFs."""
    m, d = head.model, head.data
    out = np.zeros(2)
    if not head.payloads or d.nefc == 0:
        return out
    kind, ids = d.efc_type, d.efc_id
    # lookup tables, not set membership: this runs at every sample
    eq_id = np.minimum(ids, head.is_weld.size - 1)
    rows = head.weld_row[kind] & head.is_weld[eq_id] & (d.eq_active[eq_id] != 0)
    if d.ncon and head.is_rest_geom.any():
        touching = head.is_rest_geom[d.contact.geom1] | head.is_rest_geom[d.contact.geom2]
        contact = head.contact_row[kind]
        rows |= contact & touching[np.where(contact, ids, 0)]
    if not rows.any():
        return out
    J = d.efc_J.reshape(d.nefc, m.nv)[rows][:, head.head_dofs]
    return J.T @ d.efc_force[rows]


@dataclass
class _Schedule:
    """What a run's samples and MuJoCo steps are fed, computed before the loop: sample times,
    the reference (``refs``: the controller's, per sample), the point force at each 1 ms step's
    start (``mag``, ``phi``, ``F``: the true fault torque's) and the force a step holds
    (``F_step``: its value half a step later, at the step's midpoint, which integrates a
    changing force to second order), the measurement noise per sample and the payloads'
    events ``(time, 0 on / 1 off, payload)``."""

    t: np.ndarray
    th_des: np.ndarray
    dth_des: np.ndarray
    refs: np.ndarray
    mag: np.ndarray
    phi: np.ndarray
    F: np.ndarray
    F_step: np.ndarray
    noise: np.ndarray
    events: list[tuple[float, int, int]]


def _schedule(
    robot: RobotConfig, scenario: ScenarioConfig, ch: Chain, ts: float, n_sub: int, T: float,
    seed: int,
) -> _Schedule:  # fmt: skip
    n = int(round(T / ts))
    t = np.arange(n) * ts
    th_des, dth_des = reference(scenario, t, robot)
    t_fine = np.arange(n * n_sub) * MUJOCO_DT
    g0 = float(np.linalg.norm(ch.gravity))

    def force(times):  # (len(times), 3), base = world frame
        mag = fault_magnitude(scenario.fault.magnitude, times, g0)
        phi = fault_angle(scenario.fault, times)
        return mag, phi, np.array(force_vector(mag, phi, ch.fault_axis)).T

    mag, phi, F = force(t_fine)
    F_step = force(t_fine + MUJOCO_DT / 2)[2]
    rng = np.random.default_rng(scenario.noise.seed if scenario.noise.seed is not None else seed)
    noise = rng.standard_normal((n, 3)) * np.asarray(scenario.noise.sigma)
    loads = scenario.fault.payloads
    events = sorted(
        [(p.t_on, 0, k) for k, p in enumerate(loads)]
        + [(p.t_off, 1, k) for k, p in enumerate(loads) if p.t_off is not None]
    )
    refs = np.hstack([th_des, dth_des])
    return _Schedule(t, th_des, dth_des, refs, mag, phi, F, F_step, noise, events)


class _Hands:
    """The scenario's pushing hands (:func:`_hand_force`) and the head on its reference path,
    where their contact points would be."""

    def __init__(self, head: MujocoHead, ch: Chain, scenario: ScenarioConfig, n_fine: int):
        mujoco = _mujoco()
        m = head.model
        g0 = float(np.linalg.norm(ch.gravity))
        t_fine = np.arange(n_fine) * MUJOCO_DT
        self.head = head
        self.hands = [
            {
                "force": fault_magnitude(push.force, t_fine, g0),
                "u": np.asarray(push.direction, float) / np.linalg.norm(push.direction),
                "point": np.asarray(ch.fault_point if push.point is None else push.point, float),
                "k": push.stiffness,
                "c": push.damping,
                "at": _PARKED - 1.0 - j,
                "mocap": int(m.body_mocapid[m.body(f"hand{j}").id]),
            }
            for j, push in enumerate(scenario.fault.pushes)
        ]
        self.pushing = np.zeros(n_fine, dtype=bool)  # any hand presses at this step
        for hand in self.hands:
            self.pushing |= hand["force"] > 0.0
        self.d_ref = mujoco.MjData(m) if self.hands else None

    def press(self, i: int, pose: np.ndarray, rate: np.ndarray, qfrc: np.ndarray, J: np.ndarray):
        """Add every hand's force at fine step ``i`` to ``head.data.qfrc_applied`` (the head's
        reference at ``pose``, moving at ``rate``); returns per hand its force (N) and its
        torque on the head's joints ``JᵀF`` (N·m)."""
        mujoco = _mujoco()
        head, d, d_ref = self.head, self.head.data, self.d_ref
        m, body = head.model, head.fault_body
        d_ref.qpos[head.head_dofs] = pose
        d_ref.qvel[head.head_dofs] = rate
        mujoco.mj_kinematics(m, d_ref)
        mujoco.mj_comPos(m, d_ref)
        R, R_ref = d.xmat[body].reshape(3, 3), d_ref.xmat[body].reshape(3, 3)
        out = []
        for hand in self.hands:
            point = d.xpos[body] + R @ hand["point"]
            mujoco.mj_jac(m, d, J, None, point, body)
            v_point = J @ d.qvel
            ref = d_ref.xpos[body] + R_ref @ hand["point"]
            mujoco.mj_jac(m, d_ref, J, None, ref, body)
            Fh = _hand_force(hand, i, point, v_point - J @ d_ref.qvel, ref)
            d.mocap_pos[hand["mocap"]] = hand["at"]
            if not Fh.any():
                out.append((0.0, np.zeros(2)))
                continue
            qfrc[:] = 0.0
            mujoco.mj_applyFT(m, d, Fh, np.zeros(3), point, body, qfrc)
            d.qfrc_applied[:] += qfrc
            out.append((float(np.linalg.norm(Fh)), J[:, head.head_dofs].T @ Fh))
        return out


class _Log:
    """The samples of a run as the loop produces them, then its trace (:meth:`frame`).

    Per sample the loop stores only what it measures or computes; what the schedule already
    holds (times, references, the point force) and what follows from the controller's states
    (its parts after a step are its parts before the next) are filled in by :meth:`frame`.
    """

    def __init__(self, n: int, n_loads: int, n_hands: int, n_rules: int, n_state: int):
        self.qs = np.zeros((n, 4))  # θ1, θ2, θ̇1, θ̇2 at the sample
        self.outs = np.zeros((n, 5))  # θ̂̇1, τ1, τ2, f1, f2
        self.f_hats = np.zeros((n, 2))
        self.h, self.xhat = np.zeros((n, n_rules)), np.zeros((n, 4))
        self.states = np.zeros((n + 1, n_state))  # the controller's state before each sample
        self.ys = np.zeros((n, 3))
        self.on = np.zeros((n, n_loads))  # 1 while a payload is on the head (on its support)
        self.push = np.zeros((n, n_hands))

    def frame(self, sched: _Schedule, n_sub: int, xI: slice, tauf: slice) -> pd.DataFrame:
        n = len(sched.t)
        data = pd.DataFrame({"t": sched.t[:n]})
        for j, c in enumerate(("theta1", "theta2", "dtheta1", "dtheta2")):
            data[c] = self.qs[:, j]
        for j in (0, 1):
            data[f"theta{j + 1}_des"] = sched.th_des[:n, j]
        for j in (0, 1):
            data[f"dtheta{j + 1}_des"] = sched.dth_des[:n, j]
        for j, c in enumerate(("dtheta1_hat", "tau1", "tau2", "f1", "f2")):
            data[c] = self.outs[:, j]
        data["f1_hat"], data["f2_hat"] = self.f_hats[:, 0], self.f_hats[:, 1]
        H, X = self.h, self.xhat
        for j in range(H.shape[1]):
            data[f"h{j + 1}"] = H[:, j]
        for j in range(X.shape[1]):
            data[f"xhat{j + 1}"] = X[:, j]
        parts = {
            "xI": self.states[:-1, xI],
            "tauf": self.states[:-1, tauf],
            "tauf_next": self.states[1:, tauf],
        }
        for j in (1, 2):
            for part in ("xI", "tauf", "tauf_next"):
                data[f"{part}{j}"] = parts[part][:, j - 1]
        data["force"] = sched.mag[::n_sub]
        data["phi"] = sched.phi[::n_sub]
        for j, name in enumerate(("y_dtheta2", "y_theta1", "y_theta2")):
            data[name] = self.ys[:, j]
        for j in range(self.on.shape[1]):
            data[f"load{j + 1}_on"] = self.on[:, j]
        for j in range(self.push.shape[1]):
            data[f"push{j + 1}_force"] = self.push[:, j]
        return data


def simulate_mujoco(
    *,
    robot: RobotConfig,
    controller,
    scenario: ScenarioConfig,
    ts: float,
    duration: float | None = None,
    seed: int = 0,
    initial_state: np.ndarray | None = None,
) -> tuple[pd.DataFrame, float]:
    """One closed-loop run of ``controller`` on the MuJoCo head.

    Parameters
    ----------
    robot : RobotConfig
        The robot simulated (its fault point and limits).
    controller : Controller
        The same compiled controller as ``hardware run`` and ``export`` (``step(y, ref)``),
        reset here.
    scenario : ScenarioConfig
        Reference, point-force fault, payloads, pushing hands and noise (on y = [θ̇2, θ1, θ2]).
    ts : float
        The controller's sample time, s (a multiple of 1 ms).
    duration : float, optional
        Override of ``scenario.duration``, s.
    seed : int
        Seed of the measurement noise (unless the scenario fixes its own).
    initial_state : (n_state,) ndarray, optional
        The controller's state at the start (default its reset state, zeros).

    Returns
    -------
    data : pandas.DataFrame
        The run's trace: t, positions, velocities, references, θ̂̇1, applied torques, true and
        estimated fault torques, memberships (``h*``) and the observer's state (``xhat*``).
    wall_s : float
        Wall time of the loop, s.
    """
    mujoco = _mujoco()
    n_sub = round(ts / MUJOCO_DT)
    if n_sub < 1 or abs(n_sub * MUJOCO_DT - ts) > 1e-12:
        raise ConfigError(f"the sample time {ts} s is no multiple of MuJoCo's 1 ms step")
    head = build_head(robot, scenario)
    m, d = head.model, head.data
    ch = Chain.from_config(robot)
    T = scenario.duration if duration is None else duration
    sched = _schedule(robot, scenario, ch, ts, n_sub, T, seed)
    n = len(sched.t)
    hands = _Hands(head, ch, scenario, n * n_sub)
    controller.reset(initial_state)
    step = controller.step
    log = _Log(n, len(head.payloads), len(hands.hands), controller.n_rules, controller.n_state)
    i1, i2 = head.head_dofs
    qpos, qvel = d.qpos, d.qvel
    qpos[[i1, i2]] = initial_position(scenario, robot)
    qvel[[i1, i2]] = scenario.initial_velocity
    mujoco.mj_forward(m, d)
    placed = [False] * len(head.payloads)
    qfrc, J = np.zeros(m.nv), np.zeros((3, m.nv))
    ev = 0
    # computed once, not per sample: the samples over which nothing applied changes (one
    # point force, no hand pressing), whose steps run as one call into MuJoCo
    F3 = sched.F_step.reshape(n, n_sub, 3)
    steady = np.all(F3 == F3[:, :1], axis=(1, 2)) & ~hands.pushing.reshape(n, n_sub).any(axis=1)
    y = np.zeros(3)
    t0 = time.perf_counter()
    for k in range(n):
        while ev < len(sched.events) and sched.events[ev][0] <= sched.t[k] + 1e-12:
            _, kind, j = sched.events[ev]
            (_put_on if kind == 0 else _take_off)(head, head.payloads[j])
            placed[j] = kind == 0
            mujoco.mj_forward(m, d)
            ev += 1
        for j, ld in enumerate(head.payloads):
            log.on[k, j] = placed[j] and (ld["support"] is None or _on_support(head, ld))
        q1, q2, w1, w2 = qpos[i1], qpos[i2], qvel[i1], qvel[i2]
        log.qs[k] = q1, q2, w1, w2
        y[0], y[1], y[2] = w2, q1, q2
        y += sched.noise[k]
        log.ys[k] = y
        log.states[k] = controller.state
        tau, f_hat = step(y, sched.refs[k])
        d.ctrl[:2] = tau
        f_true = _sample_steps(head, sched, hands, log, k, n_sub, qfrc, J, steady[k])
        log.outs[k] = controller.dtheta1_hat, tau[0], tau[1], f_true[0], f_true[1]
        log.f_hats[k] = f_hat
        log.h[k] = controller.h
        log.xhat[k] = controller.x_hat
    log.states[n] = controller.state
    wall = time.perf_counter() - t0
    return log.frame(
        sched, n_sub, controller.state_slice("xI"), controller.state_slice("tauf")
    ), wall


def _sample_steps(
    head: MujocoHead, sched: _Schedule, hands: _Hands, log: _Log, k: int, n_sub: int,
    qfrc: np.ndarray, J: np.ndarray, steady: bool,
) -> np.ndarray:  # fmt: skip
    """Sample ``k``'s MuJoCo steps with the point force and the hands applied; returns the true
    fault torque at the sample's start (the payloads' read after its first step).

    The point force acts on the massless fault-point body (``xfrc_applied`` at its COM, the
    fault point), so MuJoCo maps it through each RK4 stage's Jacobian, as the compiled plant
    does with Jᵀ(q)F. It is set per 1 ms step from the schedule (``F_step``), and a hand
    presses at the steps it pushes; ``steady`` (one force over the sample, no hand pressing)
    runs the sample's steps as one call in C.
    """
    mujoco = _mujoco()
    m, d, body = head.model, head.data, head.force_body
    f_true = np.zeros(2)
    s = 0
    while s < n_sub:
        i = k * n_sub + s
        d.qfrc_applied[:] = 0.0
        d.xfrc_applied[body, :3] = sched.F_step[i]
        if s == 0 and sched.mag[i] != 0.0:
            mujoco.mj_jac(m, d, J, None, d.xpos[body], body)
            f_true += J[:, head.head_dofs].T @ sched.F[i]
        if hands.pushing[i]:
            pose = sched.th_des[k] + sched.dth_des[k] * (s * MUJOCO_DT)
            pressed = hands.press(i, pose, sched.dth_des[k], qfrc, J)
            if s == 0:
                for j, (force, torque) in enumerate(pressed):
                    log.push[k, j] = force
                    f_true += torque
        # the sample's steps at once when nothing changes (its first alone with payloads)
        run = n_sub - s if steady and not (head.payloads and s == 0) else 1
        mujoco.mj_step(m, d, nstep=run)
        if s == 0:
            f_true += _load_torque(head)
        s += run
    d.xfrc_applied[body] = 0.0
    return f_true


def _hand_force(
    hand: dict, i: int, point: np.ndarray, v_rel: np.ndarray, ref: np.ndarray
) -> np.ndarray:
    """The force (N, world frame) a pushing hand exerts at fine step ``i``.

    The hand follows the contact point's reference path (``ref``: where the point would be if
    the head tracked its reference exactly) and stands ``force/k`` further along ``u``; its
    spring presses by how far the hand is past the point, damped by the point's speed relative
    to the path (``v_rel``) along ``u``, and never pulls. On a head that tracks, that is the
    nominal force; a head that gives way is pushed ``k`` times its error less."""
    f = hand["force"][i]
    u = hand["u"]
    hand["at"] = ref + (f / hand["k"]) * u
    press = float((hand["at"] - point) @ u)
    if f <= 0.0 or press <= 0.0:
        return np.zeros(3)
    fn = hand["k"] * press - hand["c"] * float(v_rel @ u)
    return max(fn, 0.0) * u


def load_events(data: pd.DataFrame, scenario: ScenarioConfig) -> list[dict]:
    """Per payload of ``scenario``: how it is attached, when it was put on, and when it left
    the head before its ``t_off`` (``left_at``, s: a resting load that slid or fell off its
    support; None when it stayed), from the run's ``load*_on`` columns."""
    out = []
    for j, p in enumerate(scenario.fault.payloads):
        col = f"load{j + 1}_on"
        left = None
        if col in data:
            t, on = data["t"].to_numpy(), data[col].to_numpy() > 0.5
            active = (t >= p.t_on) & ((t < p.t_off) if p.t_off is not None else True)
            gone = np.flatnonzero(active & ~on)
            left = float(t[gone[0]]) if gone.size else None
        out.append(
            {"load": j + 1, "attach": p.attach, "mass_kg": p.mass, "t_on": p.t_on, "left_at": left}
        )
    return out


def run_on_mujoco(
    spec,
    scenario: ScenarioConfig,
    *,
    seed: int = 0,
    duration: float | None = None,
    compile=None,
):
    """The run of ``spec``'s controller on the MuJoCo head of its plant robot: a
    :class:`~tiago_ftc.sim.run.RunResult` like the compiled loop's, the limits judged on the
    same premises (the TS model's, evaluated on the true state).

    Parameters
    ----------
    spec : LoopSpec
        The controller and its designs (what the compiled loop is built from).
    compile : callable, optional
        ``SX function -> function`` evaluated natively (the pipeline's compile cache) for the
        controller's step: the same numbers as CasADi's virtual machine, a third faster per
        run without a load. None: the virtual machine.
    """
    import casadi as ca

    from tiago_ftc.control.controller import Controller, controller_function, measured_state
    from tiago_ftc.control.factory import scheduler_of
    from tiago_ftc.sim.closed_loop import spec_controller_block
    from tiago_ftc.sim.limits import run_limits
    from tiago_ftc.sim.run import RunResult, divergence_bounds

    t0 = time.perf_counter()
    block = spec_controller_block(spec)
    fn = controller_function(block)
    if compile is not None:
        fn = dataclasses.replace(fn, step=compile(fn.step))
    ctrl = Controller(fn)
    build = time.perf_counter() - t0
    robot = spec.plant_robot
    initial = None  # the observer starts where the head does (ClosedLoop.start)
    if starts_at_fit_centre(scenario, robot):
        q0 = initial_position(scenario, robot)
        initial = block.initial(measured_state(q0, scenario.initial_velocity))
    data, wall = simulate_mujoco(
        robot=robot, controller=ctrl, scenario=scenario, ts=spec.ts_model.ts, duration=duration,
        seed=seed, initial_state=initial,
    )  # fmt: skip
    q_max, v_max = divergence_bounds(robot)
    state = data[["theta1", "theta2", "dtheta1", "dtheta2"]].to_numpy()
    bad = ~np.all(np.isfinite(state), axis=1)
    bad |= np.any(np.abs(np.rad2deg(state[:, :2])) > q_max, axis=1)
    bad |= np.any(np.abs(state[:, 2:]) > v_max, axis=1)
    k = int(np.flatnonzero(bad)[0]) if bad.any() else None
    if k is not None:
        data = data.iloc[: k + 1].reset_index(drop=True)
    sched = scheduler_of(spec.ts_model)
    x = ca.SX.sym("x", 4)
    premises = ca.Function("z", [x], [sched.premises(x)]).map(len(data))
    x_true = data[["dtheta1", "dtheta2", "theta1", "theta2"]].to_numpy()
    z = np.asarray(premises(x_true.T)).T
    # the controller's own premises (of its state: θ̂̇1 and the measurements), as the compiled
    # loop logs them; the law's output from the filter's step (exact: the filter is linear)
    x_ctrl = data[["dtheta1_hat", "y_dtheta2", "y_theta1", "y_theta2"]].to_numpy()
    z_ctrl = np.asarray(premises(x_ctrl.T)).T
    for j in range(z_ctrl.shape[1]):
        data[f"z{j + 1}"] = z_ctrl[:, j]
    a, b = 1.0 - spec.psi * spec.ts_model.ts, spec.psi * spec.ts_model.ts
    for j in (1, 2):
        nxt = data.pop(f"tauf_next{j}")
        data[f"uf{j}"] = (
            (nxt - a * data[f"tauf{j}"]) / b if spec.controller.law == "pdc" else data[f"tau{j}"]
        )
    limits = run_limits(
        data,
        robot=robot,
        premise_values=z,
        premise_lower=np.asarray(sched.lower),
        premise_upper=np.asarray(sched.upper),
        premise_names=sched.names,
    )
    return RunResult(
        scenario=scenario.name,
        controller=spec.controller.name,
        data=data,
        diverged=k is not None,
        diverged_at=None if k is None else float(data.t.iloc[-1]),
        wall_time_s=wall,
        build_time_s=build,
        steps=len(data),
        seed=seed,
        backend="mujoco",
        limits=limits,
        loads=load_events(data, scenario) or None,
    )
