"""Tidy tables of docs/architecture.md from loaded runs (pure: DataFrames in, DataFrames out)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from tiago_ftc.evaluate.metrics import (
    error_decomposition,
    estimation_error,
    mse_deg2,
    observer_error,
    state_maxima,
)
from tiago_ftc.evaluate.thesis import (
    STEP_QUANTITIES,
    THESIS_ESTIMATION,
    THESIS_MSE,
    THESIS_STEP_MAXIMA,
)

__all__ = [
    "mse_table",
    "estimation_table",
    "observer_table",
    "step_maxima_table",
    "limits_table",
    "hardware_table",
    "premise_table",
    "hardware_comparison",
    "loads_table",
    "LOAD_IMPACT_WINDOW_S",
]

#: How long after a load is put on its impact is measured (the largest tracking error), s.
LOAD_IMPACT_WINDOW_S = 2.0


def _nan(x):
    return np.nan if x is None else x


def _limits_ok(r) -> bool | None:
    lim = r.record.limits
    return None if lim is None else bool(lim.ok)


def mse_table(runs: dict, thesis: bool = True) -> pd.DataFrame:
    """MSE per scenario × controller × joint beside the thesis (Tables 7.4–7.6), tidy.

    Columns: ``scenario, controller, reference, plant, joint, mse_deg2, thesis_counterpart,
    thesis_mse_deg2, like_for_like, ratio_to_thesis, thesis_complete_mse_deg2,
    ref_rms_velocity_deg_s, lag_s, accel_s2, share_accel, mse_first_half_deg2, first_half_s,
    peak_velocity_rad_s, peak_velocity_first_half_rad_s, limits_ok, diverged``.
    ``thesis_mse_deg2`` is the thesis's value of the controller's ``thesis_counterpart``; ``like_for_like`` is true when the run also reads the
    reference as the thesis does (``pose``, docs/fidelity.md). ``lag_s``/``accel_s2``/``share_accel`` are
    the :func:`~tiago_ftc.evaluate.metrics.error_decomposition` of the error;
    ``mse_first_half_deg2`` is the MSE over the samples before ``first_half_s`` (half the run):
    the runs are causal, so it is the MSE a run of half the duration would have had.
    ``peak_velocity_*`` are the joint's largest |θ̇| over the run and over that first half
    (the thesis reports its runs' speeds, not their duration).
    """
    rows = []
    for (sc, ctrl), r in sorted(runs.items()):
        if r.scenario.reference.kind == "step":
            continue
        d = r.data
        counterpart = r.controller.thesis_counterpart
        half = len(d) // 2
        for j in (1, 2):
            joint = f"theta{j}"
            mse = mse_deg2(d[joint], d[f"{joint}_des"])
            th = THESIS_MSE.get((sc, counterpart, joint), np.nan) if thesis else np.nan
            dec = error_decomposition(
                d["t"].to_numpy(), d[joint], d[f"{joint}_des"], d[f"dtheta{j}_des"]
            )
            speed = np.abs(d[f"dtheta{j}"].to_numpy())
            rows.append(
                {
                    "scenario": sc,
                    "controller": ctrl,
                    "reference": r.controller.reference,
                    "plant": r.plant.name if r.plant is not None else "",
                    "joint": joint,
                    "mse_deg2": mse,
                    "thesis_counterpart": counterpart or "",
                    "thesis_mse_deg2": th,
                    "like_for_like": bool(
                        counterpart and r.controller.reference == "pose" and not np.isnan(th)
                    ),
                    "ratio_to_thesis": mse / th if th and not np.isnan(th) else np.nan,
                    "thesis_complete_mse_deg2": THESIS_MSE.get((sc, "complete", joint), np.nan)
                    if thesis
                    else np.nan,
                    "ref_rms_velocity_deg_s": float(
                        np.sqrt(np.mean(np.rad2deg(d[f"dtheta{j}_des"].to_numpy()) ** 2))
                    ),
                    "lag_s": dec["lag_s"],
                    "accel_s2": dec["accel_s2"],
                    "share_accel": dec["share_accel"],
                    "mse_first_half_deg2": mse_deg2(
                        d[joint].iloc[:half], d[f"{joint}_des"].iloc[:half]
                    )
                    if half
                    else np.nan,
                    "first_half_s": float(d["t"].iloc[half]) if half else 0.0,
                    "peak_velocity_rad_s": float(speed.max()),
                    "peak_velocity_first_half_rad_s": float(speed[:half].max()) if half else np.nan,
                    "limits_ok": _limits_ok(r),
                    "diverged": r.record.diverged,
                }
            )
    return pd.DataFrame(rows)


def _effects(hw) -> str:
    """Human list of the hardware effects of a scenario ('ideal' when none)."""
    if hw is None:
        return "ideal"
    parts = []
    if hw.encoder_counts_per_rev:
        parts.append(f"encoder {hw.encoder_counts_per_rev}/rev")
    if hw.velocity != "ideal":
        parts.append(
            f"velocity register {hw.velocity_unit_rpm:g} rpm"
            if hw.velocity == "register"
            else "velocity by difference"
        )
    if hw.latency_samples:
        parts.append(f"latency {hw.latency_samples} sample(s)")
    if hw.actuator is not None:
        how = (
            ("inverse map + friction feed-forward" if hw.friction_feedforward else "inverse map")
            if hw.compensate_actuator
            else "linear constant"
        )
        scale = "" if hw.friction_scale == 1.0 else f", friction ×{hw.friction_scale:g}"
        parts.append(f"servo {hw.actuator.name} ({how}{scale})")
    return ", ".join(parts) or "ideal"


def hardware_table(runs: dict) -> pd.DataFrame:
    """Runs through the hardware chain beside their ideal counterparts (docs/simulation.md).

    A hardware scenario named ``<base>-hw[-…]`` is compared with ``<base>`` run by the same
    controller. Columns: ``scenario, base_scenario, controller, effects, mse_theta1_deg2,
    mse_theta2_deg2, dtheta1_rms_rad_s, f_mean_pct`` (mean relative fault-estimation error over
    the faulted torques), ``f_best_pct`` (that of the best-estimated torque), ``chatter1_Nm, chatter2_Nm`` (RMS of the applied torque's change per
    sample), ``limits_ok``.
    """
    hw_runs = [(k, r) for k, r in sorted(runs.items()) if r.scenario.hardware is not None]
    if not hw_runs:
        return pd.DataFrame()
    rows, seen = [], set()

    def row(sc, ctrl, r, base):
        d = r.data
        est = [
            estimation_error(d[f"f{k}"], d[f"f{k}_hat"])["mean_pct"]
            for k in (1, 2)
            if r.controller.estimator != "none"
        ]
        est = [e for e in est if e is not None]
        return {
            "scenario": sc,
            "base_scenario": base,
            "controller": ctrl,
            "effects": _effects(r.scenario.hardware),
            "mse_theta1_deg2": mse_deg2(d.theta1, d.theta1_des),
            "mse_theta2_deg2": mse_deg2(d.theta2, d.theta2_des),
            "dtheta1_rms_rad_s": observer_error(d.dtheta1, d.dtheta1_hat)["rms"],
            "f_mean_pct": float(np.mean(est)) if est else np.nan,
            "f_best_pct": float(np.min(est)) if est else np.nan,
            "chatter1_Nm": float(np.sqrt(np.mean(np.diff(d.tau1.to_numpy()) ** 2))),
            "chatter2_Nm": float(np.sqrt(np.mean(np.diff(d.tau2.to_numpy()) ** 2))),
            "limits_ok": _limits_ok(r),
        }

    for (sc, ctrl), r in hw_runs:
        base = sc.split("-hw")[0]
        ideal = runs.get((base, ctrl))
        if ideal is not None and (base, ctrl) not in seen:
            rows.append(row(base, ctrl, ideal, base))
            seen.add((base, ctrl))
        rows.append(row(sc, ctrl, r, base))
    return pd.DataFrame(rows)


def limits_table(runs: dict) -> pd.DataFrame:
    """One row per run: the limit flags and the worst value of each (docs/fidelity.md).

    ``position_exceeded`` is any excursion past a position limit; ``position_violated`` one past
    it by more than the tracking tolerance (``sim.limits.TRACKING_TOLERANCE_DEG``), which is what
    ``limits_ok`` counts; ``reference_at_limit`` says the reference itself runs to a limit.
    """
    rows = []
    for (sc, ctrl), r in sorted(runs.items()):
        lim = r.record.limits
        if lim is None:
            continue
        row = {
            "scenario": sc,
            "controller": ctrl,
            "reference": r.controller.reference,
            "plant": r.plant.name if r.plant is not None else "",
            "limits_ok": lim.ok,
            "verdict": r.record.verdict,
            "position_exceeded": lim.position_exceeded,
            "position_violated": lim.position_violated,
            "reference_at_limit": lim.reference_at_limit,
            "stop_hit": lim.stop_hit,
            "velocity_exceeded": lim.velocity_exceeded,
            "torque_saturated": lim.torque_saturated,
            "ts_box_left": lim.ts_box_left,
        }
        for key, e in (
            ("position", lim.position),
            ("velocity", lim.velocity),
            ("torque", lim.torque),
            ("premise", lim.premises),
        ):
            row |= {
                f"worst_{key}": e.channel,
                f"worst_{key}_value": e.value,
                f"{key}_limit": e.limit,
                f"{key}_margin": e.margin,
                f"worst_{key}_t_s": e.t_s,
            }
        rows.append(row)
    return pd.DataFrame(rows)


def estimation_table(runs: dict, thesis: bool = True) -> pd.DataFrame:
    """``scenario, controller, torque, mean_pct, max_pct, peak_normalised_pct, thesis_*``.

    Only controllers with a fault estimator; "—" (NaN) where the true torque is identically zero.
    """
    rows = []
    for (sc, ctrl), r in sorted(runs.items()):
        est = r.controller.estimator
        if est == "none":
            continue
        d = r.data
        for k in (1, 2):
            e = estimation_error(d[f"f{k}"], d[f"f{k}_hat"])
            th = (
                THESIS_ESTIMATION.get((sc, f"f{k}"), (np.nan, np.nan))
                if thesis
                else (np.nan, np.nan)
            )
            rows.append(
                {
                    "scenario": sc,
                    "controller": ctrl,
                    "reference": r.controller.reference,
                    "estimator": est,
                    "torque": f"f{k}",
                    "mean_pct": _nan(e["mean_pct"]),
                    "max_pct": _nan(e["max_pct"]),
                    "peak_normalised_pct": _nan(e["peak_normalised_pct"]),
                    "thesis_mean_pct": th[0],
                    "thesis_max_pct": th[1],
                }
            )
    return pd.DataFrame(rows)


def observer_table(runs: dict) -> pd.DataFrame:
    """``scenario, controller, observer, rms_rad_s, max_rad_s`` of θ̂̇1 − θ̇1."""
    rows = []
    for (sc, ctrl), r in sorted(runs.items()):
        obs = r.controller.observer
        if obs == "none":
            continue
        if obs == "ruio":  # the synthesis's default direction, named as stored
            obs = f"ruio-{r.synthesis.ruio.fault_direction}"
        d = r.data
        e = observer_error(d["dtheta1"], d["dtheta1_hat"])
        rows.append(
            {
                "scenario": sc,
                "controller": ctrl,
                "reference": r.controller.reference,
                "observer": obs,
                "rms_rad_s": e["rms"],
                "max_rad_s": e["max"],
            }
        )
    return pd.DataFrame(rows)


def step_maxima_table(runs: dict, thesis: bool = True) -> pd.DataFrame:
    """Maxima of every augmented state and input in the step tests (Table 7.2), tidy.

    The integral states are reported in the convention the synthesis used (``deg`` for the
    per-sample sum of eq. 4.10, ``deg·s`` for Σ e·Ts, the scale of the thesis's Table 7.2), and
    ``constraints`` says what each variant's synthesis imposed.
    """
    rows = []
    for (sc, ctrl), r in sorted(runs.items()):
        if r.scenario.reference.kind != "step":
            continue
        variant = r.controller.variant if r.controller.law == "pdc" else ""
        d = r.data
        m = state_maxima(
            {
                "xI_theta1": np.rad2deg(d["xI1"]),
                "xI_theta2": np.rad2deg(d["xI2"]),
                "dtheta": np.concatenate([d["dtheta1"], d["dtheta2"]]),
                "theta1": np.rad2deg(d["theta1"]),
                "theta2": np.rad2deg(d["theta2"]),
                "tau": np.concatenate([d["tauf1"], d["tauf2"]]),
                "u_f": np.concatenate([d["uf1"], d["uf2"]]),
            }
        )
        thesis_row = THESIS_STEP_MAXIMA.get(variant) if thesis else None
        syn = r.synthesis
        v = syn.variants.get(variant)
        if r.controller.law != "pdc":
            constraints = f"{r.controller.law.upper()} law (no synthesis)"
        elif v is None:
            constraints = ""
        else:
            parts = ["Lyapunov" if v.tuning == "stable" else f"LQR ({v.tuning})"]
            if v.strip:
                parts.append(syn.region.describe())
            env = v.envelope
            if env is not None:
                bounds = [f"|θ̇| ≤ {env.velocity_rad_s:g} rad/s"] if env.velocity_rad_s else []
                bounds += [f"|u_f| ≤ {env.input_Nm:g} N·m"] if env.input_Nm else []
                step = "/".join(f"{s:g}" for s in env.step_deg)
                parts.append(
                    f"{', '.join(bounds) or 'no bound'} over the ellipsoid of a {step}° step"
                )
            constraints = " + ".join(parts)
        xi_unit = "deg·s" if syn.integral == "time" else "deg"
        lim = r.record.limits
        for i, (q, unit) in enumerate(STEP_QUANTITIES):
            rows.append(
                {
                    "scenario": sc,
                    "controller": ctrl,
                    "variant": variant,
                    "constraints": constraints,
                    "quantity": q,
                    "unit": xi_unit if q.startswith("xI") else unit,
                    "max": m[q],
                    "thesis_max": thesis_row[i] if thesis_row else np.nan,
                    "limits_ok": None if lim is None else lim.ok,
                }
            )
    return pd.DataFrame(rows)


def premise_table(
    ts_model, thesis_bounds: dict[str, tuple[float, float]], kind: str, thesis: bool = True
) -> pd.DataFrame:
    """Premise bounds beside the thesis's Table 3.4 (both premise conventions).

    Parameters
    ----------
    ts_model : TSModel
        Gives the bounds the synthesis used.
    thesis_bounds : dict
        Table 3.4: ``{"z1": (lo, hi), "z2": (lo, hi)}`` for z1 = M11, z2 = C21·θ̇1.
    kind : {"exact", "thesis"}
        Premises the synthesis used.
    thesis : bool
        Put Table 3.4 beside ours; False leaves the thesis columns empty (another robot).

    A head without the thesis's structure has a model of its own premises
    (``ts_model.kind == "general"``): they are listed as they are, with nothing to compare.
    """
    lo, hi = np.asarray(ts_model.lower), np.asarray(ts_model.upper)
    cols = ["premise", "unit", "lower", "upper", "thesis_lower", "thesis_upper"]
    if ts_model.kind == "general":
        rows = [(p.name, "", p.lower, p.upper, np.nan, np.nan) for p in ts_model.premises]
        return pd.DataFrame(rows, columns=cols)
    if not thesis:
        thesis_bounds = {k: (np.nan, np.nan) for k in thesis_bounds}
    if kind == "exact":
        m11 = (1.0 / hi[0], 1.0 / lo[0])
        zeta1_thesis = (1.0 / thesis_bounds["z1"][1], 1.0 / thesis_bounds["z1"][0])
        rows = [("zeta1 = 1/M11", "1/(kg·m²)", lo[0], hi[0], *zeta1_thesis)]
    else:
        m11 = (lo[0], hi[0])
        rows = []
    rows.insert(0, ("z1 = M11", "kg·m²", m11[0], m11[1], *thesis_bounds["z1"]))
    rows.append(("z2 = C21*dtheta1", "kg·m²/s", lo[1], hi[1], *thesis_bounds["z2"]))
    return pd.DataFrame(rows, columns=cols)


def hardware_comparison(rows: list[dict]) -> pd.DataFrame:
    """Runs on the servo bus beside the simulation of the same scenario, one row per run.

    Parameters
    ----------
    rows : list of dict
        ``source`` (``hardware`` or ``simulate``), ``experiment``, ``scenario``, ``controller``,
        ``data`` (the trace; a hardware run's ``f1``, ``f2`` are the emulator's truth when it
        was kept, else NaN), ``limits`` (RunLimits or None), and for a hardware run ``cycle``
        (``p50``, ``p99`` ms) and ``overruns``.

    Returns
    -------
    pandas.DataFrame
        ``source, experiment, scenario, controller``, the MSE and f̂ errors of
        :func:`~tiago_ftc.evaluate.metrics.trace_metrics`, the limit flags, the cycle times.
    """
    from tiago_ftc.evaluate.metrics import trace_metrics

    out = []
    for r in rows:
        d = r["data"]
        d = d[d.theta1.notna()].reset_index(drop=True)  # a hardware run's missed samples
        m = trace_metrics(d)
        lim, cyc = r.get("limits"), r.get("cycle") or {}
        out.append(
            {
                "source": r["source"],
                "experiment": r["experiment"],
                "scenario": r["scenario"],
                "controller": r["controller"],
                "samples": len(d),
                "mse_theta1_deg2": m["mse_theta1_deg2"],
                "mse_theta2_deg2": m["mse_theta2_deg2"],
                "f1_mean_pct": m["f1_mean_pct"],
                "f2_mean_pct": m["f2_mean_pct"],
                "dtheta1_rms": m["dtheta1_rms"],
                "limits_ok": None if lim is None else lim.ok,
                "position_violated": None if lim is None else lim.position_violated,
                "velocity_exceeded": None if lim is None else lim.velocity_exceeded,
                "cycle_p50_ms": cyc.get("p50", np.nan),
                "cycle_p99_ms": cyc.get("p99", np.nan),
                "overruns": r.get("overruns", np.nan),
            }
        )
    return pd.DataFrame(out)


def _load_label(scenario) -> str:
    """What acts on the head in a load scenario, in a few words."""
    parts = []
    for p in scenario.fault.payloads:
        until = f"–{p.t_off:g} s" if p.t_off is not None else " s on"
        parts.append(f"{p.mass:g} kg {p.shape} ({p.attach}) at {list(p.pos)} m, {p.t_on:g}{until}")
    parts += (
        [f"hand push, {len(scenario.fault.pushes)} contact(s)"] if scenario.fault.pushes else []
    )
    return "; ".join(parts)


def _load_window(scenario, d: pd.DataFrame) -> np.ndarray:
    """Samples during which a payload of ``scenario`` is scheduled to act or a hand presses
    (its ``push<k>_force`` column)."""
    t = d["t"].to_numpy()
    on = np.zeros(t.shape, bool)
    for p in scenario.fault.payloads:
        on |= (t >= p.t_on) & ((t < p.t_off) if p.t_off is not None else True)
    for k in range(len(scenario.fault.pushes)):
        col = f"push{k + 1}_force"
        if col in d:
            on |= d[col].to_numpy() > 0
    return on


def loads_table(runs: dict, counterparts: dict[str, str] | None = None) -> pd.DataFrame:
    """Runs under physical loads (payload bodies, a pushing hand: the MuJoCo plant) beside the
    point-force scenario each stands for (``counterparts``: load scenario → point-force
    scenario, run by the same controller), one row per run.

    Columns: ``scenario, controller, load, counterpart, mse_theta1_deg2, mse_theta2_deg2,
    counterpart_mse_theta1_deg2, counterpart_mse_theta2_deg2, impact_err_deg`` (largest
    tracking error of either joint within :data:`LOAD_IMPACT_WINDOW_S` of a load being put on),
    ``f1_mean_pct, f2_mean_pct`` (the relative errors of :func:`estimation_error`),
    ``f1_rms_Nm`` (the pan torque the load exerts, RMS while it acts), ``f1_err_rms_Nm``
    (RMS of f̂1 − f1 then: the pan torque of a load is mostly inertial and small, so its
    relative error says little), ``left_at_s`` (when the first load that came off did),
    ``verdict``, ``limits_ok``.
    """
    counterparts = counterparts or {}
    rows = []
    for (sc, ctrl), r in sorted(runs.items()):
        fault = r.scenario.fault
        if not (fault.payloads or fault.pushes):
            continue
        d = r.data
        t = d["t"].to_numpy()
        on = _load_window(r.scenario, d)
        est = r.controller.estimator != "none"
        errs = {
            k: estimation_error(d[f"f{k}"], d[f"f{k}_hat"])["mean_pct"] if est else None
            for k in (1, 2)
        }
        f1 = d["f1"].to_numpy()[on]
        e1 = (d["f1_hat"].to_numpy() - d["f1"].to_numpy())[on] if est else np.array([np.nan])
        impact = 0.0
        for p in fault.payloads:
            w = (t >= p.t_on) & (t < p.t_on + LOAD_IMPACT_WINDOW_S)
            for j in (1, 2):
                e = np.rad2deg(np.abs(d[f"theta{j}"].to_numpy() - d[f"theta{j}_des"].to_numpy()))
                impact = max(impact, float(e[w].max()) if w.any() else 0.0)
        left = [e["left_at"] for e in (r.record.loads or []) if e.get("left_at") is not None]
        base = counterparts.get(sc, "")
        twin = runs.get((base, ctrl)) if base else None
        rows.append(
            {
                "scenario": sc,
                "controller": ctrl,
                "load": _load_label(r.scenario),
                "counterpart": base if twin is not None else "",
                "mse_theta1_deg2": mse_deg2(d.theta1, d.theta1_des),
                "mse_theta2_deg2": mse_deg2(d.theta2, d.theta2_des),
                "counterpart_mse_theta1_deg2": mse_deg2(twin.data.theta1, twin.data.theta1_des)
                if twin is not None
                else np.nan,
                "counterpart_mse_theta2_deg2": mse_deg2(twin.data.theta2, twin.data.theta2_des)
                if twin is not None
                else np.nan,
                "impact_err_deg": impact if fault.payloads else np.nan,
                "f1_mean_pct": _nan(errs[1]),
                "f2_mean_pct": _nan(errs[2]),
                "f1_rms_Nm": float(np.sqrt(np.mean(f1**2))) if f1.size else np.nan,
                "f1_err_rms_Nm": float(np.sqrt(np.mean(e1**2))) if e1.size and est else np.nan,
                "left_at_s": min(left) if left else np.nan,
                "verdict": r.record.verdict,
                "limits_ok": _limits_ok(r),
            }
        )
    return pd.DataFrame(rows)
