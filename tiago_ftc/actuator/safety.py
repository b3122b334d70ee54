"""The safety supervisor of a hardware run: separate from the controller, always on.

Each sample :meth:`Supervisor.check` gets what was read (or that nothing valid was) and returns
the :class:`Stop` that ends the run, if any. The rules (docs/hardware.md): soft position limits,
a velocity limit, a current limit, the communication watchdog (consecutive failed samples, the
corrupt-reply rate over a window) and the servos' Alert bit / Hardware Error Status.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import numpy as np

from tiago_ftc.config.bus import BusConfig

__all__ = ["Stop", "Supervisor", "RULES"]

#: Every rule a stop can name.
RULES = (
    "position",
    "velocity",
    "current",
    "comm-loss",
    "corrupt-replies",
    "hardware-error",
    "controller-exception",
    "interrupted",
)


@dataclass(frozen=True)
class Stop:
    """Why a run stops: the rule, the joint (or None), the value, the limit and the sample."""

    rule: str
    sample: int
    joint: str | None = None
    value: float | None = None
    limit: float | None = None
    detail: str = ""

    def message(self) -> str:
        where = f" on {self.joint}" if self.joint else ""
        val = "" if self.value is None else f": {self.value:.4g}"
        lim = "" if self.limit is None else f" beyond {self.limit:.4g}"
        extra = f" ({self.detail})" if self.detail else ""
        return f"safety stop '{self.rule}'{where} at sample {self.sample}{val}{lim}{extra}"


class Supervisor:
    """The rules of ``bus`` over the samples of one run.

    Parameters
    ----------
    bus : BusConfig
    """

    def __init__(self, bus: BusConfig):
        self.bus = bus
        s = bus.safety
        self.failed_in_a_row = 0
        self.window: deque[tuple[int, int]] = deque(maxlen=s.corrupt_window)
        self._sums = [0, 0]  # reads and corrupt replies in the window, kept as it slides
        # per joint, in the units the samples come in (checked every 10 ms: nothing converted
        # there)
        self._joints = [
            (
                joint.name,
                *(float(v) for v in np.deg2rad(joint.soft_limits_deg)),
                s.current_margin * joint.current_limit_mA,
            )
            for joint in bus.joints
        ]

    def check(
        self,
        k: int,
        *,
        ok: bool,
        reads: int,
        corrupt: int,
        q: np.ndarray | None = None,
        qd: np.ndarray | None = None,
        current_mA: np.ndarray | None = None,
        errors: list[int] | None = None,
    ) -> Stop | None:
        """The stop sample ``k`` calls for, or None.

        Parameters
        ----------
        ok : bool
            A valid reading of every servo came back this sample.
        reads, corrupt : int
            Read attempts this sample and how many got a corrupt reply.
        q, qd : (2,) ndarray
            Joint positions (rad) and velocities (rad/s), when ``ok``.
        current_mA : (2,) ndarray
            Present Current, joint frame, mA.
        errors : list of int
            Each servo's status error byte (bit 7: Alert).
        """
        s = self.bus.safety
        if len(self.window) == self.window.maxlen:
            gone = self.window[0]
            self._sums[0] -= gone[0]
            self._sums[1] -= gone[1]
        self.window.append((reads, corrupt))
        self._sums[0] += reads
        self._sums[1] += corrupt
        n_reads, n_bad = self._sums
        if len(self.window) >= min(10, s.corrupt_window) and n_reads:
            if n_bad / n_reads > s.corrupt_rate:
                return Stop(
                    "corrupt-replies",
                    k,
                    value=n_bad / n_reads,
                    limit=s.corrupt_rate,
                    detail=f"{n_bad} of the last {n_reads} reads",
                )
        if not ok:
            self.failed_in_a_row += 1
            if self.failed_in_a_row >= s.comm_failures:
                return Stop(
                    "comm-loss",
                    k,
                    value=float(self.failed_in_a_row),
                    limit=float(s.comm_failures),
                    detail="consecutive samples without a valid reading",
                )
            return None
        self.failed_in_a_row = 0
        for j, (name, lo, hi, current_limit) in enumerate(self._joints):
            if errors is not None and errors[j] & 0x80:
                return Stop("hardware-error", k, name, detail="Alert bit set")
            if q is not None and not lo <= q[j] <= hi:
                lim = float(np.rad2deg(hi if q[j] > hi else lo))
                return Stop("position", k, name, float(np.rad2deg(q[j])), lim, "deg")
            if qd is not None and abs(qd[j]) > s.velocity_limit:
                return Stop("velocity", k, name, float(qd[j]), s.velocity_limit, "rad/s")
            if current_mA is not None and abs(current_mA[j]) > current_limit:
                return Stop("current", k, name, float(current_mA[j]), current_limit, "mA")
        return None
