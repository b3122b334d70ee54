"""Many runs of one loop in one compiled call: the engine of sweeps (docs/performance.md).

A sweep needs a handful of numbers per run, not its trace. :func:`simulate_batch` builds the
per-sample inputs of every run (by parts: the loop's driver assembles them), simulates them
all through the loop's batch driver (one C call for the whole batch), which stops a run where
it diverges, and returns the signals the caller's metrics need as ``(R, N)`` arrays; the
metrics are the single-run functions applied run by run (:mod:`tiago_ftc.evaluate.batch`).
No DataFrame is built. Pure: nothing here reads or writes files.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from tiago_ftc.config.models import RobotConfig
from tiago_ftc.config.scenario import ScenarioConfig
from tiago_ftc.model.dynamics import force_components
from tiago_ftc.sim.closed_loop import ClosedLoop, DivergenceRule
from tiago_ftc.sim.recipe import (
    CONSTANT,
    NEGATED_PRODUCT,
    PER_SAMPLE,
    PRODUCT,
    SHARED,
    BatchInputs,
)
from tiago_ftc.sim.run import (
    check_friction_scale,
    divergence_bounds,
    input_parts,
    reference_identity,
)
from tiago_ftc.sim.scenario import constant_fault_angle

__all__ = [
    "BatchInputs",
    "BatchResult",
    "batch_inputs",
    "divergence_rules",
    "simulate_batch",
]


@dataclass(frozen=True)
class BatchResult:
    """R runs of N samples through one loop.

    Attributes
    ----------
    t : (N,) ndarray
        Sample times, s.
    signals : dict of str to (R, N) ndarray
        The kept signals (SI units) up to each run's last valid sample, NaN after it.
    n_valid : (R,) int ndarray
        Samples of each run up to and including its divergence (N when it did not diverge):
        the part a single run's table would hold.
    wall_time_s : float
        The compiled call alone, s.
    input_time_s : float
        Building the inputs of every run, s.
    """

    t: np.ndarray
    signals: dict[str, np.ndarray]
    n_valid: np.ndarray
    wall_time_s: float
    input_time_s: float

    @property
    def runs(self) -> int:
        return int(self.n_valid.size)

    @property
    def diverged(self) -> np.ndarray:
        """(R,) bool."""
        return self.n_valid < self.t.size


# Over 100 lines on purpose: a batch's inputs built by parts in one pass, writing each run's
# own signals straight into its place in the shared arrays.
def batch_inputs(
    loop: ClosedLoop,
    scenarios: list[ScenarioConfig],
    *,
    robot: RobotConfig,
    seeds: list[int] | None = None,
    duration: float | None = None,
    workspace: dict | None = None,
) -> BatchInputs:
    """The per-sample inputs of every run of a batch, by parts (:mod:`tiago_ftc.sim.recipe`).

    Each run's own signals are its fault magnitude at the RK4 stage times and its noise draws
    (with its reference when the runs' references differ, and the force components when its
    orientation varies); the reference shared by every run is stored once, and the
    orientation's sine and cosine, the noise levels, the mismatch and the friction scale are
    per-run constants. Expanded, they are :func:`~tiago_ftc.sim.run.scenario_inputs` of each
    run, bit for bit. They depend on the loop only through its input layout, so loops that
    share it share them. With ``workspace`` (a dict the caller keeps) the per-sample array is
    reused from call to call: it is valid until the next call with the same workspace.
    """
    seeds = [0] * len(scenarios) if seeds is None else list(seeds)
    if len(seeds) != len(scenarios):
        raise ValueError(f"{len(seeds)} seeds for {len(scenarios)} scenarios")
    layout = loop.layout
    lengths = {
        int(round((sc.duration if duration is None else duration) / loop.ts)) for sc in scenarios
    }
    if len(lengths) != 1:
        raise ValueError(
            f"the runs of a batch must have the same length, got {sorted(lengths)} samples"
        )
    if 0 in lengths:
        raise ValueError("the runs of a batch are shorter than one sample")
    # The columns follow from the scenarios alone (the runs' length, sub-steps and robot are
    # common), so each run's magnitudes can be written straight into their place.
    # equal models compare field by field (a recorded reference's lists in C), cheaper than
    # their JSON; the shared key is then formed once for the batch
    same_reference = all(sc.reference == scenarios[0].reference for sc in scenarios[1:])
    reference_key = reference_identity(scenarios[0], robot) if same_reference else None
    constant_phi = all(constant_fault_angle(sc.fault) is not None for sc in scenarios)
    S = layout.n_stage
    # each run's own per-sample signals, then its constants: name → columns
    own = _Columns()
    if not same_reference:
        own.add("theta_des", 2).add("dtheta_des", 2)
    own.add("magnitude", S)
    if not constant_phi:
        own.add("phi", 1).add("force_lateral", S).add("force_vertical", S)
    own.add("normals", 3)
    const = _Columns()
    if constant_phi:
        const.add("phi", 1).add("sin", 1).add("cos", 1)
    const.add("sigma", 3).add("mismatch", 3)
    if "friction_scale" in layout.inputs:
        const.add("friction_scale", 1)
    R, N = len(scenarios), lengths.pop()
    P = _buffer(workspace, "per-sample", (R, N, own.width))
    C = np.empty((R, const.width))
    shared: dict = {}
    first = None
    for r, (sc, seed) in enumerate(zip(scenarios, seeds, strict=True)):
        Pr, Cr = P[r], C[r]
        p = input_parts(
            sc,
            layout,
            loop.ts,
            seed,
            duration,
            robot,
            shared,
            magnitude_out=Pr[:, own["magnitude"]],
            reference_key=reference_key,
        )
        first = p if first is None else first
        if not same_reference:
            Pr[:, own["theta_des"]] = p.theta_des
            Pr[:, own["dtheta_des"]] = p.dtheta_des
        Pr[:, own["normals"]] = p.normals
        if constant_phi:
            # the one sine and cosine force_components takes of a constant orientation
            phi = np.asarray(p.phi, float)
            Cr[const["phi"]] = phi
            Cr[const["sin"]] = np.sin(phi)
            Cr[const["cos"]] = np.cos(phi)
        else:
            phis = p.phi if p.phis is None else p.phis
            lateral, vertical = force_components(p.magnitude, phis, layout.fault_axis)
            Pr[:, own["phi"].start] = p.phi if p.phis is None else p.phis[:, 0]
            Pr[:, own["force_lateral"]] = lateral
            Pr[:, own["force_vertical"]] = vertical
        Cr[const["sigma"]] = p.sigma
        Cr[const["mismatch"]] = p.mismatch
        if "friction_scale" in const:
            Cr[const["friction_scale"]] = p.friction_scale
    if same_reference:
        common = _Columns().add("theta_des", 2).add("dtheta_des", 2)
        G = np.ascontiguousarray(np.hstack([first.theta_des, first.dtheta_des]))
    else:
        common, G = _Columns(), np.empty((N, 0))
    recipe = _recipe(layout, common, own, const)
    return BatchInputs(t=first.t, recipe=recipe, shared=G, per_sample=P, per_run=C)


class _Columns:
    """Consecutive named column ranges of one array."""

    def __init__(self) -> None:
        self._slices: dict[str, slice] = {}
        self.width = 0

    def add(self, name: str, width: int) -> _Columns:
        self._slices[name] = slice(self.width, self.width + width)
        self.width += width
        return self

    def __contains__(self, name: str) -> bool:
        return name in self._slices

    def __getitem__(self, name: str) -> slice:
        return self._slices[name]


def _recipe(layout, common: _Columns, own: _Columns, const: _Columns) -> np.ndarray:
    """``(kind, a, b)`` of every loop input entry (:mod:`tiago_ftc.sim.recipe`): each is what
    :func:`~tiago_ftc.sim.run.scenario_inputs` packs there, with the same operations."""
    rows: list[tuple[int, int, int]] = []
    for name, width in layout.input_blocks:
        for i in range(width):
            if name in common:
                rows.append((SHARED, common[name].start + i, 0))
            elif name in own:
                rows.append((PER_SAMPLE, own[name].start + i, 0))
            elif name == "force":  # |F| at the sample: the first stage time's
                rows.append((PER_SAMPLE, own["magnitude"].start, 0))
            elif name == "force_lateral":  # |F|·sin φ, negated on the y fault axis
                kind = PRODUCT if layout.fault_axis == "x" else NEGATED_PRODUCT
                rows.append((kind, own["magnitude"].start + i, const["sin"].start))
            elif name == "force_vertical":  # −(|F|·cos φ)
                rows.append((NEGATED_PRODUCT, own["magnitude"].start + i, const["cos"].start))
            elif name == "noise":
                rows.append((PRODUCT, own["normals"].start + i, const["sigma"].start + i))
            else:  # phi, mismatch, friction_scale: the run's constants
                rows.append((CONSTANT, const[name].start + i, 0))
    return np.array(rows, dtype=np.int64)


def _buffer(workspace: dict | None, name: str, shape: tuple[int, ...]) -> np.ndarray:
    """An uninitialised array, reused from ``workspace`` when one of that shape is there.

    A worker that runs shard after shard keeps its buffers: fresh tens of megabytes per shard
    cost more in page faults than the metrics do.
    """
    if workspace is None:
        return np.empty(shape)
    key = (name, shape)
    if key not in workspace:
        workspace[key] = np.empty(shape)
    return workspace[key]


def simulate_batch(
    loop: ClosedLoop,
    scenarios: list[ScenarioConfig],
    *,
    robot: RobotConfig,
    seeds: list[int] | None = None,
    duration: float | None = None,
    columns: tuple[str, ...] = (),
    inputs: BatchInputs | None = None,
    workspace: dict | None = None,
) -> BatchResult:
    """Simulate every scenario through ``loop`` in one call, keeping the signals ``columns``.

    Parameters
    ----------
    loop : ClosedLoop
        Built for the batch's controller; every scenario must fit it (same sub-steps).
    scenarios : list of ScenarioConfig
        One per run; all of the same duration.
    robot : RobotConfig
        The simulated robot: its limits define divergence.
    seeds : list of int, optional
        Noise seed of each run (the scenario's own seed wins, as in a single run); default 0.
    duration : float, optional
        Override of every scenario's duration, s.
    columns : tuple of str
        Signals kept (:meth:`~tiago_ftc.sim.closed_loop.ClosedLoop.signal_names`: log columns
        and the true premises ``true_z<i>``).
    inputs : BatchInputs, optional
        The runs' inputs from :func:`batch_inputs`, when another loop with the same input
        layout already built them.
    workspace : dict, optional
        Kept by a caller that runs batch after batch: the big arrays are reused, and the
        result's arrays are valid only until the next call with the same workspace.

    Returns
    -------
    BatchResult
        Samples equal to those of :func:`~tiago_ftc.sim.run.simulate` run by run; a run
        diverges where :func:`~tiago_ftc.sim.run.divergence_index` says its table ends.
    """
    if not scenarios:
        raise ValueError("a batch needs at least one scenario")
    t0 = time.perf_counter()
    if inputs is None:
        inputs = batch_inputs(
            loop, scenarios, robot=robot, seeds=seeds, duration=duration, workspace=workspace
        )
    t = inputs.t
    X0 = np.empty((len(scenarios), loop.n_state))
    for r, sc in enumerate(scenarios):
        check_friction_scale(loop, sc)
        X0[r] = loop.start(sc, robot)
    t_in = time.perf_counter() - t0
    t1 = time.perf_counter()
    Y = _buffer(workspace, f"signals-{len(columns)}", (len(scenarios), len(columns), t.size))
    signals, n_valid = loop.run_batch(X0, inputs, list(columns), divergence_rules(robot), out=Y)
    wall = time.perf_counter() - t1
    return BatchResult(
        t=t,
        signals={c: signals[:, i] for i, c in enumerate(columns)},
        n_valid=n_valid,
        wall_time_s=wall,
        input_time_s=t_in,
    )


def divergence_rules(robot: RobotConfig) -> tuple[DivergenceRule, ...]:
    """Where a run of ``robot`` diverges, as :func:`~tiago_ftc.sim.run.divergence_index` sees
    it on a single run's log: beyond 10× the operating limits (rad2deg as NumPy forms it)."""
    q_max, v_max = divergence_bounds(robot)
    return tuple(
        [DivergenceRule(f"theta{j + 1}", _RAD2DEG, float(q_max[j])) for j in range(2)]
        + [DivergenceRule(f"dtheta{j + 1}", 1.0, float(v_max[j])) for j in range(2)]
    )


#: NumPy's rad2deg multiplies by 180/π (numpy/_core/src/umath/funcs.inc.src).
_RAD2DEG = 180.0 / np.pi
