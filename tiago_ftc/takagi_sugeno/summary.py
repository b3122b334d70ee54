"""The numbers ``tiago-ftc model`` prints: closed forms, premise bounds, embedding error."""

from __future__ import annotations

import casadi as ca
import numpy as np

from tiago_ftc.model.dynamics import HeadDynamics
from tiago_ftc.takagi_sugeno.descriptor import descriptor_premises, one_step_errors
from tiago_ftc.takagi_sugeno.model import (
    THESIS_TABLE_3_4,
    build_ts_model,
    embedding_error,
    physical_tilt_range,
)
from tiago_ftc.takagi_sugeno.premises import bound_over_box

__all__ = ["model_summary"]


def model_summary(dyn: HeadDynamics, ts: float = 0.01, n_samples: int = 2000) -> dict:
    """Summarise the derived model (docs/architecture.md ``model --json`` keys).

    Returns
    -------
    dict
        ``M11`` {lower, upper} (kg·m²), ``M22``, ``gravity_torque_at_limits`` (N·m),
        ``premises`` (exact, with the thesis's Table 3.4 values converted to ζ1 = 1/M11),
        ``thesis_premises`` (z1 = M11, z2 = C21·θ̇1 beside Table 3.4) and
        ``thesis_embedding_error`` / ``exact_embedding_error`` (relative, sampled),
        ``forms`` (the standard and descriptor forms' premises and rule counts) and
        ``one_step_error`` of both forms against the nonlinear step
        (:func:`~tiago_ftc.takagi_sugeno.descriptor.one_step_errors`).
    """
    ch = dyn.chain
    q = ca.SX.sym("q", 2)
    m11 = ca.Function("m11", [q], [dyn.fn.mass(q)[0, 0]])
    m_lo, m_hi = bound_over_box(m11, ch.q_min, ch.q_max)
    exact = build_ts_model(dyn, ts, "exact")
    # The thesis's premises exist only for a head with the thesis's structure (docs/model.md).
    thesis = build_ts_model(dyn, ts, "thesis") if exact.kind != "general" else None

    def rows(model):
        return [
            {
                "name": p.name,
                "key": p.key,
                "lower": p.lower,
                "upper": p.upper,
                "thesis_lower": p.thesis_lower,
                "thesis_upper": p.thesis_upper,
            }
            for p in model.premises
        ]

    g_lim = {}
    for label, th2 in (("theta2_min", ch.q_min[1]), ("theta2_max", ch.q_max[1])):
        g_lim[label] = {
            "theta2_deg": float(np.rad2deg(th2)),
            "G2": float(dyn.gravity([0.0, th2])[1]),
        }
    # A pan joint's axis is vertical: gravity loads the tilt joint alone. Where it does not
    # (a tilt–pan neck, a tilted mount), say so: G is compensated either way.
    grid = [np.linspace(ch.q_min[j], ch.q_max[j], 13) for j in range(2)]
    g1 = max(abs(float(dyn.gravity([a, b])[0])) for a in grid[0] for b in grid[1])
    M0 = dyn.mass_matrix([0.0, 0.0])
    fit = physical_tilt_range(dyn) if exact.nonphysical_rules else None
    if fit is not None:
        fit["joint"] = dyn.config.joints[1].name
    return {
        "G1_max": g1,
        "nonphysical_rules": exact.nonphysical_rules,
        # the second joint's range over which every vertex would be one (None: they all are)
        "physical_range": fit,
        "robot": dyn.config.name,
        "source": dyn.config.source,
        "ts_structure": exact.kind,  # exact: the thesis's structure; general: any 2-DOF head
        "n_premises": len(exact.premises),
        "n_rules": exact.n_rules,
        "M11": {"lower": m_lo, "upper": m_hi, "at_zero": float(M0[0, 0])},
        "M22": float(M0[1, 1]),
        "M12_at_zero": float(M0[0, 1]),
        "C21_amplitude": None
        if exact.kind == "general"
        else float(max(abs(exact.premises[1].lower), abs(exact.premises[1].upper)) / ch.qd_max[0]),
        "gravity_torque_at_limits": g_lim,
        "premises": rows(exact),
        "thesis_premises": [] if thesis is None else rows(thesis),
        "thesis_table_3_4": {k: list(v) for k, v in THESIS_TABLE_3_4.items()},
        "exact_embedding_error": embedding_error(exact, n_samples),
        "thesis_embedding_error": None if thesis is None else embedding_error(thesis, n_samples),
        "rules": exact.names,
        "forms": {
            "standard": {
                "premises": [p.name for p in exact.premises],
                "rules": exact.n_rules,
            },
            "descriptor": {
                "premises": (desc := descriptor_premises(dyn)),
                "rules": 2 ** len(desc),
            },
        },
        "one_step_error": one_step_errors(exact),
    }
