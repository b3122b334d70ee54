"""Robots from URDF (docs/robots.md): a 2-DOF head chain read from the URDF's XML into a RobotConfig.

What the loader assumes, and does:

* the two head joints are revolute or continuous (a continuous one works over one turn unless
  the overrides give its limits); every
  other joint is locked at zero — its pose fixes the head's base frame and so the direction of
  gravity (−z of the URDF root, expressed in the base frame);
* the base frame is the pan joint's parent link; the pan body is the pan joint's child link with
  everything rigidly attached to it up to the tilt joint, the tilt body the tilt joint's child
  with everything rigidly attached below it (fixed joints and locked joints alike);
* rigidly attached links are lumped into their moving body: masses add, the COM is
  mass-weighted, inertias are rotated into the body frame and moved to the common COM by the
  parallel-axis theorem; a link without ``<inertial>`` is massless;
* joint angles are the URDF joint positions (same zero, same sign); limits and the torque limit
  default to the URDF's ``lower/upper/velocity/effort``; a velocity limit no head reaches (a
  placeholder such as ``velocity="100"``) becomes the speed that crosses the joint's range in 1 s;
* meshes, ``package://`` URIs, transmissions, ``<dynamics>`` and Gazebo tags are ignored.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from pydantic import Field, ValidationError

from tiago_ftc.config.models import FaultPoint, JointLimits, JointStops, RobotConfig, StrictModel
from tiago_ftc.errors import ConfigError

__all__ = ["UrdfSource", "UrdfRobotFile", "load_urdf_robot", "HEAD_JOINTS"]

#: The TIAGo convention, tried first when a bare URDF is given.
HEAD_JOINTS = ("head_1_joint", "head_2_joint")

_MOVABLE = ("revolute", "continuous", "prismatic", "planar", "floating")


class UrdfSource(StrictModel):
    """``urdf:`` of a robot YAML: the file and the two head joints (pan, tilt)."""

    path: str = Field(description="URDF file, relative to the YAML")
    joints: tuple[str, str] | None = Field(
        None, description="pan and tilt joint names (default head_1/head_2, else the only two)"
    )


class UrdfRobotFile(StrictModel):
    """A robot YAML that points at a URDF, with optional overrides of what the URDF says."""

    name: str | None = None
    urdf: UrdfSource
    torque_limit: float | tuple[float, float] | None = None
    servo: str | None = None  # the servo model of its joints (RobotConfig.servo)
    joint_stops: JointStops | None = Field(default_factory=JointStops)  # RobotConfig.joint_stops
    limits: tuple[JointLimits, JointLimits] | None = None
    fault_point: FaultPoint | None = None
    fault_axis: str | None = None
    gravity: tuple[float, float, float] | None = Field(
        None, description="gravity in the head's base frame, m/s² (default from the URDF root)"
    )
    g: float = Field(9.81, gt=0, description="|g| used when gravity is derived from the URDF")


def _rpy(rpy) -> np.ndarray:
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    return (
        np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
        @ np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
        @ np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    )


def _rpy_of(R: np.ndarray) -> tuple[float, float, float]:
    """Inverse of the URDF RPY (``Rz Ry Rx``), robust at the poles."""
    sp = -R[2, 0]
    p = float(np.arcsin(np.clip(sp, -1.0, 1.0)))
    if abs(sp) < 1 - 1e-12:
        r = float(np.arctan2(R[2, 1], R[2, 2]))
        y = float(np.arctan2(R[1, 0], R[0, 0]))
    else:  # gimbal lock: put everything into yaw
        r = 0.0
        y = float(np.arctan2(-R[0, 1], R[1, 1]))
    return r, p, y


def _origin(joint) -> np.ndarray:
    T = joint.origin
    return np.eye(4) if T is None else np.asarray(T, float)


@dataclass(frozen=True)
class _Limit:
    lower: float | None
    upper: float | None
    velocity: float | None
    effort: float | None


@dataclass(frozen=True)
class _Joint:
    name: str
    type: str
    parent: str
    child: str
    origin: np.ndarray  # (4, 4) parent link frame → joint frame
    axis: np.ndarray  # (3,) unit vector in the joint frame (zero: none given, a locked joint)
    limit: _Limit | None


@dataclass(frozen=True)
class _Inertial:
    mass: float
    origin: np.ndarray  # (4, 4) link frame → COM frame
    inertia: np.ndarray  # (3, 3) about the COM, in the COM frame


@dataclass(frozen=True)
class _Link:
    name: str
    inertial: _Inertial | None


@dataclass(frozen=True)
class _Model:
    name: str
    joints: list[_Joint]
    links: list[_Link]


@dataclass(frozen=True)
class _Urdf:
    robot: _Model


def _floats(el, attr: str, n: int, default: str, where: str, path: Path) -> np.ndarray:
    raw = (el.get(attr) if el is not None else None) or default
    try:
        v = np.array([float(x) for x in raw.split()], float)
    except ValueError:
        raise ConfigError(
            f"URDF does not parse: {attr}={raw!r} is not {n} numbers",
            file=str(path),
            key_path=where,
        ) from None
    if v.shape != (n,) or not np.all(np.isfinite(v)):
        raise ConfigError(
            f"URDF does not parse: {attr}={raw!r} is not {n} finite numbers",
            file=str(path),
            key_path=where,
        )
    return v


def _pose(el, where: str, path: Path) -> np.ndarray:
    """``<origin xyz rpy>`` → 4×4 (URDF: translate, then fixed-axis roll-pitch-yaw)."""
    T = np.eye(4)
    T[:3, :3] = _rpy(_floats(el, "rpy", 3, "0 0 0", where, path))
    T[:3, 3] = _floats(el, "xyz", 3, "0 0 0", where, path)
    return T


def _number(el, attr: str, where: str, path: Path, default: float | None = None) -> float | None:
    raw = el.get(attr) if el is not None else None
    if raw is None:
        return default
    try:
        return float(raw)
    except ValueError:
        raise ConfigError(
            f"URDF does not parse: {attr}={raw!r} is not a number", file=str(path), key_path=where
        ) from None


def _parse(path: Path) -> _Urdf:
    """Read the kinematic and inertial parts of a URDF with the standard library's XML parser.

    Strict where a lenient reader would guess: unparsable XML, a joint without a name, type,
    parent or child, and malformed numbers are errors naming the element.
    """
    import xml.etree.ElementTree as ET

    if not path.is_file():
        raise ConfigError("file not found (expected a URDF file)", file=str(path))
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as exc:
        raise ConfigError(f"URDF does not parse: {exc}", file=str(path)) from None
    if root.tag != "robot":
        raise ConfigError(
            f"URDF does not parse: the root element is <{root.tag}>, expected <robot>",
            file=str(path),
        )
    links = []
    for k, el in enumerate(root.findall("link")):
        name = el.get("name")
        if not name:
            raise ConfigError(
                "URDF does not parse: a <link> without a name",
                file=str(path),
                key_path=f"link #{k + 1}",
            )
        inertial = None
        ine = el.find("inertial")
        if ine is not None:
            where = f"link[{name}].inertial"
            mass = _number(ine.find("mass"), "value", f"{where}.mass", path, 0.0)
            i = ine.find("inertia")
            c = {
                a: _number(i, a, f"{where}.inertia", path, 0.0)
                for a in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")
            }
            inertia = np.array(
                [
                    [c["ixx"], c["ixy"], c["ixz"]],
                    [c["ixy"], c["iyy"], c["iyz"]],
                    [c["ixz"], c["iyz"], c["izz"]],
                ]
            )
            inertial = _Inertial(float(mass), _pose(ine.find("origin"), where, path), inertia)
        links.append(_Link(name, inertial))
    joints = []
    for k, el in enumerate(root.findall("joint")):
        name = el.get("name")
        where = f"joint[{name}]" if name else f"joint #{k + 1}"
        parent, child = el.find("parent"), el.find("child")
        missing = [
            what
            for what, ok in (
                ("name", bool(name)),
                ("type", bool(el.get("type"))),
                ("<parent link=…>", parent is not None and parent.get("link")),
                ("<child link=…>", child is not None and child.get("link")),
            )
            if not ok
        ]
        if missing:
            raise ConfigError(
                f"URDF does not parse: a <joint> without {', '.join(missing)}",
                file=str(path),
                key_path=where,
            )
        axis = _floats(el.find("axis"), "xyz", 3, "1 0 0", f"{where}.axis", path)
        n = float(np.linalg.norm(axis))
        if n == 0.0:
            # URDF ignores the axis of a fixed joint, and generated files often write
            # xyz="0 0 0" there; every other joint but the head's is locked at zero, where its
            # axis does not matter either. A head joint's is checked where it is picked.
            axis, n = np.zeros(3), 1.0
        lim_el = el.find("limit")
        limit = None
        if lim_el is not None:
            lw = f"{where}.limit"
            limit = _Limit(
                _number(lim_el, "lower", lw, path),
                _number(lim_el, "upper", lw, path),
                _number(lim_el, "velocity", lw, path),
                _number(lim_el, "effort", lw, path),
            )
        joints.append(
            _Joint(
                name,
                el.get("type"),
                parent.get("link"),
                child.get("link"),
                _pose(el.find("origin"), f"{where}.origin", path),
                axis / n,
                limit,
            )
        )
    return _Urdf(_Model(root.get("name") or "", joints, links))


def _pick_joints(robot, path: Path, names: tuple[str, str] | None) -> tuple[Any, Any]:
    joints = {j.name: j for j in robot.robot.joints}
    movable = [j.name for j in robot.robot.joints if j.type in _MOVABLE]
    if names is None:
        if all(n in joints for n in HEAD_JOINTS):
            names = HEAD_JOINTS
        elif len(movable) == 2:  # in the chain's order, whatever the file's
            a, b = movable
            deeper = a in [j.name for j in _path_to(robot, joints[b].child)]
            names = (a, b) if deeper else (b, a)
        elif (named := _head_by_name(robot, movable)) is not None:
            names = named
        else:
            raise ConfigError(
                f"cannot tell the head joints: no {HEAD_JOINTS[0]}/{HEAD_JOINTS[1]}, no "
                "head/neck joint pair named pan/yaw and tilt/pitch, no pan/tilt pair, and "
                f"{len(movable)} movable joints ({', '.join(movable) or 'none'}); name them with "
                "a robot YAML 'urdf: {path: ..., joints: [PAN, TILT]}'",
                file=str(path),
            )
    out = []
    for n in names:
        if n not in joints:
            raise ConfigError(
                f"no joint {n!r} (movable joints: {', '.join(movable) or 'none'})",
                file=str(path),
                key_path=f"joint[{n}]",
            )
        if joints[n].type not in ("revolute", "continuous"):
            raise ConfigError(
                f"joint {n!r} is {joints[n].type}, expected revolute",
                file=str(path),
                key_path=f"joint[{n}]",
            )
        if not np.any(joints[n].axis):
            raise ConfigError(
                f"URDF does not parse: head joint {n!r} has a zero axis",
                file=str(path),
                key_path=f"joint[{n}].axis",
            )
        out.append(joints[n])
    return out[0], out[1]


_YAW = re.compile(r"pan|yaw", re.IGNORECASE)
_PITCH = re.compile(r"tilt|pitch", re.IGNORECASE)
_HEAD = re.compile(r"head|neck", re.IGNORECASE)
_PAN_TILT = (re.compile(r"pan", re.IGNORECASE), re.compile(r"tilt", re.IGNORECASE))


def _head_by_name(robot, movable: list[str]) -> tuple[str, str] | None:
    """The head joints of a whole robot from their names, in the chain's order; None when no
    rule finds a pair (the caller says so). In turn:

    1. among the movable joints named head… or neck…, the first pan/yaw joint of the chain and
       the pitch/tilt joint nearest to it in the same chain (a descendant first): PR2's
       head_pan/head_tilt, NAO's HeadYaw/HeadPitch, Romeo's NeckYaw/NeckPitch (not HeadPitch,
       further down), iCub's neck_pitch/neck_yaw;
    2. the same with a pan and a tilt joint of any name: a pan–tilt unit on a mobile base
       (ptu_pan/ptu_tilt); arms say yaw and pitch, not pan and tilt;
    3. exactly two head/neck joints in one chain: Nextage's HEAD_JOINT0/HEAD_JOINT1.
    """
    joints = {j.name: j for j in robot.robot.joints}
    head = [n for n in movable if _HEAD.search(n)]

    def chain(name: str) -> list[str]:
        return [j.name for j in _path_to(robot, joints[name].child)]

    def pair(yaws: list[str], pitches: list[str]) -> tuple[str, str] | None:
        for yaw in sorted(yaws, key=lambda n: len(chain(n))):
            up = chain(yaw)
            related = [p for p in pitches if p != yaw and (yaw in chain(p) or p in up)]
            if not related:
                continue
            # the nearest in the chain, a descendant before an ancestor at the same distance
            best = min(related, key=lambda p: (abs(len(chain(p)) - len(up)), p in up))
            return (yaw, best) if yaw in chain(best) else (best, yaw)
        return None

    pan, tilt = _PAN_TILT
    found = pair(
        [n for n in head if _YAW.search(n)],
        [n for n in head if _PITCH.search(n) and not _YAW.search(n)],
    ) or pair(
        [n for n in movable if pan.search(n)],
        [n for n in movable if tilt.search(n) and not pan.search(n)],
    )
    if found is None and len(head) == 2:
        found = pair(head[:1], head[1:]) or pair(head[1:], head[:1])
    return found


def _path_to(robot, link: str) -> list:
    """Joints from the URDF root down to ``link`` (root first)."""
    parent_of = {j.child: j for j in robot.robot.joints}
    chain = []
    while link in parent_of:
        j = parent_of[link]
        chain.append(j)
        link = j.parent
    return chain[::-1]


def _rigid_subtree(robot, link: str, stop: set[str]) -> list[tuple[str, np.ndarray]]:
    """``(link, T_link_in_body)`` of ``link`` and everything below it, except through ``stop``.

    Every joint crossed is locked at zero (fixed joints and non-head movable joints alike).
    """
    children: dict[str, list] = {}
    for j in robot.robot.joints:
        children.setdefault(j.parent, []).append(j)
    out, todo = [], [(link, np.eye(4))]
    while todo:
        name, T = todo.pop()
        out.append((name, T))
        for j in children.get(name, []):
            if j.name in stop:
                continue
            todo.append((j.child, T @ _origin(j)))
    return out


def _lump(robot, members: list[tuple[str, np.ndarray]], body: str, path: Path) -> dict:
    """Mass, COM and inertia (about the COM, body frame) of rigidly attached links."""
    links = {lk.name: lk for lk in robot.robot.links}
    parts = []
    for name, T in members:
        lk = links.get(name)
        if lk is None or lk.inertial is None or lk.inertial.mass is None:
            continue  # massless frame
        m = float(lk.inertial.mass)
        if m < 0:
            raise ConfigError(f"link {name!r} has a negative mass", file=str(path))
        if m == 0:
            continue
        Ti = T @ (np.eye(4) if lk.inertial.origin is None else np.asarray(lk.inertial.origin))
        I = np.asarray(lk.inertial.inertia, float)
        R = Ti[:3, :3]
        parts.append((m, Ti[:3, 3], R @ I @ R.T))
    if not parts:
        return {"name": body, "mass": 0.0, "com": (0.0, 0.0, 0.0), "inertia": None}
    M = sum(m for m, _, _ in parts)
    com = sum(m * p for m, p, _ in parts) / M
    I = np.zeros((3, 3))
    for m, p, Ic in parts:
        d = p - com
        I += Ic + m * (float(d @ d) * np.eye(3) - np.outer(d, d))
    I = 0.5 * (I + I.T)
    return {
        "name": body,
        "mass": M,
        "com": tuple(float(v) for v in com),
        "inertia": {
            "ixx": float(I[0, 0]),
            "iyy": float(I[1, 1]),
            "izz": float(I[2, 2]),
            "ixy": float(I[0, 1]),
            "ixz": float(I[0, 2]),
            "iyz": float(I[1, 2]),
        },
    }


def load_urdf_robot(
    path: str | Path,
    *,
    joints: tuple[str, str] | None = None,
    overrides: UrdfRobotFile | None = None,
    name: str | None = None,
    notes: list[str] | None = None,
) -> RobotConfig:
    """A :class:`RobotConfig` of the 2-DOF head in a URDF (module docstring: what is assumed).

    Parameters
    ----------
    path : str or Path
        The URDF file.
    joints : (pan, tilt), optional
        Head joint names; default ``head_1_joint``/``head_2_joint``, else the only two movable.
    overrides : UrdfRobotFile, optional
        Values that replace what the URDF says (limits, torque limit, fault point, gravity).
    name : str, optional
        Robot name (default the URDF's).
    notes : list of str, optional
        Receives a sentence for every value the loader chose in place of the URDF's (a
        continuous joint's range, a placeholder velocity limit).

    Raises
    ------
    ConfigError
        The file does not parse, a joint is missing or not revolute, a limit is missing, or a
        lumped body is not physical (its inertia is not positive definite) — file and element
        named.
    """
    path = Path(path)
    notes = [] if notes is None else notes
    robot = _parse(path)
    pan, tilt = _pick_joints(robot, path, joints)
    ov = overrides or UrdfRobotFile(urdf=UrdfSource(path=str(path)))
    _check_limits(pan, tilt, ov, path)  # every missing limit at once, before the lumping
    pan_body = _lump(robot, _rigid_subtree(robot, pan.child, {tilt.name}), pan.child, path)
    tilt_body = _lump(robot, _rigid_subtree(robot, tilt.child, set()), tilt.child, path)
    data = {
        "name": name or ov.name or robot.robot.name or path.stem,
        "gravity": _gravity(robot, pan, ov),
        "torque_limit": _torque_limit(pan, tilt, ov, notes),
        "joints": [
            {
                "name": pan.name,
                "frame": _frame(_origin(pan), pan.axis),
                "link": pan_body,
                "limits": _joint_limits(pan, 0, ov, notes),
            },
            {
                "name": tilt.name,
                "frame": _frame(_tilt_frame(robot, pan, tilt, path), tilt.axis),
                "link": tilt_body,
                "limits": _joint_limits(tilt, 1, ov, notes),
            },
        ],
        "source": f"urdf:{path.name}#{pan.name},{tilt.name}",
    }
    if ov.fault_point is not None:
        data["fault_point"] = ov.fault_point.model_dump()
    if ov.fault_axis is not None:
        data["fault_axis"] = ov.fault_axis
    if ov.servo is not None:
        data["servo"] = ov.servo
    data["joint_stops"] = None if ov.joint_stops is None else ov.joint_stops.model_dump()
    try:
        return RobotConfig.model_validate(data)
    except ValidationError as exc:
        err = exc.errors()[0]
        loc = ".".join(str(p) for p in err["loc"])
        where = loc
        if loc.startswith("joints.0"):
            where = f"link[{pan.child}] (lumped){loc[len('joints.0') :]}"
        elif loc.startswith("joints.1"):
            where = f"link[{tilt.child}] (lumped){loc[len('joints.1') :]}"
        raise ConfigError(
            err["msg"].removeprefix("Value error, "), file=str(path), key_path=where
        ) from None


def _tilt_frame(robot, pan, tilt, path: Path) -> np.ndarray:
    """The tilt joint's frame in the pan body's frame (4×4). The tilt joint must hang below
    the pan body; the path between is rigid (locked at zero)."""
    tilt_path = _path_to(robot, tilt.parent)
    names_on_path = [j.name for j in tilt_path]
    if pan.name not in names_on_path and tilt.parent != pan.child:
        raise ConfigError(
            f"joint {tilt.name!r} is not below joint {pan.name!r}: not a pan–tilt chain",
            file=str(path),
            key_path=f"joint[{tilt.name}]",
        )
    T_pan_to_tilt_parent = np.eye(4)
    if tilt.parent != pan.child:
        below = names_on_path[names_on_path.index(pan.name) + 1 :]
        for j in tilt_path:
            if j.name in below:
                T_pan_to_tilt_parent = T_pan_to_tilt_parent @ _origin(j)
    return T_pan_to_tilt_parent @ _origin(tilt)


def _gravity(robot, pan, ov: UrdfRobotFile) -> tuple[float, float, float]:
    """Gravity, m/s²: −z of the root expressed in the base frame (pan's parent) with the
    other joints at 0, unless the robot file gives it."""
    if ov.gravity is not None:
        return tuple(float(v) for v in ov.gravity)
    T_base = np.eye(4)
    for j in _path_to(robot, pan.parent):
        T_base = T_base @ _origin(j)
    g_base = T_base[:3, :3].T @ np.array([0.0, 0.0, -ov.g])
    return tuple(float(v) for v in np.where(np.abs(g_base) < 1e-15, 0.0, g_base))


def _frame(T: np.ndarray, axis) -> dict:
    """A joint frame of :class:`RobotConfig` from its 4×4 transform and axis (URDF: x)."""
    ax = np.asarray(axis if axis is not None else (1.0, 0.0, 0.0), float)
    return {
        "xyz": tuple(float(v) for v in T[:3, 3]),
        "rpy": _rpy_of(T[:3, :3]),
        "axis": tuple(float(v) for v in ax),
    }


def _missing_limits(j, ov: UrdfRobotFile) -> list[str]:
    """The limits of head joint ``j`` that neither the URDF nor the robot file gives."""
    lim = j.limit
    out = []
    if ov.limits is None:
        if j.type != "continuous" and (lim is None or lim.lower is None or lim.upper is None):
            out.append(f"joint {j.name!r}: position limits (<limit lower= upper=>)")
        if lim is None or lim.velocity is None:
            out.append(f"joint {j.name!r}: velocity limit (<limit velocity=>)")
    if ov.torque_limit is None and (lim is None or lim.effort is None):
        out.append(f"joint {j.name!r}: effort limit (<limit effort=>)")
    return out


def _check_limits(pan, tilt, ov: UrdfRobotFile, path: Path) -> None:
    """Every limit the head needs and the URDF lacks, reported in one error (exit 2)."""
    missing = _missing_limits(pan, ov) + _missing_limits(tilt, ov)
    if missing:
        raise ConfigError(
            "the URDF lacks " + "; ".join(missing) + " — give them in a robot YAML beside it "
            "(urdf: {path: ...}, with 'limits:' per joint and 'torque_limit:'; docs/robots.md)",
            file=str(path),
            key_path="limit",
        )


#: A head joint's URDF velocity limit above this, rad/s (two turns a second; the fastest head
#: joints shipped reach 8.3 rad/s), or not positive, is read as a placeholder (``velocity="100"``
#: as in iCub's URDF): it bounds the Coriolis premises and the Bryson weights, and a bound no
#: head reaches widens them until no strip verifies.
PLACEHOLDER_VELOCITY = 4.0 * np.pi
#: A placeholder velocity limit is replaced by the speed that crosses the joint's range in this
#: time, s (TIAGo's pan: 2.6 rad in 0.87 s at its 3 rad/s; PR2's 5.9 rad in 0.98 s).
RANGE_CROSSING_TIME = 1.0
#: The operating range of a continuous head joint, deg: one turn, centred on its zero.
CONTINUOUS_RANGE_DEG = (-180.0, 180.0)


def _joint_limits(j, k: int, ov: UrdfRobotFile, notes: list[str]) -> dict:
    """Position (deg) and velocity (rad/s) limits of head joint ``k``: the robot file's, else
    the URDF's (:func:`_check_limits` has made sure they are there). A continuous joint works
    over :data:`CONTINUOUS_RANGE_DEG`; a placeholder velocity limit (:data:`PLACEHOLDER_VELOCITY`)
    is replaced by the range over :data:`RANGE_CROSSING_TIME`. Each replacement is said in
    ``notes``."""
    if ov.limits is not None:
        return ov.limits[k].model_dump()
    lim = j.limit
    if j.type == "continuous":
        lo, hi = CONTINUOUS_RANGE_DEG
        notes.append(
            f"joint {j.name!r} is continuous: it works over {lo:g}..{hi:g} deg (give 'limits:' in "
            "a robot YAML for another range)"
        )
    else:
        lo, hi = float(np.rad2deg(lim.lower)), float(np.rad2deg(lim.upper))
    velocity = float(lim.velocity)
    if not 0.0 < velocity <= PLACEHOLDER_VELOCITY:
        crossing = float(np.deg2rad(hi - lo)) / RANGE_CROSSING_TIME
        used = float(min(max(crossing, 0.1), PLACEHOLDER_VELOCITY))
        why = "not positive" if velocity <= 0 else f"over {PLACEHOLDER_VELOCITY:.3g} rad/s"
        notes.append(
            f"joint {j.name!r}: velocity limit {velocity:g} rad/s is {why}, read as a URDF "
            f"placeholder; the head works with {used:.3g} rad/s, its range in "
            f"{RANGE_CROSSING_TIME:g} s (give 'limits:' in a robot YAML to set it)"
        )
        velocity = used
    return {"position_deg": (lo, hi), "velocity": velocity}


#: The torque limit of a head joint whose URDF effort is not positive (``effort="0"``, as
#: exporters write by default), N·m: no head's, so the plant is not saturated, and a derived
#: synthesis reads it as a placeholder and works with a multiple of the joint's need
#: (:func:`tiago_ftc.synthesis.defaults.usable_torque_limits`), as it does with 100 N·m.
UNKNOWN_EFFORT = 1000.0


def _torque_limit(pan, tilt, ov: UrdfRobotFile, notes: list[str]) -> tuple[float, float]:
    """Per-joint torque limit, N·m: the robot file's, else both joints' URDF effort (present:
    :func:`_check_limits`); a non-positive one is :data:`UNKNOWN_EFFORT`, said in ``notes``."""
    if ov.torque_limit is not None:
        return ov.torque_limit
    out = []
    for j in (pan, tilt):
        effort = float(j.limit.effort)
        if effort <= 0.0:
            notes.append(
                f"joint {j.name!r}: effort limit {effort:g} N·m is not positive, read as a URDF "
                f"placeholder; the plant works unsaturated ({UNKNOWN_EFFORT:g} N·m) and a "
                "derived synthesis with a multiple of the joint's need (give 'torque_limit' in a "
                "robot YAML to set it)"
            )
            effort = UNKNOWN_EFFORT
        out.append(effort)
    return (out[0], out[1])
