"""Runs as MCAP files of ROS 2 messages, for Foxglove, PlotJuggler and ``ros2 bag info``.

Topics (docs/hardware.md): ``/joint_states`` (``sensor_msgs/msg/JointState``: positions,
velocities, efforts = the applied torque), ``/joint_reference`` (the same type: the desired
positions and velocities) and the controller's internals as ``std_msgs/msg/Float64MultiArray``
on their own topics (``/ftc/fault_estimate``, ``/ftc/pan_velocity_estimate``,
``/ftc/memberships``, ``/ftc/goal_current``, ``/ftc/cycle_time``). Written with the MCAP
libraries (``mcap``, ``mcap-ros2-support``), CDR-encoded with the message definitions embedded.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

__all__ = ["McapLog", "JOINT_STATE", "FLOAT64_MULTI_ARRAY", "TOPICS", "trace_to_mcap"]

_SEP = "=" * 80 + "\n"
_TIME = "MSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec\n"
_HEADER = "MSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id\n"

JOINT_STATE = "sensor_msgs/msg/JointState"
FLOAT64_MULTI_ARRAY = "std_msgs/msg/Float64MultiArray"

_DEFS = {
    JOINT_STATE: (
        "std_msgs/Header header\nstring[] name\nfloat64[] position\nfloat64[] velocity\n"
        "float64[] effort\n" + _SEP + _HEADER + _SEP + _TIME
    ),
    FLOAT64_MULTI_ARRAY: (
        "std_msgs/MultiArrayLayout layout\nfloat64[] data\n"
        + _SEP
        + "MSG: std_msgs/MultiArrayLayout\nstd_msgs/MultiArrayDimension[] dim\n"
        "uint32 data_offset\n"
        + _SEP
        + "MSG: std_msgs/MultiArrayDimension\nstring label\nuint32 size\nuint32 stride\n"
    ),
}

#: Topic → message type of every topic a run log carries.
TOPICS = {
    "/joint_states": JOINT_STATE,
    "/joint_reference": JOINT_STATE,
    "/ftc/fault_estimate": FLOAT64_MULTI_ARRAY,
    "/ftc/pan_velocity_estimate": FLOAT64_MULTI_ARRAY,
    "/ftc/memberships": FLOAT64_MULTI_ARRAY,
    "/ftc/goal_current": FLOAT64_MULTI_ARRAY,
    "/ftc/cycle_time": FLOAT64_MULTI_ARRAY,
    "/ftc/fault_true": FLOAT64_MULTI_ARRAY,
}


class McapLog:
    """An MCAP file being written; :meth:`close` finishes it (its summary and footer).

    Parameters
    ----------
    path : Path
    joints : list of str
        Joint names of the JointState messages.
    """

    def __init__(self, path: Path, joints: list[str]):
        from mcap_ros2.writer import Writer

        self.path = Path(path)
        self.joints = list(joints)
        self._file = open(self.path, "wb")  # noqa: SIM115 - closed by close()
        self._writer = Writer(output=self._file)
        self._schemas = {t: self._writer.register_msgdef(t, d) for t, d in _DEFS.items()}
        self.messages = 0

    def _write(self, topic: str, message: dict, t_ns: int) -> None:
        schema = self._schemas[TOPICS[topic]]
        self._writer.write_message(
            topic=topic, schema=schema, message=message, log_time=t_ns, publish_time=t_ns
        )
        self.messages += 1

    def joint_state(self, topic: str, t: float, position, velocity, effort=()) -> None:
        """A ``JointState`` on ``topic`` at run time ``t`` (s)."""
        ns = int(round(t * 1e9))
        self._write(
            topic,
            {
                "header": {"stamp": {"sec": ns // 10**9, "nanosec": ns % 10**9}, "frame_id": ""},
                "name": self.joints,
                "position": [float(v) for v in position],
                "velocity": [float(v) for v in velocity],
                "effort": [float(v) for v in effort],
            },
            ns,
        )

    def array(self, topic: str, t: float, values, labels: list[str] | None = None) -> None:
        """A ``Float64MultiArray`` on ``topic`` at run time ``t`` (s)."""
        data = [float(v) for v in np.ravel(values)]
        dims = [{"label": ",".join(labels or []), "size": len(data), "stride": len(data)}]
        self._write(
            topic,
            {"layout": {"dim": dims, "data_offset": 0}, "data": data},
            int(round(t * 1e9)),
        )

    def close(self) -> None:
        """Finish the file (idempotent)."""
        if self._file.closed:
            return
        self._writer.finish()
        self._file.close()


def trace_to_mcap(data, path: Path, joints: list[str]) -> Path:
    """A run's trace (the run store's columns, simulated or hardware) as an MCAP of the topics
    of :data:`TOPICS` the trace has: the same file ``hardware run`` writes, plus the true fault
    torques (``/ftc/fault_true``) where a simulation knows them.

    Parameters
    ----------
    data : pandas.DataFrame
        One row per sample: ``t``, ``theta1``, ``theta2``, … (rows without a reading skipped).
    path : Path
    joints : list of str
    """
    cols = set(data.columns)
    h_cols = sorted((c for c in cols if c[:1] == "h" and c[1:].isdigit()), key=lambda c: int(c[1:]))
    current = [c for c in ("current1_mA", "current2_mA") if c in cols]
    cycle = [c for c in ("read_s", "compute_s", "write_s") if c in cols]
    has_true = {"f1", "f2"} <= cols
    vel = ["dtheta1", "dtheta2"] if {"dtheta1", "dtheta2"} <= cols else None
    log = McapLog(path, joints)
    try:
        for row in data[data.theta1.notna()].itertuples(index=False):
            r = row._asdict()
            t = r["t"]
            v = [r[c] for c in vel] if vel else []
            log.joint_state(
                "/joint_states", t, (r["theta1"], r["theta2"]), v, (r["tau1"], r["tau2"])
            )
            log.joint_state(
                "/joint_reference", t, (r["theta1_des"], r["theta2_des"]),
                (r["dtheta1_des"], r["dtheta2_des"]),
            )  # fmt: skip
            log.array("/ftc/fault_estimate", t, (r["f1_hat"], r["f2_hat"]), joints)
            log.array("/ftc/pan_velocity_estimate", t, [r["dtheta1_hat"]])
            if h_cols:
                log.array("/ftc/memberships", t, [r[c] for c in h_cols])
            if len(current) == 2:
                log.array("/ftc/goal_current", t, [r[c] for c in current], joints)
            if cycle:
                log.array("/ftc/cycle_time", t, [r[c] for c in cycle], ["read", "compute", "write"])
            if has_true:
                log.array("/ftc/fault_true", t, (r["f1"], r["f2"]), joints)
    finally:
        log.close()
    return Path(path)
