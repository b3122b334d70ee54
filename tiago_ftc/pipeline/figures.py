"""Saving figures: PNG and PDF, atomically, with fixed metadata (same data → same files).

A figure is drawn once, as vector PDF; its PNG is that PDF rasterised (PDFium, through
pypdfium2) at :data:`~tiago_ftc.evaluate.plots.FIGURE_DPI`. Both files are therefore the same
picture, and matplotlib does not draw the figure a second time for the raster (PDFium's
rendering costs a fraction of matplotlib's: docs/performance.md).
"""

from __future__ import annotations

import io
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from tiago_ftc.evaluate.plots import FIGURE_DPI, release_layout_engine  # noqa: E402
from tiago_ftc.io import atomic_write  # noqa: E402

__all__ = ["figure_files", "pdf_bytes", "png_bytes", "rasterize", "save_figure"]

_PNG_SOFTWARE = "tiago-ftc"
#: zlib level of the PNGs: the same pixels; level 3 instead of PIL's 6 deflates in about half
#: the time for a few per cent more bytes.
PNG_COMPRESS_LEVEL = 3
_META_PDF = {"Creator": "tiago-ftc", "Producer": "tiago-ftc", "CreationDate": None, "ModDate": None}


def pdf_bytes(fig) -> bytes:
    """The figure as a one-page PDF (fixed metadata, so the same figure gives the same bytes)."""
    release_layout_engine(fig)  # laid out already: not again by savefig
    buf = io.BytesIO()
    fig.savefig(buf, format="pdf", metadata=_META_PDF, dpi=FIGURE_DPI)
    return buf.getvalue()


def rasterize(pdf: bytes, dpi: float = FIGURE_DPI) -> bytes:
    """The first page of ``pdf`` as PNG at ``dpi`` (opaque RGB on white, fixed metadata).

    Parameters
    ----------
    pdf : bytes
        A PDF document (:func:`pdf_bytes`).
    dpi : float
        Pixels per inch: a figure of w × h inches becomes w·dpi × h·dpi pixels.
    """
    import pypdfium2  # the raster only: imported where figures are drawn (the workers)
    from PIL import PngImagePlugin

    info = PngImagePlugin.PngInfo()
    info.add_text("Software", _PNG_SOFTWARE)
    buf = io.BytesIO()
    doc = pypdfium2.PdfDocument(pdf)
    try:
        page = doc[0]
        w_pt, h_pt = page.get_size()
        bitmap = page.render(scale=dpi / 72.0)  # a PDF point is 1/72 inch
        image = bitmap.to_pil()  # may share the bitmap's memory: used while the bitmap lives
        # PDFium rounds a page edge of 792.0000001 px up to 793: the figure's own pixel size,
        # as matplotlib rounds it (the row or column dropped is the blank figure margin)
        size = (round(w_pt * dpi / 72.0), round(h_pt * dpi / 72.0))
        if image.size != size:
            image = image.crop((0, 0, *size))
        image.save(
            buf, format="png", pnginfo=info, dpi=(dpi, dpi), compress_level=PNG_COMPRESS_LEVEL
        )
    finally:
        doc.close()
    return buf.getvalue()


def figure_files(fig) -> tuple[bytes, bytes]:
    """``(png, pdf)`` of the figure: drawn once as PDF, the PNG rasterised from it."""
    pdf = pdf_bytes(fig)
    return rasterize(pdf), pdf


def png_bytes(fig) -> bytes:
    """The figure as PNG (:data:`FIGURE_DPI`): its PDF, rasterised."""
    return figure_files(fig)[0]


def save_figure(fig, path_stem: Path, *, files: tuple[bytes, bytes] | None = None) -> list[Path]:
    """Save ``fig`` as ``<stem>.png`` and ``<stem>.pdf`` and close it; returns both paths.

    ``files`` is the figure's already drawn ``(png, pdf)`` (:func:`figure_files`), written
    instead of drawing the figure again.
    """
    p_png, p_pdf = Path(f"{path_stem}.png"), Path(f"{path_stem}.pdf")
    png, pdf = files if files is not None else figure_files(fig)
    atomic_write(p_png, lambda t: t.write_bytes(png))
    atomic_write(p_pdf, lambda t: t.write_bytes(pdf))
    plt.close(fig)
    return [p_png, p_pdf]
