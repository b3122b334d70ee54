"""Named layout of the closed loop's state, per-sample input and log vectors.

One :class:`LoopLayout` is sized from the designs of a loop (observer and estimator states,
number of premises and rules, RK4 sub-steps). The input builder, the loop, the log columns and
the tests all take their slices from it, so no offset is spelled twice.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import casadi as ca
import numpy as np

from tiago_ftc.control.controller import join, split

__all__ = ["LoopLayout", "column_unit"]

#: Units of the logged signals (SI), by log block; see :func:`column_unit`.
LOG_UNITS = {
    "t": "s",
    "q": "rad",
    "qd": "rad/s",
    "theta_des": "rad",
    "dtheta_des": "rad/s",
    "dtheta1_hat": "rad/s",
    "tau": "N·m",
    "f": "N·m",
    "f_hat": "N·m",
    "xI": "rad",  # the summed position error, times the integral gain κ (1 or Ts s)
    "tauf": "N·m",
    "u_f": "N·m",
    "z": "premise (see `tiago-ftc model`)",
    "h": "1",
    "x_hat": ("rad/s", "rad/s", "rad", "rad"),
    "force": "N",
    "phi": "rad",
    "y_meas": ("rad/s", "rad", "rad"),
    "tau_cmd": "N·m",
    "current": "mA",
    "tau_servo": "N·m",
}


def column_unit(column: str) -> str:
    """The unit of a trace column (``""`` for a column that is no logged signal)."""
    if column == "t":
        return LOG_UNITS["t"]
    # every layout names its columns the same way; the largest one names them all
    largest = LoopLayout(
        (), n_premises=5, n_rules=32, substeps=1, with_hardware=True, with_actuator=True
    )
    for block, names in largest.log_blocks:
        if column in names:
            unit = LOG_UNITS[block]
            return unit if isinstance(unit, str) else unit[names.index(column)]
    return ""


@dataclass(frozen=True)
class LoopLayout:
    """Slices of the loop vectors.

    State ``s``: the loop's blocks' named parts, in order (``state_blocks``, from the blocks:
    :func:`~tiago_ftc.sim.closed_loop.loop_blocks`): ``qd (2), q (2)`` of the plant, ``xI (2),
    tauf (2), observer, estimator`` of the controller, ``sensor`` and ``delay`` of the hardware
    chain (empty without it). Input ``u`` per sample: ``theta_des (2), dtheta_des (2), force (1),
    phi (1), force_lateral (2s+1), force_vertical (2s+1), noise (3), mismatch (3)``: the force's
    magnitude and orientation at the sample (for the log), its two non-zero base-frame
    components at the RK4 stage times (:func:`~tiago_ftc.model.dynamics.force_components`:
    the orientation's sine and cosine are taken once per run outside the loop, not 2s+1 times
    per sample inside it), measurement noise on ``[θ̇2, θ1, θ2]``, relative plant errors
    ``[m2, L, I]``.

    Parameters
    ----------
    state_blocks : tuple of (name, size)
        The state's named parts in vector order.
    n_premises, n_rules : int
        Of the TS model (sizes of the logged ``z`` and ``h``).
    substeps : int
        RK4 sub-steps per sample.
    fault_axis : {"x", "y"}
        The simulated robot's fault axis: which base-frame components the force inputs are.
    """

    state_blocks: tuple[tuple[str, int], ...]
    n_premises: int
    n_rules: int
    substeps: int
    with_hardware: bool = False  # log the measured y and the commanded torque too
    with_actuator: bool = False  # servo in the loop: friction-scale input, current/torque log
    fault_axis: str = "x"

    @property
    def n_stage(self) -> int:
        """Stage times per sample at which the force is given (2·substeps + 1)."""
        return 2 * self.substeps + 1

    @classmethod
    def of(cls, state_blocks, spec, *, n_premises: int) -> LoopLayout:
        """The layout of a loop spec's (:class:`~tiago_ftc.sim.closed_loop.LoopSpec`) loop
        whose blocks have ``state_blocks``."""
        hw = spec.hardware
        return cls(
            state_blocks=tuple(state_blocks),
            n_premises=n_premises,
            n_rules=spec.ts_model.n_rules,
            substeps=spec.substeps,
            with_hardware=hw is not None,
            with_actuator=hw is not None and hw.actuator is not None,
            fault_axis=spec.plant_robot.fault_axis,
        )

    @cached_property
    def input_blocks(self) -> tuple[tuple[str, int], ...]:
        return (
            ("theta_des", 2),
            ("dtheta_des", 2),
            ("force", 1),
            ("phi", 1),
            ("force_lateral", self.n_stage),
            ("force_vertical", self.n_stage),
            ("noise", 3),
            ("mismatch", 3),
        ) + ((("friction_scale", 1),) if self.with_actuator else ())

    @cached_property
    def log_blocks(self) -> tuple[tuple[str, tuple[str, ...]], ...]:
        """Logged signals and their CSV columns, in column order (SI units)."""
        return (
            (
                ("q", ("theta1", "theta2")),
                ("qd", ("dtheta1", "dtheta2")),
                ("theta_des", ("theta1_des", "theta2_des")),
                ("dtheta_des", ("dtheta1_des", "dtheta2_des")),
                ("dtheta1_hat", ("dtheta1_hat",)),
                ("tau", ("tau1", "tau2")),
                ("f", ("f1", "f2")),
                ("f_hat", ("f1_hat", "f2_hat")),
                ("xI", ("xI1", "xI2")),
                ("tauf", ("tauf1", "tauf2")),
                ("u_f", ("uf1", "uf2")),
                ("z", tuple(f"z{i + 1}" for i in range(self.n_premises))),
                ("h", tuple(f"h{i + 1}" for i in range(self.n_rules))),
                ("x_hat", ("xhat1", "xhat2", "xhat3", "xhat4")),
                ("force", ("force",)),
                ("phi", ("phi",)),
            )
            + (
                (
                    ("y_meas", ("y_dtheta2", "y_theta1", "y_theta2")),
                    ("tau_cmd", ("tau1_cmd", "tau2_cmd")),
                )
                if self.with_hardware
                else ()
            )
            + (
                (
                    ("current", ("current1_mA", "current2_mA")),
                    ("tau_servo", ("tau1_servo", "tau2_servo")),
                )
                if self.with_actuator
                else ()
            )
        )

    @staticmethod
    def _slices(blocks) -> dict[str, slice]:
        out, k = {}, 0
        for name, n in blocks:
            n = n if isinstance(n, int) else len(n)
            out[name] = slice(k, k + n)
            k += n
        return out

    @cached_property
    def state(self) -> dict[str, slice]:
        """Name → slice of the state vector."""
        return self._slices(self.state_blocks)

    @cached_property
    def inputs(self) -> dict[str, slice]:
        """Name → slice of the per-sample input vector."""
        return self._slices(self.input_blocks)

    @cached_property
    def log(self) -> dict[str, slice]:
        """Signal name → slice of the log vector (and of the CSV columns after ``t``)."""
        return self._slices(self.log_blocks)

    @cached_property
    def log_columns(self) -> list[str]:
        """CSV column names of the log, in order."""
        return [c for _, cols in self.log_blocks for c in cols]

    @property
    def n_state(self) -> int:
        return sum(n for _, n in self.state_blocks)

    @property
    def n_input(self) -> int:
        return sum(n for _, n in self.input_blocks)

    @property
    def n_log(self) -> int:
        return len(self.log_columns)

    def split_state(self, s: ca.SX) -> dict[str, ca.SX]:
        """Symbolic state → named parts."""
        return split(s, self.state_blocks)

    def split_input(self, u: ca.SX) -> dict[str, ca.SX]:
        """Symbolic input → named parts."""
        return {k: u[sl] for k, sl in self.inputs.items()}

    def join_state(self, parts: dict[str, ca.SX]) -> ca.SX:
        """Named parts → state vector (every block present, each of its size)."""
        return join(parts, self.state_blocks)

    def join_log(self, signals: dict[str, ca.SX]) -> ca.SX:
        """Named signals → log vector; checks every block's size."""
        parts = []
        for k, cols in self.log_blocks:
            v = signals[k]
            if v.shape[0] != len(cols):
                raise ValueError(f"log signal {k!r} has {v.shape[0]} rows, expected {len(cols)}")
            parts.append(v)
        return ca.vertcat(*parts)

    def pack_inputs(self, out: np.ndarray | None = None, **parts: np.ndarray) -> np.ndarray:
        """Per-sample input array ``(N, n_input)`` from named ``(N, size)`` arrays.

        ``out`` (N, n_input), if given, is filled and returned (a batch writes every run's
        inputs straight into its slice of one array).
        """
        missing = [k for k, _ in self.input_blocks if k not in parts]
        if missing:
            raise ValueError(f"missing loop inputs: {', '.join(missing)}")
        cols = []
        for k, n in self.input_blocks:
            a = np.asarray(parts[k], float)
            a = a.reshape(len(a), -1)
            if a.shape[1] != n:
                raise ValueError(f"loop input {k!r} has {a.shape[1]} columns, expected {n}")
            cols.append(a)
        if out is None:
            return np.hstack(cols)
        # one concatenation straight into ``out`` (no temporary to copy): block-by-block writes
        # into its strided columns cost ten times more
        return np.concatenate(cols, axis=1, out=out)
