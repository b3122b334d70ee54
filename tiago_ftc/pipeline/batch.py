"""Batch experiments and ad-hoc runs: synthesize (cached) → simulate (unchanged runs skipped).

Runs go to a process pool as :class:`~tiago_ftc.pipeline.workers.RunTask` objects; each run's
files are written atomically, so an interrupted batch resumes by skipping the runs whose sidecar
carries the same input key. Every run is stored under its experiment (see
:mod:`tiago_ftc.pipeline.run_store`).
"""

from __future__ import annotations

import dataclasses
import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from tiago_ftc.config.controller import ControllerConfig, required_observers, required_variants
from tiago_ftc.config.experiment import (
    ADHOC_EXPERIMENT,
    ExperimentConfig,
    default_figures,
    referenced_file,
    resolve_relative,
)
from tiago_ftc.config.loader import load_config
from tiago_ftc.config.models import RobotConfig, SynthesisConfig
from tiago_ftc.config.names import load_controller, load_scenario
from tiago_ftc.config.scenario import ScenarioConfig
from tiago_ftc.errors import ConfigError, RefusedControllers
from tiago_ftc.io import remove_partial_files
from tiago_ftc.pipeline.compile_cache import cancel_plant_builds
from tiago_ftc.pipeline.run_store import (
    check_conflict,
    read_manifest,
    read_record,
    resolved_inputs,
    run_key,
    run_paths,
    write_manifest,
)
from tiago_ftc.pipeline.runtime import pool_map, warm_shared_pool
from tiago_ftc.pipeline.synthesis_store import (
    StoredSynthesis,
    ensure_synthesis,
    refused_controllers,
)
from tiago_ftc.pipeline.workers import (
    RunTask,
    count_plants,
    parallel_units,
    precompile,
    precompile_plants,
    run_task,
    run_tasks,
    start_plant_builds,
)
from tiago_ftc.sim.run import check_reference, check_servo_substeps, loop_spec

__all__ = ["BatchPlan", "plan_batch", "execute_batch", "simulate_runs", "simulate_one"]


@dataclass
class BatchPlan:
    """Everything a batch needs, validated before anything is written."""

    experiment: ExperimentConfig
    robot: RobotConfig
    synthesis: SynthesisConfig
    pairs: list[tuple[ScenarioConfig, ControllerConfig]]
    out: Path
    plants: list[RobotConfig | None] | None = None  # per pair; None = the design robot

    @property
    def expected(self) -> list[tuple[str, str]]:
        """(scenario, controller) names of every run."""
        return [(s.name, c.name) for s, c in self.pairs]


def plan_batch(path: Path, out: Path) -> BatchPlan:
    """Load and validate the experiment file and every config it names. Writes nothing.

    Raises
    ------
    ConfigError
        Any invalid file; two runs with the same scenario and controller names; a report
        figure naming a scenario the experiment does not run.
    """
    path = Path(path)
    exp = load_config(path, ExperimentConfig)
    base = path.resolve().parent
    here = str(path)
    robot = load_config(referenced_file(exp.robot, base, file=here, key_path="robot"), RobotConfig)
    synth = load_config(
        referenced_file(exp.synthesis, base, file=here, key_path="synthesis"), SynthesisConfig
    )
    pairs, plants, seen = [], [], {}
    for gi, g in enumerate(exp.runs):
        scen = load_scenario(resolve_relative(g.scenario, base))
        plant = None
        if g.plant is not None:
            where = f"runs[{gi}].plant"
            plant = load_config(
                referenced_file(g.plant, base, file=here, key_path=where), RobotConfig
            )
        for c in g.controllers:
            ctrl = load_controller(resolve_relative(c, base))
            if plant is not None:
                # The run's name says which plant it ran on: complete@tiago_head_urdf.
                ctrl = ctrl.model_copy(
                    update={"name": f"{ctrl.name}@{g.plant_label or plant.name}"}
                )
            name = (scen.name, ctrl.name)
            if name in seen:
                raise ConfigError(
                    f"run {scen.name}/{ctrl.name} is listed twice (runs[{seen[name]}] and "
                    f"runs[{gi}]); give one of the scenarios or controllers another name",
                    file=str(path),
                    key_path=f"runs[{gi}]",
                )
            seen[name] = gi
            pairs.append((scen, ctrl))
            plants.append(plant)
        check_reference(scen, plant or robot, synth.ts, exp.duration, file=str(path))
        check_servo_substeps(scen, plant or robot, synth.ts, file=str(path))
    required_variants(synth, [c for _, c in pairs], file=str(path))
    scen_names = {s.name for s, _ in pairs}
    if exp.report.figures is None:  # none named: the default set for these runs, in the manifest
        figs = default_figures(pairs, thesis_comparison=exp.report.thesis_comparison)
        exp = exp.model_copy(update={"report": exp.report.model_copy(update={"figures": figs})})
    for i, f in enumerate(exp.report.figures):
        if f.scenario is not None and f.scenario not in scen_names:
            raise ConfigError(
                f"scenario {f.scenario!r} is not run by this experiment "
                f"(runs: {', '.join(sorted(scen_names))})",
                file=str(path),
                key_path=f"report.figures[{i}].scenario",
            )
    return BatchPlan(exp, robot, synth, pairs, Path(out), plants)


def _task(plan_out, experiment, robot, synth, stored, scen, ctrl, seed, dur, backend, plant, fmt):
    resolved = resolved_inputs(robot, synth, scen, ctrl, seed, dur, stored.key, plant)
    spec = loop_spec(robot, synth, scen, ctrl, stored.result, plant)
    return RunTask(spec, scen, seed, dur, plan_out, experiment, resolved, backend, fmt)


#: A loop simulated for fewer samples than this in a batch runs on the ``hybrid`` backend
#: instead of being compiled whole (``backend: auto``): compiling a loop costs most of a
#: second, and the hybrid step (the controller on CasADi's VM, the plant's RK4 as generated C
#: shared by every loop of that plant) is about 4 µs per sample slower than a compiled one, so
#: compiling pays from about 140,000 samples. Every backend gives the same numbers, bit for
#: bit (tested); only time differs.
AUTO_COMPILE_SAMPLES = 140_000


def _choose_backends(tasks: list[RunTask]) -> list[RunTask]:
    """Resolve ``auto`` per loop: compiled for loops that simulate many samples, else hybrid
    (without a C compiler, auto is the VM anyway)."""
    from tiago_ftc.sim.codegen import compiler_available

    if compiler_available() is None:
        return tasks  # auto falls back to the VM anyway
    samples: dict[str, int] = {}
    keys = []
    for t in tasks:
        key = t.spec.key()
        keys.append(key)
        T = t.scenario.duration if t.duration is None else t.duration
        samples[key] = samples.get(key, 0) + int(round(T / t.spec.ts))
    out = []
    for t, key in zip(tasks, keys, strict=True):
        if t.backend == "auto":
            backend = "compiled" if samples[key] >= AUTO_COMPILE_SAMPLES else "hybrid"
            t = dataclasses.replace(t, backend=backend)
        out.append(t)
    return out


def _cost(t: RunTask) -> float:
    """Relative cost of a run: samples × RK4 sub-steps, ×10 on CasADi's VM, ×4 hybrid (×10
    with the servo chain, whose plant stays on the VM)."""
    T = t.scenario.duration if t.duration is None else t.duration
    servo = t.spec.hardware is not None and t.spec.hardware.actuator is not None
    factor = {"vm": 10.0, "hybrid": 10.0 if servo else 4.0}.get(t.backend, 1.0)
    return T / t.spec.ts * t.spec.substeps * factor


def _execute(
    tasks: list[RunTask], jobs: int, on_done, on_phase=None, on_compiled=None
) -> list[dict]:
    tasks = _choose_backends(tasks)
    compiled = [t.spec for t in tasks if t.backend == "compiled"]
    hybrid = [t.spec for t in tasks if t.backend == "hybrid"]
    if on_phase:  # whole loops to compile, and the hybrid loops' plants (built or waited for)
        on_phase("compile", len({s.key() for s in compiled}) + count_plants(hybrid))
    if compiled:
        precompile(compiled, jobs, on_compiled)
    precompile_plants(hybrid, on_compiled)
    if on_phase:
        on_phase("runs", len(tasks))
    # the longest runs first, so that no long one starts when the others are done (the rows
    # are put back in the experiment's order by the caller)
    tasks = sorted(tasks, key=_cost, reverse=True)
    rows = []
    if jobs <= 1 or len(tasks) <= 1:
        for t in tasks:
            rows.append(run_task(t))
            if on_done:
                on_done(rows[-1])
        return rows

    def done(group_rows):
        for r in group_rows:
            rows.append(r)
            if on_done:
                on_done(r)

    pool_map(run_tasks, _loop_groups(tasks, jobs), jobs, done)
    return rows


def _loop_groups(tasks: list[RunTask], jobs: int) -> list[list[RunTask]]:
    """The runs as worker tasks: the runs of one loop together, so that one worker builds it
    (building costs 0.03–0.17 s a loop, and a loop's runs sent one by one land on every worker),
    in chunks small enough to keep every worker busy; the longest first."""
    by_loop: dict[tuple, list[RunTask]] = {}
    for t in tasks:
        by_loop.setdefault((t.spec.key(), t.backend), []).append(t)
    # no task above a third of a worker's share: the last ones to finish are short
    target = sum(map(_cost, tasks)) / (3 * jobs)
    groups = []
    for g in by_loop.values():
        size = math.ceil(len(g) / max(1, math.ceil(sum(map(_cost, g)) / target)))
        groups += [g[i : i + size] for i in range(0, len(g), size)]
    return sorted(groups, key=lambda g: sum(map(_cost, g)), reverse=True)


def _phase_times(marks: dict[str, float], t0: float) -> dict[str, float]:
    """Wall time of each phase, s: from its start to the next one's (the last: to now)."""
    end = time.perf_counter()
    names = sorted(marks, key=marks.get)
    starts = [marks[n] for n in names] + [end]
    out = {"setup": (starts[0] if names else end) - t0}
    out |= {n: starts[i + 1] - starts[i] for i, n in enumerate(names)}
    return out


def _manifest(name, title, report, runs: list[dict], synthesis: StoredSynthesis) -> dict:
    return {
        "name": name,
        "title": title,
        "report": report,
        "synthesis_hash": synthesis.key,
        "runs": [
            {"scenario": r["scenario"], "controller": r["controller"], "key": r["key"]}
            for r in runs
        ],
    }


# Over 100 lines on purpose: the batch's phases (synthesis, compile, runs, manifest) share the
# plan, the progress callbacks and the phase marks; each phase is a few lines.
def execute_batch(
    plan: BatchPlan,
    *,
    jobs: int = 1,
    duration: float | None = None,
    backend: str = "auto",
    trace_format: str = "parquet",
    on_done: Callable[[dict], None] | None = None,
    on_phase: Callable[[str, int], None] | None = None,
    on_compiled: Callable[[str], None] | None = None,
) -> dict:
    """Synthesize, then run every pair whose inputs changed; write the experiment's manifest.

    Traces are stored as ``trace_format`` (:data:`~tiago_ftc.pipeline.run_store.TRACE_FORMATS`);
    a stored run in the other format is simulated again.

    ``on_phase(name, total)`` is told ``"synthesis"``, ``"compile"`` (the number of loops to
    compile) and ``"runs"`` (the number of runs to simulate) as each phase starts;
    ``on_compiled(key)`` as each loop is compiled (progress).

    A listed run whose stored key differs (the experiment's definition changed) is simulated
    again and replaced: the experiment owns its runs.

    Returns
    -------
    dict
        ``experiment``, ``synthesis`` (hash, cached, dir), ``runs`` (summaries, skipped ones
        flagged), ``wall_time_s``, ``phases_s`` (wall time of ``setup``, ``synthesis``,
        ``compile`` and ``runs``, s).

    A run that diverged is stored and reported in ``runs`` like the others
    (:func:`~tiago_ftc.sim.run.divergence_error` turns them into the exit-4 error).
    """
    t0 = time.perf_counter()
    marks: dict[str, float] = {}

    def phase(which: str, total: int) -> None:
        marks[which] = time.perf_counter()
        if on_phase:
            on_phase(which, total)

    out, name = plan.out, plan.experiment.name
    remove_partial_files(out / name)
    dur = duration if duration is not None else plan.experiment.duration
    variants = required_variants(plan.synthesis, [c for _, c in plan.pairs])
    plants = plan.plants or [None] * len(plan.pairs)
    tasks_ahead = any(
        not all(p.is_file() for p in run_paths(out, name, sc.name, c.name, trace_format))
        for sc, c in plan.pairs
    )
    if tasks_ahead:
        # runs to simulate: the workers start up, and the plants of the hybrid loops compile
        # in the background, while the synthesis runs (the loops of a plant share its library)
        warm_shared_pool(synthesis=True)
        if backend in ("auto", "hybrid"):
            start_plant_builds(
                [
                    (plant or plan.robot, plan.synthesis.ts, scen.substeps, scen.hardware)
                    for (scen, _), plant in zip(plan.pairs, plants, strict=True)
                ]
            )
    phase("synthesis", 1)
    try:
        stored = ensure_synthesis(
            robot=plan.robot,
            synthesis=plan.synthesis,
            variants=variants,
            observers=required_observers(plan.synthesis, [c for _, c in plan.pairs]),
            out=out,
            pole_map=False,  # drawn by the figure workers (evaluation)
            # with runs to simulate the pool is warm: it solves part of the designs
            map_units=parallel_units(plan.robot, plan.synthesis, jobs) if tasks_ahead else None,
        )
    except BaseException:
        cancel_plant_builds()  # an infeasible synthesis or Ctrl-C: no compiler left running
        raise
    refused = refused_controllers(stored.result, [c for _, c in plan.pairs])
    if refused:  # an experiment's report needs all its runs: refused before any is made
        cancel_plant_builds()
        raise RefusedControllers(refused)
    seed = plan.experiment.seed
    tasks, results = [], []
    for (scen, ctrl), plant in zip(plan.pairs, plants, strict=True):
        t = _task(
            out,
            name,
            plan.robot,
            plan.synthesis,
            stored,
            scen,
            ctrl,
            seed,
            dur,
            backend,
            plant,
            trace_format,
        )
        csv, side = run_paths(out, name, scen.name, ctrl.name, trace_format)
        rec = read_record(side)
        if rec is not None and rec.key == run_key(t.resolved) and csv.is_file():
            results.append(rec.summary(str(csv), str(side), skipped=True))
            if on_done:
                on_done(results[-1])
            continue
        tasks.append(t)
    try:
        results += _execute(tasks, jobs, on_done, phase, on_compiled)
    except KeyboardInterrupt:
        cancel_plant_builds()
        # a worker terminated mid-write leaves its temporary file: nothing partial stays
        remove_partial_files(out / name)
        raise
    order = {p: i for i, p in enumerate(plan.expected)}
    results.sort(key=lambda r: order[(r["scenario"], r["controller"])])
    write_manifest(
        out,
        name,
        _manifest(
            name,
            plan.experiment.title,
            plan.experiment.report.model_dump(mode="json"),
            results,
            stored,
        ),
    )
    res = {
        "experiment": name,
        "synthesis": {"hash": stored.key, "cached": stored.cached, "dir": str(stored.directory)},
        "runs": results,
        "wall_time_s": time.perf_counter() - t0,
        "phases_s": _phase_times(marks, t0),
    }
    return res


def simulate_runs(
    *,
    scenario: ScenarioConfig,
    controllers: list[ControllerConfig],
    robot: RobotConfig,
    synthesis: SynthesisConfig,
    out: Path,
    experiment: str = ADHOC_EXPERIMENT,
    seed: int = 0,
    duration: float | None = None,
    backend: str = "auto",
    replace: bool = False,
    plant: RobotConfig | None = None,
    trace_format: str = "parquet",
) -> dict:
    """Ad-hoc runs of one scenario, stored under ``experiment`` (default ``adhoc``), their
    traces as ``trace_format``.

    With ``plant`` the runs are simulated on that robot while the controllers are designed on
    ``robot`` (a structural mismatch); their names get the suffix ``@<plant name>``.

    Every conflict is checked before anything is written: a stored run of the same name with
    other inputs is refused unless ``replace``.

    Returns
    -------
    dict
        ``experiment``, ``runs`` (summaries).

    Raises
    ------
    RunConflictError
        A run of the same name exists with other inputs and ``replace`` is False.

    A diverged run is stored and reported in ``runs`` like the others.
    """
    variants = required_variants(synthesis, controllers)
    check_reference(scenario, plant or robot, synthesis.ts, duration)  # before anything is written
    check_servo_substeps(scenario, plant or robot, synthesis.ts)
    stored = ensure_synthesis(
        robot=robot,
        synthesis=synthesis,
        variants=variants,
        observers=required_observers(synthesis, controllers),
        out=out,
    )
    # a failed design refuses only the controllers that need it, by name
    refused = refused_controllers(stored.result, controllers)
    controllers = [c for c in controllers if c.name not in refused]
    if not controllers:
        raise RefusedControllers(refused)
    if plant is not None:
        controllers = [c.model_copy(update={"name": f"{c.name}@{plant.name}"}) for c in controllers]
    tasks = [
        _task(
            out,
            experiment,
            robot,
            synthesis,
            stored,
            scenario,
            c,
            seed,
            duration,
            backend,
            plant,
            trace_format,
        )
        for c in controllers
    ]
    if not replace:
        for t in tasks:
            check_conflict(
                out, experiment, scenario.name, t.spec.controller.name, run_key(t.resolved)
            )
    rows = _execute(tasks, 1, None)
    manifest = read_manifest(out, experiment) or _manifest(
        experiment, f"tiago-ftc: {experiment} runs", {}, [], stored
    )
    listed = {(r["scenario"], r["controller"]): r for r in manifest["runs"]}
    for r in rows:
        listed[(r["scenario"], r["controller"])] = {
            "scenario": r["scenario"],
            "controller": r["controller"],
            "key": r["key"],
        }
    manifest["runs"] = list(listed.values())
    manifest["synthesis_hash"] = stored.key
    write_manifest(out, experiment, manifest)
    if refused:
        raise RefusedControllers(refused, ran=len(rows))
    return {"experiment": experiment, "runs": rows}


def simulate_one(
    *,
    robot: RobotConfig,
    synthesis: SynthesisConfig,
    scenario: ScenarioConfig,
    controller: ControllerConfig,
    designs,
    seed: int = 0,
    duration: float | None = None,
    backend: str = "auto",
):
    """One run in memory (nothing stored): the Python API behind a single ``simulate``.

    Parameters
    ----------
    designs : SynthesisResult
        E.g. ``ensure_synthesis(...).result``.

    Returns
    -------
    RunResult
    """
    from tiago_ftc.pipeline.workers import build_loop
    from tiago_ftc.sim.run import simulate

    spec = loop_spec(robot, synthesis, scenario, controller, designs)
    if scenario.plant.engine == "mujoco":  # its payload bodies and hands are MuJoCo's
        from tiago_ftc.pipeline.compile_cache import native
        from tiago_ftc.sim.mujoco_plant import run_on_mujoco

        return run_on_mujoco(spec, scenario, seed=seed, duration=duration, compile=native)
    loop = build_loop(spec, backend)
    return simulate(
        loop, scenario, robot=robot, controller=controller.name, seed=seed, duration=duration
    )
