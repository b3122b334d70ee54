"""Compile closed-loop steps to shared objects, cached by the hash of source, flags and compiler.

The cache lives under ``$TIAGO_FTC_CACHE`` (default ``~/.cache/tiago-ftc``); each library is
written to a temporary file and renamed into place, so concurrent workers can share it.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import tempfile
from pathlib import Path

import casadi as ca

from tiago_ftc.sim.codegen import CompiledLoop, compiler_available, generate_source, loop_cflags

__all__ = ["cache_dir", "compile_loop", "select_compiler"]


def cache_dir() -> Path:
    """Folder of compiled loops."""
    return Path(os.environ.get("TIAGO_FTC_CACHE", Path.home() / ".cache" / "tiago-ftc"))


def compile_loop(step: ca.Function, premises: ca.Function | None = None) -> CompiledLoop:
    """Generate C for ``step`` plus the horizon driver, compile (or reuse), load.

    With ``premises`` (``s -> z``) the library also gets the batch driver of sweeps.

    Raises
    ------
    RuntimeError
        No C compiler, or compilation failed.
    """
    cc = compiler_available()
    if cc is None:
        raise RuntimeError("no C compiler found (set CC or install gcc)")
    name = step.name()
    code = generate_source(step, premises)
    flags = loop_cflags()
    key = hashlib.sha256((code + " ".join(flags) + cc).encode()).hexdigest()[:20]
    target = cache_dir() / f"{name}_{key}.so"
    if not target.is_file():
        target.parent.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryDirectory() as tmp:
            src = Path(tmp) / f"{name}.c"
            src.write_text(code)
            out = Path(tmp) / "out.so"
            res = subprocess.run(
                [cc, *flags, str(src), "-o", str(out), "-lm"], capture_output=True, text=True
            )
            if res.returncode != 0:
                raise RuntimeError(f"C compilation failed: {res.stderr[-2000:]}")
            fd, part = tempfile.mkstemp(dir=target.parent, suffix=".so.part")
            os.close(fd)
            shutil.copyfile(out, part)
            os.replace(part, target)
    n_prem = 0 if premises is None else premises.size1_out(0)
    return CompiledLoop(target, step.size1_in(0), step.size1_in(1), step.size1_out(1), n_prem)


def select_compiler(backend: str):
    """The ``compiler`` argument of ``build_closed_loop`` for a backend name.

    ``compiled``: generated C (cached); ``vm``: None (CasADi's virtual machine); ``auto``:
    compiled when a C compiler is available, else the VM.
    """
    if backend not in ("auto", "compiled", "vm"):
        raise ValueError(f"unknown backend {backend!r}; expected auto, compiled or vm")
    if backend == "vm" or (backend == "auto" and compiler_available() is None):
        return None
    return compile_loop
