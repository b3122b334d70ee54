"""Cached synthesis on disk: compute what is missing, reuse the rest (keyed by input hash)."""

from __future__ import annotations

from pathlib import Path

from tiago_ftc.config.models import RobotConfig, SynthesisConfig
from tiago_ftc.synthesis.artifacts import (
    load_arrays,
    read_summary,
    result_arrays,
    synthesis_key,
    write_arrays,
    write_summary,
)
from tiago_ftc.synthesis.stage import design_summary, synthesize

__all__ = ["ensure_synthesis", "synthesis_dir", "load_designs"]


def synthesis_dir(out: Path, robot: RobotConfig, cfg: SynthesisConfig) -> Path:
    """``out/synthesis/<hash>``."""
    key, _ = synthesis_key(robot, cfg)
    return Path(out) / "synthesis" / key


def ensure_synthesis(
    robot: RobotConfig, cfg: SynthesisConfig, variants: list[str], out: Path, force: bool = False
) -> tuple[dict, Path, bool]:
    """Make sure ``variants`` and both observers exist under ``out/synthesis/<hash>``.

    Everything is solved and verified before the first byte is written, so an infeasible or
    unverified design leaves the folder as it was.

    Returns
    -------
    summary : dict
    directory : Path
    cached : bool
        True when nothing had to be solved.
    """
    key, resolved = synthesis_key(robot, cfg)
    directory = Path(out) / "synthesis" / key
    old = None if force else read_summary(directory)
    have = set()
    have_obs = False
    if old is not None:
        have = {v for v in old.get("controllers", {}) if (directory / f"pdc_{v}.npz").is_file()}
        have_obs = all((directory / f"{o}.npz").is_file() for o in ("ruio", "pio")) and set(
            old.get("observers", {})
        ) >= {"ruio", "pio"}
    missing = [v for v in variants if v not in have]
    if not missing and have_obs:
        return old, directory, True
    res = synthesize(robot, cfg, missing, observers=not have_obs)
    summ = design_summary(res)
    merged = {"controllers": {}, "observers": {}, "timings_s": {}}
    if old is not None:
        merged["controllers"] = {k: v for k, v in old["controllers"].items() if k in have}
        merged["observers"] = old.get("observers", {}) if have_obs else {}
        merged["timings_s"] = old.get("timings_s", {})
    merged["controllers"].update(summ["controllers"])
    merged["observers"].update(summ["observers"])
    merged["timings_s"].update(summ["timings_s"])
    arrays = result_arrays(res)
    directory.mkdir(parents=True, exist_ok=True)
    write_arrays(directory, arrays)
    _pole_map(directory, merged)
    full = write_summary(directory, merged, resolved, key)
    return full, directory, False


def load_designs(directory: Path) -> dict:
    """All arrays of a synthesis folder as ``{stem: {name: array}}``."""
    return {p.stem: load_arrays(directory, p.stem) for p in sorted(Path(directory).glob("*.npz"))}


def _pole_map(directory: Path, summary: dict) -> None:
    from tiago_ftc.evaluate.figures import plot_pole_maps, save_figure

    ctrl = {}
    for name in summary["controllers"]:
        a = load_arrays(directory, f"pdc_{name}")
        ctrl[name] = {"poles": a["poles"], "region": a["region"]}
    obs = {}
    for name in ("ruio", "pio"):
        if (directory / f"{name}.npz").is_file():
            a = load_arrays(directory, name)
            obs[name] = {"poles": a["poles"], "region": a["region"]}
    save_figure(plot_pole_maps(ctrl, obs), directory / "pole_map")
