"""Architecture guards: the import contract holds and only the disk layers write files."""

from __future__ import annotations

import ast
import shutil
import subprocess
import sys
from pathlib import Path

PKG = Path(__file__).resolve().parents[1] / "tiago_ftc"
#: Call names that write to, or change, the file system.
WRITERS = {
    "to_csv", "to_parquet", "savefig", "savez", "savez_compressed", "save", "mkdir", "unlink",
    "rmdir", "rmtree", "replace", "rename", "write_text", "write_bytes", "copyfile", "copy",
    "atomic_write", "atomic_write_text", "write_json", "write_npz_artifact", "mkstemp",
    "generate",  # casadi Function.generate writes a C file (CodeGenerator.dump only returns it)
}  # fmt: skip
ALLOWED = ("pipeline", "cli", "io.py")


def _writes(path: Path) -> list[str]:
    tree = ast.parse(path.read_text())
    hits = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Call):
            f = node.func
            name = f.attr if isinstance(f, ast.Attribute) else getattr(f, "id", None)
            base = getattr(getattr(f, "value", None), "id", None)
            if name in ("replace", "copy") and base not in ("os", "shutil"):
                continue  # str.replace, dict.copy: not file operations
            if name in WRITERS:
                hits.append(f"{path.relative_to(PKG)}:{node.lineno} {name}")
            if name == "open" and any(
                isinstance(a, ast.Constant)
                and isinstance(a.value, str)
                and set(a.value) & set("wax+")
                for a in node.args[1:2]
            ):
                hits.append(f"{path.relative_to(PKG)}:{node.lineno} open for writing")
    return hits


def test_no_file_system_write_outside_the_disk_layers():
    offenders = []
    for p in sorted(PKG.rglob("*.py")):
        rel = p.relative_to(PKG)
        if rel.parts[0] in ALLOWED:
            continue
        offenders += _writes(p)
    assert offenders == []


def test_the_scanner_finds_a_write(tmp_path):
    bad = PKG / "_probe_tmp.py"
    try:
        bad.write_text(
            "import os\nimport pandas as pd\npd.DataFrame().to_csv('x.csv')\nopen('y', 'w')\n"
            "os.replace('a', 'b')\n'x'.replace('a', 'b')\n"
        )
        assert len(_writes(bad)) == 3
    finally:
        bad.unlink()


def test_import_contract_holds():
    exe = str(Path(sys.executable).parent / "lint-imports")  # a dev dependency
    exe = exe if Path(exe).exists() else shutil.which("lint-imports")
    res = subprocess.run([exe, "--no-cache"], capture_output=True, text=True, cwd=PKG.parent)
    assert res.returncode == 0, res.stdout[-3000:]
    assert "1 kept, 0 broken" in res.stdout


def test_simulating_never_imports_the_solver():
    """cvxpy is imported on first use: a sweep worker or a simulation that loads stored designs
    does not pay its half second of import; its status strings are cvxpy's own."""
    import subprocess
    import sys

    code = (
        "import sys, tiago_ftc.pipeline.workers, tiago_ftc.pipeline.synthesis_store; "
        "print('cvxpy' in sys.modules)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"
    import cvxpy as cp

    from tiago_ftc.synthesis import lmi

    assert lmi._OK == {cp.OPTIMAL, cp.OPTIMAL_INACCURATE}
    assert lmi._CERTIFIED_INFEASIBLE == {cp.INFEASIBLE, cp.INFEASIBLE_INACCURATE}
    assert lmi.cp.Variable is cp.Variable
