"""Compile closed-loop steps to shared objects, cached by the hash of source, flags and compiler.

The cache lives under ``$TIAGO_FTC_CACHE`` (default ``~/.cache/tiago-ftc``); each library is
written to a temporary file and renamed into place, so concurrent workers can share it.
"""

from __future__ import annotations

import functools
import hashlib
import os
import platform
import shutil
import signal
import subprocess
import tempfile
from pathlib import Path

import casadi as ca

from tiago_ftc.io import canonical_json
from tiago_ftc.sim.codegen import (
    CompiledLoop,
    compiler_available,
    generate_source,
    generate_sources,
    loop_cflags,
)

__all__ = [
    "BACKENDS",
    "build_library",
    "cache_dir",
    "cancel_plant_builds",
    "compile_loop",
    "lane_plan",
    "compile_plant",
    "loop_compilers",
    "plant_cflags",
    "plant_key",
    "spec_plant",
    "start_library_build",
    "start_plant_build",
]

#: Simulation backends: ``compiled`` (the whole step as generated C), ``hybrid`` (the
#: controller on CasADi's VM, the plant as generated C shared by every loop of that plant),
#: ``vm`` (CasADi's VM only) and ``auto`` (a batch picks compiled or hybrid by how many samples
#: a loop simulates, a single loop is compiled; the VM without a C compiler). The same numbers,
#: bit for bit, from each (tested); only time differs.
BACKENDS = ("auto", "compiled", "hybrid", "vm")


def cache_dir() -> Path:
    """Folder of compiled loops."""
    return Path(os.environ.get("TIAGO_FTC_CACHE", Path.home() / ".cache" / "tiago-ftc"))


class _Build:
    """A compilation running in the background (:func:`start_plant_build`)."""

    def __init__(self, cc: str, flags: list[str], code: str, name: str, target: Path):
        self.target = target
        self._tmp = tempfile.TemporaryDirectory()
        src = Path(self._tmp.name) / f"{name}.c"
        src.write_text(code)
        self._out = Path(self._tmp.name) / "out.so"
        self._proc = subprocess.Popen(
            [cc, *flags, str(src), "-o", str(self._out), "-lm"],
            stdout=subprocess.DEVNULL,
            stderr=subprocess.PIPE,
            text=True,
        )

    def cancel(self) -> None:
        """Stop the compiler and drop its output."""
        try:
            if self._proc.poll() is None:
                self._proc.kill()
            self._proc.communicate()
        finally:
            self._tmp.cleanup()

    def finish(self) -> Path:
        """Wait, then move the library into the cache."""
        try:
            _, err = self._proc.communicate()
            _check_compiler(self._proc.returncode, err)
            _install(self._out, self.target)
        finally:
            self._tmp.cleanup()
        return self.target


def _check_compiler(returncode: int, err: str) -> None:
    """A compiler that failed: RuntimeError; one killed by a Ctrl-C (it shares the terminal's
    process group): the Ctrl-C, so that the command stops as it does for one (exit 130)."""
    if returncode == -signal.SIGINT:
        raise KeyboardInterrupt
    if returncode != 0:
        raise RuntimeError(f"C compilation failed: {err[-2000:]}")


#: Background builds of this process, by target library.
_PENDING: dict[Path, _Build] = {}


def _install(built: Path, target: Path) -> None:
    """Copy a built library into the cache atomically (concurrent workers may share it)."""
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, part = tempfile.mkstemp(dir=target.parent, suffix=".so.part")
    os.close(fd)
    shutil.copyfile(built, part)
    os.replace(part, target)


def plant_cflags() -> list[str]:
    """Flags of the hybrid backend's plant libraries: -O1 unless ``$TIAGO_FTC_OPT_LEVEL`` sets a
    level. A hybrid step's time is the controller's on CasADi's VM, so -O2's extra 0.2 s of gcc
    per plant bought no measurable run time (the thesis batch, docs/architecture.md); the
    same bits either way (no FMA contraction)."""
    flags = loop_cflags()
    return flags if "TIAGO_FTC_OPT_LEVEL" in os.environ else ["-O1", *flags[1:]]


def _target(
    name: str, code: str | list[str], flags: list[str] | None = None
) -> tuple[str, list[str], Path]:
    """Compiler, flags (default :func:`~tiago_ftc.sim.codegen.loop_cflags`) and cached library
    path of C source ``code`` (one file, or several linked into one library)."""
    cc = compiler_available()
    if cc is None:
        raise RuntimeError("no C compiler found (set CC or install gcc)")
    flags = (loop_cflags() if flags is None else list(flags)) + isa_cflags()
    text = code if isinstance(code, str) else "\n/* next file */\n".join(code)
    key = hashlib.sha256((text + " ".join(flags) + cc).encode()).hexdigest()[:20]
    return cc, flags, cache_dir() / f"{name}_{key}.so"


def _compile_files(cc: str, flags: list[str], sources: list[str], tmp: Path) -> Path:
    """Compile ``sources`` at once, one gcc per file (each on its own core), then link them
    into one shared library; returns its path in ``tmp``."""
    objs, procs = [], []
    compile_flags = [f for f in flags if f != "-shared"]
    for i, code in enumerate(sources):
        src = tmp / f"part{i}.c"
        src.write_text(code)
        objs.append(tmp / f"part{i}.o")
        procs.append(
            subprocess.Popen(
                [cc, *compile_flags, "-c", str(src), "-o", str(objs[-1])],
                stdout=subprocess.DEVNULL,
                stderr=subprocess.PIPE,
                text=True,
            )
        )
    errors = [p.communicate()[1] for p in procs]
    for p, err in zip(procs, errors, strict=True):
        _check_compiler(p.returncode, err)
    out = tmp / "out.so"
    res = subprocess.run(
        [cc, *flags, *map(str, objs), "-o", str(out), "-lm"], capture_output=True, text=True
    )
    if res.returncode != 0:
        raise RuntimeError(f"linking failed: {res.stderr[-2000:]}")
    return out


def build_library(name: str, code: str | list[str], flags: list[str] | None = None) -> Path:
    """The shared object of C source ``code``: from the cache, from a background build of
    this process, or compiled into the cache now. Several sources (a list) are compiled in
    parallel and linked into one library.

    Raises
    ------
    RuntimeError
        No C compiler, or the compilation failed.
    """
    cc, flags, target = _target(name, code, flags)
    pending = _PENDING.pop(target, None)
    if pending is not None:
        return pending.finish()
    if not target.is_file() and not isinstance(code, str):
        with tempfile.TemporaryDirectory() as tmp:
            _install(_compile_files(cc, flags, list(code), Path(tmp)), target)
    if not target.is_file():
        with tempfile.TemporaryDirectory() as tmp:
            src = Path(tmp) / f"{name}.c"
            src.write_text(code)
            out = Path(tmp) / "out.so"
            res = subprocess.run(
                [cc, *flags, str(src), "-o", str(out), "-lm"], capture_output=True, text=True
            )
            _check_compiler(res.returncode, res.stderr)
            _install(out, target)
    return target


def _plant_source(plant: ca.Function) -> str:
    cg = ca.CodeGenerator(f"{plant.name()}.c")
    cg.add(plant)
    return cg.dump()


def cancel_plant_builds() -> int:
    """Stop this process's background builds (the batch failed or was interrupted before it
    needed them); returns how many were running or unclaimed."""
    pending = list(_PENDING.values())
    _PENDING.clear()
    for b in pending:
        b.cancel()
    return len(pending)


def start_plant_build(plant: ca.Function) -> bool:
    """Start compiling ``plant`` (as :func:`compile_plant` would) in the background, unless it
    is cached or already building; :func:`compile_plant` later waits for it. Returns whether a
    build was started."""
    return start_library_build(plant.name(), _plant_source(plant), plant_cflags())


def start_library_build(name: str, code: str, flags: list[str] | None = None) -> bool:
    """Start compiling C source ``code`` in the background, unless its library is cached or
    already building; :func:`build_library` later waits for it and installs it. Returns
    whether a build was started (False without a C compiler too)."""
    if compiler_available() is None:
        return False
    cc, flags, target = _target(name, code, flags)
    if target.is_file() or target in _PENDING:
        return False
    _PENDING[target] = _Build(cc, flags, code, name, target)
    return True


@functools.cache
def lane_plan() -> tuple[int, str | None]:
    """Runs per vector step of a sweep's batch driver, and the GCC target of that step.

    Eight lanes with AVX2 where this CPU has it (AVX2's round instruction makes the plant's
    ``floor`` a vector operation too), else two (SSE2, baseline x86-64 and NEON;
    ``floor`` per lane). Read from ``/proc/cpuinfo``: the library is built for the machine
    that runs it, and its cache key (the source) differs where the plan does.
    """
    return (8, "avx2") if "avx2" in _cpu_flags() else (2, None)


@functools.cache
def _cpu_flags() -> frozenset[str]:
    """This CPU's feature flags (``/proc/cpuinfo``; none where it cannot be read)."""
    try:
        info = Path("/proc/cpuinfo").read_text()
    except OSError:
        return frozenset()
    return frozenset(next((ln for ln in info.splitlines() if ln.startswith("flags")), "").split())


def isa_cflags() -> list[str]:
    """``-msse4.1`` on an x86-64 CPU that has it, else nothing: ``floor`` (three of them in
    each of the plant's arithmetic sines, :mod:`tiago_ftc.model.trig`) becomes one ``roundsd``
    instead of baseline x86-64's branchy sequence. ``floor`` is exact either way, so the numbers do not change; the flag is part of
    the compile-cache key, so a CPU without SSE4.1 sharing the cache builds its own library."""
    is_x86 = platform.machine().lower() in ("x86_64", "amd64")
    return ["-msse4.1"] if is_x86 and "sse4_1" in _cpu_flags() else []


def compile_loop(
    step: ca.Function, premises: ca.Function | None = None, *, batched: bool = False
) -> CompiledLoop:
    """Generate C for ``step`` plus the horizon driver, compile (or reuse), load.

    With ``premises`` (``s -> z``) the library also gets the batch driver of sweeps; with
    ``batched``, one that steps several runs per call (:func:`lane_plan`; its vector step
    costs ≈ 0.9 s more compilation, so only large sweeps ask for it).

    Raises
    ------
    RuntimeError
        No C compiler, or compilation failed.
    """
    lanes, cpu = lane_plan() if batched and premises is not None else (1, None)
    target = None
    if lanes > 1:
        # the vector step in a file of its own, compiled beside the rest (≈ 1 s less wall
        # than one file); else in the one file
        split = generate_sources(step, premises, lanes, cpu)
        for code in ([split] if split else []) + [generate_source(step, premises, lanes, cpu)]:
            try:
                target = build_library(step.name(), code)
                break
            except RuntimeError:
                # a compiler without GCC's vector extensions or target attributes: at
                # last one lane, the same numbers
                target = None
    if target is None:
        target = build_library(step.name(), generate_source(step, premises))
    n_prem = 0 if premises is None else premises.size1_out(0)
    return CompiledLoop(target, step.size1_in(0), step.size1_in(1), step.size1_out(1), n_prem)


def compile_plant(plant: ca.Function) -> ca.Function:
    """``plant`` (an SX function) as generated C, compiled (or reused) and loaded as a CasADi
    ``external``: the same function, evaluated natively inside a VM-run step.

    Raises
    ------
    RuntimeError
        No C compiler, or compilation failed.
    """
    lib = build_library(plant.name(), _plant_source(plant), plant_cflags())
    return ca.external(plant.name(), str(lib))


def native(fn: ca.Function) -> ca.Function:
    """``fn`` compiled (cached, :func:`compile_plant`), or as it is without a C compiler: the
    same numbers either way (generated C does the VM's operations in its order)."""
    from tiago_ftc.sim.codegen import compiler_available

    return compile_plant(fn) if compiler_available() else fn


_PLANTS: dict[str, ca.Function] = {}  # this process's loaded plants, by plant key


def plant_key(robot, ts: float, substeps: int, hardware) -> str:
    """What a loop's plant depends on: the simulated robot, sample time, sub-steps and, with a
    servo in the loop, the true actuator and its friction smoothing (canonical JSON; the
    sensors, latency and controller side are not the plant's)."""
    hw = hardware if hardware is not None and hardware.actuator is not None else None
    return canonical_json(
        {
            "plant": robot.model_dump(mode="json"),
            "ts": ts,
            "substeps": substeps,
            # the plant side of the servo: the true actuator and its friction smoothing
            "servo": None
            if hw is None
            else [hw.actuator.model_dump(mode="json"), hw.friction_smoothing_velocity],
        }
    )


def spec_plant(spec) -> ca.Function:
    """The compiled plant of a loop spec, loaded once per process (every loop of that plant
    shares it; the ``hybrid`` backend's ``plant_compiler``)."""
    from tiago_ftc.sim.closed_loop import plant_step_function

    key = plant_key(spec.plant_robot, spec.ts, spec.substeps, spec.hardware)
    if key not in _PLANTS:
        _PLANTS[key] = compile_plant(
            plant_step_function(spec.plant_robot, spec.ts, spec.substeps, spec.hardware)
        )
    return _PLANTS[key]


def loop_compilers(backend: str, *, batched: bool = False) -> dict:
    """The ``compiler`` and ``plant_compiler`` arguments of ``build_closed_loop`` for a backend.

    ``compiled``: the whole step as generated C (cached); ``hybrid``: the plant alone (falls
    back to the VM without a compiler); ``vm``: neither; ``auto``: compiled when a C compiler
    is available, else the VM. ``batched``: the compiled batch driver steps several runs per
    call (sweeps; :func:`compile_loop`).
    """
    if backend not in BACKENDS:
        raise ValueError(f"unknown backend {backend!r}; expected {', '.join(BACKENDS)}")
    have_cc = compiler_available() is not None
    if backend == "compiled" or (backend == "auto" and have_cc):
        compiler = functools.partial(compile_loop, batched=True) if batched else compile_loop
        return {"compiler": compiler, "plant_compiler": None}
    if backend == "hybrid" and have_cc:
        return {"compiler": None, "plant_compiler": spec_plant}
    return {"compiler": None, "plant_compiler": None}
