"""Shared figure helpers: a fixed style and byte-deterministic PNG/PDF output.

Figure modules (``replicate.<paper>.figures.<name>``) import only this, numpy and the
readers in :mod:`replicate.io`: no solver imports, so a plot rule starts fast.
"""
from __future__ import annotations

import io
from pathlib import Path

__all__ = ["pyplot", "save", "siso_response"]

STYLE = {
    "figure.dpi": 100,
    "savefig.dpi": 150,
    "font.size": 9,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "axes.spines.top": False,
    "axes.spines.right": False,
    "legend.frameon": False,
    "lines.linewidth": 1.3,
    "pdf.compression": 9,
    "svg.hashsalt": "replicate",
}


def pyplot():
    """matplotlib.pyplot on the Agg backend with the house style."""
    import matplotlib

    matplotlib.use("Agg", force=True)
    import matplotlib.pyplot as plt

    plt.rcParams.update(STYLE)
    return plt


def tight_bbox(fig):
    """The bounding box [in] that ``bbox_inches="tight"`` gives the PNG (Agg at
    ``savefig.dpi``, padded by ``savefig.pad_inches``), from one layout pass without
    rendering. ``None`` for a figure with a layout engine (its saving lays it out)."""
    import matplotlib.pyplot as plt

    if fig.get_layout_engine() is not None:
        return None
    dpi = fig.dpi
    fig.set_dpi(plt.rcParams["savefig.dpi"])
    try:
        fig.draw_without_rendering()
        return fig.get_tightbbox().padded(plt.rcParams["savefig.pad_inches"])
    finally:
        fig.set_dpi(dpi)


def save(fig, png, pdf) -> None:
    """Save ``fig`` to PNG and PDF without timestamps or version strings, atomically.

    Both formats are cropped to one tight box (:func:`tight_bbox`): one layout pass for the
    two files instead of one per file (``bbox_inches="tight"`` lays the figure out again
    for each format; ~0.3 s of a figure job)."""
    from replicate.io.atomic import atomic_write_bytes

    bbox = tight_bbox(fig) or "tight"
    for path, fmt, meta in (
        (png, "png", {"Software": None}),
        (pdf, "pdf", {"Creator": None, "Producer": None, "CreationDate": None, "ModDate": None}),
    ):
        buf = io.BytesIO()
        fig.savefig(buf, format=fmt, metadata=meta, bbox_inches=bbox)
        atomic_write_bytes(Path(path), buf.getvalue())
    import matplotlib.pyplot as plt

    plt.close(fig)


def siso_response(sysd: dict, w):
    """``C (jw I - A)^-1 B + D`` of a saved SISO system (``{A, B, C, D}`` of ``systems.json``)
    on ``w`` [rad/s] (:func:`replicate.core.lti.freqresp`; numpy only)."""
    import numpy as np

    from replicate.core.lti import freqresp

    A, B, C, D = (np.array(sysd[k], dtype=float) for k in "ABCD")
    return freqresp(A, B, C, D, w)[:, 0, 0]
