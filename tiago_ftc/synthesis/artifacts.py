"""Synthesis artifacts on disk: NPZ arrays (never pickle) + ``summary.json``, cached by hash.

Layout of ``DIR/synthesis/<hash>/``: ``ts_model.npz``, ``pdc_<variant>.npz``, ``ruio.npz``,
``pio.npz``, ``summary.json``, ``pole_map.png`` / ``.pdf``.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from tiago_ftc import __version__
from tiago_ftc.config.models import RobotConfig, SynthesisConfig
from tiago_ftc.io import atomic_write, atomic_write_text, config_hash, package_versions, to_jsonable
from tiago_ftc.synthesis.stage import SynthesisResult

__all__ = [
    "synthesis_key",
    "result_arrays",
    "write_arrays",
    "load_arrays",
    "read_summary",
    "write_summary",
]


def synthesis_key(robot: RobotConfig, cfg: SynthesisConfig) -> tuple[str, dict]:
    """Hash and resolved input of a synthesis (robot + synthesis config + package version)."""
    resolved = {
        "robot": json.loads(robot.model_dump_json()),
        "synthesis": json.loads(cfg.model_dump_json()),
        "tiago_ftc": __version__,
    }
    return config_hash(resolved), resolved


def result_arrays(res: SynthesisResult) -> dict[str, dict[str, np.ndarray]]:
    """The arrays of every design, keyed by file stem."""
    m = res.ts_model
    out = {
        "ts_model": {
            "A": m.A,
            "B": m.B,
            "Ad": m.Ad,
            "Bd": m.Bd,
            "C": m.C,
            "lower": m.lower,
            "upper": m.upper,
            "M22": np.array(m.M22),
            "ts": np.array(m.ts),
            "rule_names": np.array(m.names),
        }
    }
    for name, d in res.controllers.items():
        out[f"pdc_{name}"] = {
            "K": d.K,
            "Y": d.Y,
            "S": d.S,
            "S_u": d.S_u,
            "Q": d.Q,
            "R": d.R,
            "poles": d.poles,
            "integral": np.array(d.integral),
            "region": np.array([d.region.beta, d.region.alpha])
            if d.region
            else np.array([np.nan, np.nan]),
        }
    if res.ruio is not None:
        r = res.ruio
        out["ruio"] = {
            "E": r.E,
            "T": r.T,
            "K": r.K,
            "N": r.N,
            "G": r.G,
            "L": r.L,
            "P": r.P,
            "R": r.R,
            "poles": r.poles,
            "region": np.array([r.region.sigma, r.region.r]),
        }
    if res.pio is not None:
        p = res.pio
        out["pio"] = {
            "L": p.L,
            "P": p.P,
            "A_a": p.A_a,
            "B_a": p.B_a,
            "C_a": p.C_a,
            "poles": p.poles,
            "region": np.array([p.region.sigma, p.region.r]),
        }
    return out


def write_arrays(directory: Path, arrays: dict[str, dict[str, np.ndarray]]) -> None:
    """Write each group to ``<stem>.npz`` atomically."""
    for stem, data in arrays.items():
        atomic_write(directory / f"{stem}.npz", lambda p, d=data: _savez(p, d))


def _savez(path: Path, data: dict[str, np.ndarray]) -> None:
    with open(path, "wb") as fh:
        np.savez(fh, **data)


def load_arrays(directory: Path, stem: str) -> dict[str, np.ndarray]:
    """Load ``<stem>.npz`` (no pickle)."""
    with np.load(directory / f"{stem}.npz", allow_pickle=False) as z:
        return {k: z[k] for k in z.files}


def read_summary(directory: Path) -> dict | None:
    """``summary.json`` of a synthesis folder, or None."""
    f = directory / "summary.json"
    if not f.is_file():
        return None
    try:
        return json.loads(f.read_text())
    except json.JSONDecodeError:
        return None


def write_summary(directory: Path, summary: dict, resolved: dict, key: str) -> dict:
    """Write ``summary.json`` with the resolved config, its hash and package versions."""
    full = dict(summary)
    full["hash"] = key
    full["resolved_config"] = resolved
    full["versions"] = package_versions()
    atomic_write_text(
        directory / "summary.json", json.dumps(to_jsonable(full), indent=2, sort_keys=True)
    )
    return full
