"""Compile a CasADi step function to C once and load it back (cached by its hash).

CasADi's virtual machine already runs the loop without Python per step; generated C compiled
with the system compiler is 3–4× faster again. The shared object is cached under
``$TIAGO_FTC_CACHE`` (default ``~/.cache/tiago-ftc``) by the hash of the generated source,
written atomically so that concurrent workers can share it.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import tempfile
from pathlib import Path

import casadi as ca

__all__ = ["cache_dir", "compiled", "compiler_available", "CFLAGS"]

#: No -march=native and no FMA contraction, so results do not depend on the CPU's extensions.
CFLAGS = ["-O2", "-ffp-contract=off", "-fPIC", "-shared"]


def cache_dir() -> Path:
    """Folder of compiled loops."""
    return Path(os.environ.get("TIAGO_FTC_CACHE", Path.home() / ".cache" / "tiago-ftc"))


def compiler_available() -> str | None:
    """Path of the C compiler (``$CC``, ``cc`` or ``gcc``), or None."""
    for name in (os.environ.get("CC"), "cc", "gcc"):
        if name and shutil.which(name):
            return shutil.which(name)
    return None


def compiled(fn: ca.Function) -> ca.Function:
    """The same function, generated as C, compiled and loaded with ``casadi.external``.

    Raises
    ------
    RuntimeError
        No C compiler, or compilation failed.
    """
    cc = compiler_available()
    if cc is None:
        raise RuntimeError("no C compiler found (set CC or install gcc)")
    name = fn.name()
    with tempfile.TemporaryDirectory() as tmp:
        src = Path(tmp) / f"{name}.c"
        cwd = os.getcwd()
        try:
            os.chdir(tmp)
            fn.generate(src.name)
        finally:
            os.chdir(cwd)
        code = src.read_bytes()
        key = hashlib.sha256(code + " ".join(CFLAGS).encode() + cc.encode()).hexdigest()[:20]
        target = cache_dir() / f"{name}_{key}.so"
        if not target.is_file():
            target.parent.mkdir(parents=True, exist_ok=True)
            out = Path(tmp) / "out.so"
            res = subprocess.run(
                [cc, *CFLAGS, str(src), "-o", str(out), "-lm"], capture_output=True, text=True
            )
            if res.returncode != 0:
                raise RuntimeError(f"C compilation failed: {res.stderr[-2000:]}")
            fd, part = tempfile.mkstemp(dir=target.parent, suffix=".so.part")
            os.close(fd)
            shutil.copyfile(out, part)
            os.replace(part, target)
    return ca.external(name, str(target))
