"""Sweep worker: simulate one shard of runs from plain data, with a per-process loop cache.

Every process (pool worker or Dask worker) builds each controller's compiled loop once and keeps
it for the rest of the sweep; the shared object itself comes from the compile cache.
"""

from __future__ import annotations

import copy
import time

import numpy as np

from tiago_ftc.config.experiment import ControllerConfig, ScenarioConfig
from tiago_ftc.config.models import RobotConfig, SynthesisConfig
from tiago_ftc.evaluate.metrics import estimation_error, mse_deg2, observer_error
from tiago_ftc.sim.closed_loop import ClosedLoop, build_closed_loop
from tiago_ftc.sim.run import loop_spec, simulate

__all__ = ["apply_parameters", "run_shard", "METRIC_COLUMNS"]

#: Per-run metric columns (besides run, controller, the parameters and wall time).
METRIC_COLUMNS = [
    "mse_theta1_deg2",
    "mse_theta2_deg2",
    "max_err_theta1_deg",
    "max_err_theta2_deg",
    "f1_mean_pct",
    "f2_mean_pct",
    "f1_peak_pct",
    "f2_peak_pct",
    "dtheta1_rms",
    "diverged",
    "noise_seed",
]

_LOOPS: dict[str, ClosedLoop] = {}


def apply_parameters(
    base: dict, params: dict[str, float], noise_seed: int, duration: float | None
) -> dict:
    """A scenario dict with one run's sampled parameters applied (see ``DIMENSIONS``)."""
    s = copy.deepcopy(base)
    mag = s["fault"]["magnitude"]
    fault_len = (mag["t_off"] - mag["t_on"]) if mag.get("t_off") is not None else None
    sigma = list(s["noise"]["sigma"])
    init_pos = list(
        s.get("initial_position_deg")
        or (
            [0.0, 0.0]
            if s["reference"]["kind"] == "sine"
            else [st["from_deg"] for st in s["reference"]["step"]]
        )
    )
    init_vel = list(s["initial_velocity"])
    for key, v in params.items():
        if key in ("fault.mass", "fault.magnitude"):
            mag.update({"kind": "trapezoid", "mass": None, "magnitude": None})
            mag["mass" if key == "fault.mass" else "magnitude"] = float(v)
        elif key == "fault.t_on":
            mag["t_on"] = float(v)
        elif key == "fault.duration":
            fault_len = float(v)
        elif key == "fault.phi_deg":
            s["fault"]["orientation"]["phi_deg"] = float(v)
        elif key == "noise.dtheta2":
            sigma[0] = float(v)
        elif key == "noise.theta1":
            sigma[1] = float(v)
        elif key == "noise.theta2":
            sigma[2] = float(v)
        elif key == "noise.position":
            sigma[1] = sigma[2] = float(v)
        elif key.startswith("mismatch."):
            s["mismatch"][key.split(".", 1)[1]] = float(v)
        elif key == "initial.theta1_deg":
            init_pos[0] = float(v)
        elif key == "initial.theta2_deg":
            init_pos[1] = float(v)
        elif key == "initial.dtheta1":
            init_vel[0] = float(v)
        elif key == "initial.dtheta2":
            init_vel[1] = float(v)
        else:  # validated by SweepConfig; kept as a guard for direct callers
            raise ValueError(f"unknown dimension {key!r}")
    if fault_len is not None and mag["kind"] == "trapezoid":
        mag["t_off"] = mag["t_on"] + fault_len
    s["noise"]["sigma"] = sigma
    s["noise"]["seed"] = int(noise_seed)
    s["initial_position_deg"] = init_pos
    s["initial_velocity"] = init_vel
    if duration is not None:
        s["duration"] = float(duration)
    return s


def _loop(robot, synth, scen, ctrl, arrays) -> ClosedLoop:
    spec = loop_spec(robot, synth, scen, ctrl, arrays)
    key = spec.key()
    if key not in _LOOPS:
        _LOOPS[key] = build_closed_loop(spec)
    return _LOOPS[key]


def _metrics(res) -> dict:
    d = res.data
    e1 = estimation_error(d.f1.values, d.f1_hat.values)
    e2 = estimation_error(d.f2.values, d.f2_hat.values)
    nan = float("nan")
    return {
        "mse_theta1_deg2": mse_deg2(d.theta1, d.theta1_des),
        "mse_theta2_deg2": mse_deg2(d.theta2, d.theta2_des),
        "max_err_theta1_deg": float(np.max(np.abs(np.rad2deg(d.theta1 - d.theta1_des)))),
        "max_err_theta2_deg": float(np.max(np.abs(np.rad2deg(d.theta2 - d.theta2_des)))),
        "f1_mean_pct": nan if e1["mean_pct"] is None else e1["mean_pct"],
        "f2_mean_pct": nan if e2["mean_pct"] is None else e2["mean_pct"],
        "f1_peak_pct": nan if e1["peak_normalised_pct"] is None else e1["peak_normalised_pct"],
        "f2_peak_pct": nan if e2["peak_normalised_pct"] is None else e2["peak_normalised_pct"],
        "dtheta1_rms": observer_error(d.dtheta1, d.dtheta1_hat)["rms"],
        "diverged": bool(res.diverged),
    }


def run_shard(task: dict) -> dict:
    """Simulate every run of a shard for every controller.

    Parameters
    ----------
    task : dict
        ``shard`` (index), ``runs`` (list of ``{"run", "params", "noise_seed"}``), ``base``
        (scenario dict), ``controllers`` (list of dicts), ``robot``, ``synthesis``, ``arrays``,
        ``duration``.

    Returns
    -------
    dict
        ``shard`` and ``rows`` (one dict per run × controller).
    """
    robot = RobotConfig.model_validate(task["robot"])
    synth = SynthesisConfig.model_validate(task["synthesis"])
    ctrls = [ControllerConfig.model_validate(c) for c in task["controllers"]]
    rows = []
    for r in task["runs"]:
        scen = ScenarioConfig.model_validate(
            apply_parameters(task["base"], r["params"], r["noise_seed"], task["duration"])
        )
        for c in ctrls:
            loop = _loop(robot, synth, scen, c, task["arrays"])
            t0 = time.perf_counter()
            res = simulate(robot, synth, scen, c, task["arrays"], loop=loop)
            row = {
                "run": r["run"],
                "controller": c.name,
                **r["params"],
                **_metrics(res),
                "noise_seed": r["noise_seed"],
                "wall_time_s": time.perf_counter() - t0,
            }
            rows.append(row)
    return {"shard": task["shard"], "rows": rows}
