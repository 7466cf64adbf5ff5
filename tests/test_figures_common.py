"""figures_common.save: one tight box for both files, the PNG identical to matplotlib's own
bbox_inches="tight", the PDF page within a fraction of a point of its own tight box."""
import io
import re

import numpy as np


def _figure():
    from replicate.figures_common import pyplot

    plt = pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(6, 2.5))
    w = np.logspace(-2, 3, 200)
    axes[0].loglog(w, 1 / (1 + w ** 2), label=r"$|g(j\omega)|$")
    axes[0].set_xlabel(r"$\omega$ [rad/s]")
    axes[0].legend()
    axes[1].plot(w, np.sin(w), label="a long legend entry that sticks out")
    axes[1].legend(loc="upper left", bbox_to_anchor=(0.8, 1.2))
    fig.suptitle("title")
    return plt, fig


def _mediabox(pdf: bytes):
    return [float(v) for v in re.search(rb"/MediaBox \[ ([^\]]+) \]", pdf).group(1).split()]


def test_save_png_is_matplotlibs_tight_png_and_pdf_page_agrees(tmp_path):
    from replicate.figures_common import save

    plt, fig = _figure()
    ref_png, ref_pdf = io.BytesIO(), io.BytesIO()
    fig.savefig(ref_png, format="png", metadata={"Software": None}, bbox_inches="tight")
    fig.savefig(ref_pdf, format="pdf", metadata={"Creator": None, "Producer": None, "CreationDate": None,
                                                 "ModDate": None}, bbox_inches="tight")
    save(fig, tmp_path / "f.png", tmp_path / "f.pdf")
    assert (tmp_path / "f.png").read_bytes() == ref_png.getvalue()
    ours, ref = _mediabox((tmp_path / "f.pdf").read_bytes()), _mediabox(ref_pdf.getvalue())
    assert ours[2] > 400 and np.allclose(ours, ref, atol=0.5)  # [pt]; Agg vs PDF text extents


def test_save_with_a_layout_engine_keeps_tight_saving(tmp_path):
    from replicate.figures_common import pyplot, save, tight_bbox

    plt = pyplot()
    fig = plt.figure(figsize=(3, 2), layout="constrained")
    fig.add_subplot().plot([0, 1], [1, 0])
    assert tight_bbox(fig) is None
    save(fig, tmp_path / "f.png", tmp_path / "f.pdf")
    assert (tmp_path / "f.png").stat().st_size > 0 and (tmp_path / "f.pdf").read_bytes()[:5] == b"%PDF-"
