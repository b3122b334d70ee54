"""Robots from URDF (SPEC §15): a 2-DOF head chain read with ``yourdfpy`` into a RobotConfig.

What the loader assumes, and does:

* the two head joints are revolute (or continuous with limits given in the overrides); every
  other joint is locked at zero — its pose fixes the head's base frame and so the direction of
  gravity (−z of the URDF root, expressed in the base frame);
* the base frame is the pan joint's parent link; the pan body is the pan joint's child link with
  everything rigidly attached to it up to the tilt joint, the tilt body the tilt joint's child
  with everything rigidly attached below it (fixed joints and locked joints alike);
* rigidly attached links are lumped into their moving body: masses add, the COM is
  mass-weighted, inertias are rotated into the body frame and moved to the common COM by the
  parallel-axis theorem; a link without ``<inertial>`` is massless;
* joint angles are the URDF joint positions (same zero, same sign); limits and the torque limit
  default to the URDF's ``lower/upper/velocity/effort``;
* meshes, ``package://`` URIs, transmissions, ``<dynamics>`` and Gazebo tags are ignored.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
from pydantic import Field, ValidationError

from tiago_ftc.config.models import FaultPoint, JointLimits, RobotConfig, StrictModel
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


def _parse(path: Path):
    try:
        import yourdfpy
    except ImportError as exc:  # pragma: no cover - a declared dependency
        raise ConfigError(f"yourdfpy is needed to read URDF files: {exc}", file=str(path)) from None
    if not path.is_file():
        raise ConfigError("file not found (expected a URDF file)", file=str(path))
    # yourdfpy recovers from malformed XML by guessing; a robot model must not be guessed.
    import xml.etree.ElementTree as ET

    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as exc:
        raise ConfigError(f"URDF does not parse: {exc}", file=str(path)) from None
    if root.tag != "robot":
        raise ConfigError(
            f"URDF does not parse: the root element is <{root.tag}>, expected <robot>",
            file=str(path),
        )
    try:
        return yourdfpy.URDF.load(
            str(path),
            build_scene_graph=False,
            build_collision_scene_graph=False,
            load_meshes=False,
            load_collision_meshes=False,
        )
    except Exception as exc:  # noqa: BLE001 - any parser failure is the file's fault
        msg = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        raise ConfigError(f"URDF does not parse: {msg}", file=str(path)) from None


def _pick_joints(robot, path: Path, names: tuple[str, str] | None) -> tuple[Any, Any]:
    joints = {j.name: j for j in robot.robot.joints}
    movable = [j.name for j in robot.robot.joints if j.type in _MOVABLE]
    if names is None:
        if all(n in joints for n in HEAD_JOINTS):
            names = HEAD_JOINTS
        elif len(movable) == 2:
            names = (movable[0], movable[1])
        else:
            raise ConfigError(
                f"cannot tell the head joints: no {HEAD_JOINTS[0]}/{HEAD_JOINTS[1]} and "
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
        out.append(joints[n])
    return out[0], out[1]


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

    Raises
    ------
    ConfigError
        The file does not parse, a joint is missing or not revolute, a limit is missing, or a
        lumped body is not physical (its inertia is not positive definite) — file and element
        named.
    """
    path = Path(path)
    robot = _parse(path)
    pan, tilt = _pick_joints(robot, path, joints)
    ov = overrides or UrdfRobotFile(urdf=UrdfSource(path=str(path)))

    # The tilt joint must hang below the pan body; the path between is rigid (locked at zero).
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
    T_tilt = T_pan_to_tilt_parent @ _origin(tilt)  # tilt joint frame in the pan body frame

    stop = {tilt.name}
    pan_body = _lump(robot, _rigid_subtree(robot, pan.child, stop), pan.child, path)
    tilt_body = _lump(robot, _rigid_subtree(robot, tilt.child, set()), tilt.child, path)

    # Gravity: −z of the root, expressed in the base frame (pan's parent) with other joints at 0.
    if ov.gravity is not None:
        gravity = tuple(float(v) for v in ov.gravity)
    else:
        T_base = np.eye(4)
        for j in _path_to(robot, pan.parent):
            T_base = T_base @ _origin(j)
        g_base = T_base[:3, :3].T @ np.array([0.0, 0.0, -ov.g])
        gravity = tuple(float(v) for v in np.where(np.abs(g_base) < 1e-15, 0.0, g_base))

    def frame(T: np.ndarray, axis) -> dict:
        ax = np.asarray(axis if axis is not None else (1.0, 0.0, 0.0), float)
        return {
            "xyz": tuple(float(v) for v in T[:3, 3]),
            "rpy": _rpy_of(T[:3, :3]),
            "axis": tuple(float(v) for v in ax),
        }

    def limits(j, k: int) -> dict:
        if ov.limits is not None:
            return ov.limits[k].model_dump()
        lim = j.limit
        if lim is None or lim.lower is None or lim.upper is None or j.type == "continuous":
            raise ConfigError(
                f"joint {j.name!r} has no position limits; give them in a robot YAML 'limits:'",
                file=str(path),
                key_path=f"joint[{j.name}].limit",
            )
        if lim.velocity is None or lim.velocity <= 0:
            raise ConfigError(
                f"joint {j.name!r} has no velocity limit; give it in a robot YAML 'limits:'",
                file=str(path),
                key_path=f"joint[{j.name}].limit",
            )
        return {
            "position_deg": (float(np.rad2deg(lim.lower)), float(np.rad2deg(lim.upper))),
            "velocity": float(lim.velocity),
        }

    efforts = []
    for j in (pan, tilt):
        e = None if j.limit is None else j.limit.effort
        efforts.append(e)
    if ov.torque_limit is not None:
        torque = ov.torque_limit
    elif all(e is not None and e > 0 for e in efforts):
        torque = (float(efforts[0]), float(efforts[1]))
    else:
        raise ConfigError(
            "a head joint has no effort limit; give 'torque_limit' in a robot YAML",
            file=str(path),
            key_path="limit.effort",
        )
    data = {
        "name": name or ov.name or robot.robot.name or path.stem,
        "gravity": gravity,
        "torque_limit": torque,
        "joints": [
            {
                "name": pan.name,
                "frame": frame(_origin(pan), pan.axis),
                "link": pan_body,
                "limits": limits(pan, 0),
            },
            {
                "name": tilt.name,
                "frame": frame(T_tilt, tilt.axis),
                "link": tilt_body,
                "limits": limits(tilt, 1),
            },
        ],
        "source": f"urdf:{path.name}#{pan.name},{tilt.name}",
    }
    if ov.fault_point is not None:
        data["fault_point"] = ov.fault_point.model_dump()
    if ov.fault_axis is not None:
        data["fault_axis"] = ov.fault_axis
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
