"""Saving figures: PNG and PDF, atomically, with fixed metadata (same data → same files)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from tiago_ftc.io import atomic_write  # noqa: E402

__all__ = ["save_figure"]

_META_PNG = {"Software": "tiago-ftc"}
_META_PDF = {"Creator": "tiago-ftc", "Producer": "tiago-ftc", "CreationDate": None, "ModDate": None}


def save_figure(fig, path_stem: Path) -> list[Path]:
    """Save ``fig`` as ``<stem>.png`` and ``<stem>.pdf`` and close it; returns both paths."""
    out = []
    for ext, meta in (("png", _META_PNG), ("pdf", _META_PDF)):
        p = Path(f"{path_stem}.{ext}")
        atomic_write(p, lambda t, e=ext, m=meta: fig.savefig(t, format=e, metadata=m, dpi=120))
        out.append(p)
    plt.close(fig)
    return out
