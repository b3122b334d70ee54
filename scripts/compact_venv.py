"""Make a freshly installed virtual environment lean without removing anything it runs.

``make install`` installs with ``pip install --no-compile`` and then calls this script, which

1. compiles the bytecode of every module except the packages' own test suites
   (``…/tests/…``): those are never imported by ``tiago-ftc`` but their ``.pyc`` files are
   about 57 MB of a pip-compiled install;
2. replaces byte-identical copies of a file by hard links to one copy. Wheels cannot carry
   symbolic links, so CasADi ships every shared library two or three times
   (``libX.so``, ``libX.so.3.7``, ``libX.so.3.7.2``), about 136 MB of duplicates.

Both steps change no file's content: an import finds the same code, ``pip uninstall`` and
``pip check`` still work (RECORD hashes are content hashes), and running the script twice is
harmless.

Usage: ``python scripts/compact_venv.py VENV``
"""

from __future__ import annotations

import compileall
import hashlib
import os
import re
import sys
from collections import defaultdict
from pathlib import Path

# only files this large are worth a hash: the duplicates that matter are shared libraries
MIN_BYTES = 64 * 1024
TEST_DIRS = re.compile(r"[\\/]tests?[\\/]")


def compile_bytecode(site: Path) -> bool:
    """Compile every module under ``site`` except test suites; True when all compiled."""
    return bool(compileall.compile_dir(site, quiet=1, workers=0, rx=TEST_DIRS))


def link_duplicates(root: Path) -> int:
    """Hard-link byte-identical regular files under ``root``; return the bytes freed."""
    by_size: dict[int, list[Path]] = defaultdict(list)
    for path in root.rglob("*"):
        if path.is_file() and not path.is_symlink():
            size = path.stat().st_size
            if size >= MIN_BYTES:
                by_size[size].append(path)
    freed = 0
    for size, paths in by_size.items():
        if len(paths) < 2:
            continue
        first: dict[str, Path] = {}
        for path in sorted(paths):
            digest = hashlib.sha256(path.read_bytes()).hexdigest()
            keep = first.setdefault(digest, path)
            if keep == path or keep.stat().st_ino == path.stat().st_ino:
                continue
            # link beside the target, then rename over it: the file never goes missing
            tmp = path.with_name(path.name + ".compact-tmp")
            os.link(keep, tmp)
            os.replace(tmp, path)
            freed += size
    return freed


def main(argv: list[str]) -> int:
    if len(argv) != 1:
        print("usage: compact_venv.py VENV", file=sys.stderr)
        return 2
    venv = Path(argv[0])
    sites = sorted(venv.glob("lib/python*/site-packages"))
    if not sites:
        print(f"compact_venv: no site-packages under {venv}", file=sys.stderr)
        return 2
    # like pip's own compile step, a module that does not compile (a template, code for
    # another Python) is left to the interpreter: it is reported, not fatal
    if not all(compile_bytecode(site) for site in sites):
        print("compact_venv: some modules did not compile (see above)", file=sys.stderr)
    freed = sum(link_duplicates(site) for site in sites)
    print(
        "compact_venv: bytecode compiled (test suites skipped), "
        f"{freed / 1e6:.0f} MB of duplicate files hard-linked"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
