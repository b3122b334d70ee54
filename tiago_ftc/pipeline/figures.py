"""Saving figures: PNG and PDF, atomically, with fixed metadata (same data → same files)."""

from __future__ import annotations

import io
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from tiago_ftc.evaluate.plots import FIGURE_DPI, release_layout_engine  # noqa: E402
from tiago_ftc.io import atomic_write  # noqa: E402

__all__ = ["png_bytes", "save_figure"]

_META_PNG = {"Software": "tiago-ftc"}
#: zlib level of the PNGs: the same pixels; level 3 instead of PIL's 6 writes the thesis
#: batch's 17 drawn figures in 1.66 instead of 1.81–2.13 s (its 0.48 s of deflate was a
#: quarter of the PNG time) for 8 % more bytes (2.07 against 1.91 MiB).
PNG_COMPRESS_LEVEL = 3
_META_PDF = {"Creator": "tiago-ftc", "Producer": "tiago-ftc", "CreationDate": None, "ModDate": None}


def png_bytes(fig) -> bytes:
    """The figure as PNG (:data:`FIGURE_DPI`, fixed metadata): drawn once, written and embedded
    as is."""
    release_layout_engine(fig)  # laid out already: not again by each savefig
    buf = io.BytesIO()
    fig.savefig(
        buf,
        format="png",
        metadata=_META_PNG,
        dpi=FIGURE_DPI,
        pil_kwargs={"compress_level": PNG_COMPRESS_LEVEL},
    )
    return buf.getvalue()


def save_figure(fig, path_stem: Path, *, png: bytes | None = None) -> list[Path]:
    """Save ``fig`` as ``<stem>.png`` and ``<stem>.pdf`` and close it; returns both paths.

    ``png`` is the figure's already rendered PNG (:func:`png_bytes`), written instead of drawing
    the figure a second time.
    """
    release_layout_engine(fig)
    p_png, p_pdf = Path(f"{path_stem}.png"), Path(f"{path_stem}.pdf")
    data = png if png is not None else png_bytes(fig)
    atomic_write(p_png, lambda t: t.write_bytes(data))
    atomic_write(p_pdf, lambda t: fig.savefig(t, format="pdf", metadata=_META_PDF, dpi=FIGURE_DPI))
    plt.close(fig)
    return [p_png, p_pdf]
