"""The synthesis store: ``<out>/synthesis/<hash>/``, one NPZ artifact per design, cached by hash.

Layout: ``ts_model.npz``, ``pdc_<variant>.npz``, ``ruio.npz``, ``pio.npz``, ``synthesis.npz``
(each the arrays of a design plus its JSON metadata, no pickle), ``summary.json`` (status,
certificates, resolved config, versions) and ``pole_map.png`` / ``.pdf``.

With ``$TIAGO_FTC_SYNTHESIS_CACHE`` set, finished synthesis folders are also kept there by hash
and copied into a new results folder instead of being solved again (each results folder stays
self-contained); unset, every results folder solves its own.
"""

from __future__ import annotations

import os
import shutil
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from tiago_ftc import __version__
from tiago_ftc.config.models import RobotConfig, SynthesisConfig
from tiago_ftc.io import (
    config_hash,
    package_versions,
    read_json,
    read_npz_artifact,
    write_json,
    write_npz_artifact,
)
from tiago_ftc.synthesis.stage import (
    SynthesisResult,
    UnitMapper,
    design_summary,
    pdc_stem,
    resolve_observers,
    synthesize,
)

__all__ = [
    "StoredSynthesis",
    "synthesis_key",
    "ensure_synthesis",
    "is_stored",
    "refused_controllers",
    "draw_pole_map",
    "has_pole_map",
    "pole_map_files",
    "load_synthesis",
    "shared_cache_dir",
]


@dataclass(frozen=True)
class StoredSynthesis:
    """A synthesis result and where it lives.

    Attributes
    ----------
    result : SynthesisResult
    summary : dict
        ``summary.json``: per-design status and certificates, ``hash``, ``resolved_config``.
    directory : Path
    cached : bool
        True when nothing had to be solved.
    """

    result: SynthesisResult
    summary: dict
    directory: Path
    cached: bool

    @property
    def key(self) -> str:
        return self.summary["hash"]


def synthesis_key(robot: RobotConfig, cfg: SynthesisConfig) -> tuple[str, dict]:
    """Hash and resolved input of a synthesis (robot + synthesis config + package version)."""
    resolved = {
        "robot": robot.model_dump(mode="json"),
        "synthesis": cfg.model_dump(mode="json"),
        "tiago_ftc": __version__,
    }
    return config_hash(resolved), resolved


def load_synthesis(directory: Path, variants: list[str] | None = None) -> SynthesisResult:
    """The stored result of a synthesis folder (only ``variants`` of the PDC designs if given)."""
    directory = Path(directory)
    arts = {}
    for f in sorted(directory.glob("*.npz")):
        if variants is not None and f.stem.startswith("pdc_"):
            if f.stem not in {pdc_stem(v) for v in variants}:
                continue
        arts[f.stem] = read_npz_artifact(f)
    return SynthesisResult.from_artifacts(arts)


def shared_cache_dir() -> Path | None:
    """Folder of synthesis results shared between results folders (``$TIAGO_FTC_SYNTHESIS_CACHE``)."""
    v = os.environ.get("TIAGO_FTC_SYNTHESIS_CACHE")
    return Path(v) if v else None


def _copy_tree_atomically(src: Path, dst: Path) -> bool:
    """Copy folder ``src`` to ``dst`` through a temporary sibling; False if ``dst`` appeared first."""
    dst.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{dst.name}.", dir=dst.parent))
    try:
        shutil.copytree(src, tmp, dirs_exist_ok=True)
        if dst.exists():  # a fuller copy replaces a partial one (more variants)
            old = Path(tempfile.mkdtemp(prefix=f".{dst.name}.old.", dir=dst.parent))
            os.replace(dst, old / "x")
            shutil.rmtree(old, ignore_errors=True)
        os.replace(tmp, dst)
        return True
    except OSError:  # a concurrent writer won the race: its copy is as good as ours
        return False
    finally:
        if tmp.exists():
            shutil.rmtree(tmp, ignore_errors=True)


def _from_shared(key: str, directory: Path) -> None:
    """Seed ``directory`` from the shared cache when it has this hash and the folder does not."""
    shared = shared_cache_dir()
    if shared is None or (directory / "summary.json").is_file():
        return
    src = shared / key
    if (src / "summary.json").is_file():
        _copy_tree_atomically(src, directory)


def _to_shared(key: str, directory: Path) -> None:
    shared = shared_cache_dir()
    if shared is not None:
        _copy_tree_atomically(directory, shared / key)


def pole_map_files(directory: Path) -> tuple[Path, Path]:
    """``pole_map.png`` and ``pole_map.pdf`` of a synthesis folder."""
    return Path(directory) / "pole_map.png", Path(directory) / "pole_map.pdf"


def has_pole_map(directory: Path) -> bool:
    """Both pole-map files are in the synthesis folder."""
    return all(p.is_file() for p in pole_map_files(directory))


def draw_pole_map(result: SynthesisResult, directory: Path) -> None:
    """Draw the pole map of ``result`` into its synthesis folder (atomically, fixed metadata:
    the same designs give the same files, wherever they are drawn)."""
    from tiago_ftc.evaluate.figures import plot_pole_maps  # matplotlib only when drawing
    from tiago_ftc.pipeline.figures import save_figure

    fig = plot_pole_maps(result)
    save_figure(fig, Path(directory) / "pole_map")  # laid out once, not again per file


def refused_controllers(result: SynthesisResult, controllers: list) -> dict[str, str]:
    """The controllers that need a design ``result`` lists as failed: name → which and why."""
    out = {}
    for c in controllers:
        needs = [c.variant] if c.law == "pdc" else []
        if c.observer != "none":
            needs.append(result.default_ruio if c.observer == "ruio" else c.observer)
        bad = [n for n in needs if n in result.failures]
        if bad:
            out[c.name] = "; ".join(f"needs {n}, which failed ({result.failures[n]})" for n in bad)
    return out


def is_stored(
    robot: RobotConfig, synthesis: SynthesisConfig, variants: list[str], out: Path
) -> bool:
    """Whether ``out`` already holds these designs and the config's observers
    (:func:`~tiago_ftc.synthesis.stage.resolve_observers`): nothing to solve."""
    key, _ = synthesis_key(robot, synthesis)
    directory = Path(out) / "synthesis" / key
    summary = read_json(directory / "summary.json")
    if summary is None:
        return (
            shared_cache_dir() is not None and (shared_cache_dir() / key / "summary.json").is_file()
        )
    return (
        set(variants) <= set(summary.get("controllers", {}))
        and set(resolve_observers(synthesis)) <= set(summary.get("observers", {}))
        and not summary.get("failures")
    )


def ensure_synthesis(
    *,
    robot: RobotConfig,
    synthesis: SynthesisConfig,
    variants: list[str],
    out: Path,
    force: bool = False,
    pole_map: bool = True,
    map_units: UnitMapper | None = None,
    observers: Sequence[str] = (),
) -> StoredSynthesis:
    """Make sure ``variants`` and the observers exist under ``out/synthesis/<hash>``: the
    config's (:func:`~tiago_ftc.synthesis.stage.resolve_observers`) and ``observers``, those
    the caller's controllers ask for.

    Everything is solved and verified before the first byte is written. When some designs
    fail, the verified ones are stored and the failures are listed in ``summary.json`` and in
    the result's ``failures`` (the caller refuses what needs them); when none verifies, the
    folder is left as it was and the failure is raised.

    ``pole_map`` draws the folder's ``pole_map.png``/``.pdf`` now (also for a stored synthesis
    that lacks it). A batch passes False: drawing costs 1.5–2 s of the one process that solves,
    so its figure workers draw it later (:func:`draw_pole_map`, the same files).
    ``map_units`` spreads the designs to solve over processes
    (:func:`~tiago_ftc.pipeline.workers.parallel_units`; default: this process).
    """
    key, resolved = synthesis_key(robot, synthesis)
    directory = Path(out) / "synthesis" / key
    if not force:
        _from_shared(key, directory)
    old_summary = None if force else read_json(directory / "summary.json")
    old: SynthesisResult | None = None
    if old_summary is not None:
        try:
            old = load_synthesis(directory)
        except (OSError, KeyError, ValueError):
            old, old_summary = None, None
    have = set(old.controllers) if old else set()
    wanted = resolve_observers(synthesis, list(observers))
    missing_obs = [o for o in wanted if old is None or o not in old.observers]
    missing = [v for v in variants if v not in have]
    if old is not None and not missing and not missing_obs:
        if pole_map and not has_pole_map(directory):
            draw_pole_map(old, directory)
        return StoredSynthesis(old, old_summary, directory, True)
    new = synthesize(
        robot,
        synthesis,
        missing,
        observers=missing_obs,
        map_units=map_units,
        keep_verified=True,
    )
    if not new.controllers and not new.observers:
        new.raise_failures()  # nothing verified: nothing is written
    merged = old.merged_with(new) if old is not None else new
    summary = design_summary(merged) | {
        "hash": key,
        "resolved_config": resolved,
        "versions": package_versions(),
    }
    if old_summary is not None:  # the stored designs' wall times live only in the summary
        summary["timings_s"] = old_summary.get("timings_s", {}) | summary["timings_s"]
        for group, solved in (("controllers", new.controllers), ("observers", new.observers)):
            for name, d in old_summary.get(group, {}).items():
                if name in summary[group] and name not in solved:
                    summary[group][name]["solve_time_s"] = d.get("solve_time_s", 0.0)
    directory.mkdir(parents=True, exist_ok=True)
    for stem, (arrays, meta) in merged.artifacts().items():
        write_npz_artifact(directory / f"{stem}.npz", arrays, meta)
    if pole_map:
        draw_pole_map(merged, directory)
    else:  # a stale one would show other designs
        for p in pole_map_files(directory):
            p.unlink(missing_ok=True)
    write_json(directory / "summary.json", summary)
    _to_shared(key, directory)
    return StoredSynthesis(merged, read_json(directory / "summary.json"), directory, False)
