"""Shared figure helpers: a fixed style, byte-deterministic PNG/PDF output, and the figure
rule that leaves a committed file alone unless what it draws has changed (:func:`save`).

Figure modules (``replicate.<paper>.figures.<name>``) import only this, numpy and the
readers in :mod:`replicate.io`: no solver imports, so a plot rule starts fast.
"""
from __future__ import annotations

import io
import re
from pathlib import Path

__all__ = ["COLOR_TOL", "PRECISION_FILE", "VALLEY", "SPREAD", "PX_TOL", "OVERLAP_FRACTION", "compare_marks",
           "load_precision", "marks", "marks_path", "overlap_groups", "overlap_label", "pyplot", "read_marks", "save",
           "siso_response"]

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


def save(fig, png, pdf, *, force: bool = False) -> str:
    """Save ``fig`` to PNG and PDF without timestamps or version strings, atomically, unless
    the committed files already draw it (the figure rule above): returns ``"kept: ..."`` or
    ``"written: ..."`` with the reason, for the job's log. ``force`` writes in any case.

    Both formats are cropped to one tight box (:func:`tight_bbox`'s, from the layout pass
    that also gives the marks): one layout pass for the two files instead of one per file (``bbox_inches="tight"`` lays the figure out again
    for each format; ~0.3 s of a figure job)."""
    import os

    import matplotlib.pyplot as plt

    from replicate.io.atomic import atomic_write_bytes

    png, pdf = Path(png), Path(pdf)
    box, rec = _box_and_marks(fig)
    mpath = marks_path(png)
    old = None if force else read_marks(mpath)
    if old is None:
        why = "forced" if force else "no marks record"
    elif not (png.is_file() and pdf.is_file()):
        why = "a file is missing"
    else:
        same, why, _, _ = compare_marks(old, rec, load_precision(f"{png.parent.name}/{png.stem}"))
        if same:
            for path in (png, pdf, mpath):
                os.utime(path)  # newer than the inputs, for Snakemake; the bytes stay
            plt.close(fig)
            return _say(png, f"kept: {why}")
    bbox = box or "tight"
    for path, fmt, meta in (
        (png, "png", {"Software": None}),
        (pdf, "pdf", {"Creator": None, "Producer": None, "CreationDate": None, "ModDate": None}),
    ):
        buf = io.BytesIO()
        fig.savefig(buf, format=fmt, metadata=meta, bbox_inches=bbox)
        atomic_write_bytes(path, buf.getvalue())
    atomic_write_bytes(mpath, _marks_bytes(rec))  # last: a run killed before it redraws next time
    plt.close(fig)
    return _say(png, f"written: {why}")


def _say(png: Path, status: str) -> str:
    import sys

    print(f"{png.name}: {status}", file=sys.stderr)
    return status


# --- The figure rule: a committed file is rewritten only when what it draws has changed. ---
#
# A figure's *marks* are what it draws, in pixels of the PNG (``savefig.dpi``, inside the
# tight box): every visible line's vertices, every collection's offsets and paths, every
# patch and image, with their colours, and every text with its string. ``save`` records the
# marks beside the files (``<name>.marks.json.gz``). When it draws a figure again, it
# compares the new marks with the recorded ones: if no mark moved by more than ``PX_TOL``
# pixels, no colour channel by more than ``COLOR_TOL`` and no text, style or count changed,
# the committed PNG and PDF stand for the present data and are left byte for byte as they
# are (only their modification times are renewed, for Snakemake). Any change above that
# precision rewrites the PNG, the PDF and the record, so it shows in ``git status``.
#
# Why: a result that differs in its 9th digit between two CPUs (a different OpenBLAS
# kernel, NumPy's AVX-512 dispatch) moves a curve by ~1e-6 px; that flips a few anti-aliased
# pixels of the PNG and the 10th decimal of every coordinate in the PDF. The comparison is
# made against the record of the committed file, never against the previous build, so
# sub-precision changes cannot add up: a committed file is always within PX_TOL of what the
# present data draw.

PX_TOL = 0.5
"""Largest mark displacement [px at savefig.dpi, i.e. 1/300 in] that leaves a committed
figure as it is: half a pixel of the PNG, 0.085 mm on paper."""
COLOR_TOL = 0.5 / 255
"""Largest change of an RGBA channel (0..1) that leaves a committed figure as it is: half
of the PNG's 8-bit quantum."""
MARKS_VERSION = 1


def marks_path(png) -> Path:
    """The marks record beside a figure's PNG: ``<name>.marks.json.gz``."""
    png = Path(png)
    return png.with_name(png.stem + ".marks.json.gz")


def _rgba(c):
    import numpy as np

    a = np.asarray(c, dtype=float)
    return a.reshape(-1, 4) if a.size % 4 == 0 and a.size else np.zeros((0, 4))


def marks(fig) -> dict:
    """The marks of ``fig`` (see above), laid out at ``savefig.dpi``: a JSON-able dict with
    the figure size, the crop box (:func:`tight_bbox`'s) and one entry per visible artist in
    drawing-tree order, each ``{"k": kind, "p": [exact properties], "xy": [[px, py], ...],
    "c": [[r, g, b, a], ...]}`` and ``"g"``: its gid or its nearest parent's, if any."""
    return _box_and_marks(fig)[1]


def _box_and_marks(fig):
    """``(tight box [in] or None, marks)`` from one layout pass at ``savefig.dpi``: the box
    :func:`tight_bbox` gives, and the marks inside it."""
    import matplotlib
    import matplotlib.pyplot as plt
    import numpy as np
    from matplotlib.collections import Collection
    from matplotlib.image import AxesImage
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch
    from matplotlib.text import Text

    dpi = plt.rcParams["savefig.dpi"]
    old_dpi = fig.dpi
    fig.set_dpi(dpi)
    try:
        fig.draw_without_rendering()
        bbox = None if fig.get_layout_engine() is not None else \
            fig.get_tightbbox().padded(plt.rcParams["savefig.pad_inches"])
        x0, y0 = (0.0, 0.0) if bbox is None else (bbox.x0 * dpi, bbox.y0 * dpi)
        out = []

        canvas = fig.bbox

        def px(xy, artist=None):
            # clamped to what can show (the artist's clip box, else the canvas, +1 px): a
            # point far outside an axes (a clipped curve's end at -5e5 px) moves the visible
            # part of its segment by (move x visible length / distance), i.e. nothing
            box = artist.get_clip_box() if artist is not None and artist.get_clip_on() else None
            box = box if box is not None else canvas
            a = np.asarray(xy, dtype=float).reshape(-1, 2)
            with np.errstate(invalid="ignore"):
                a = np.clip(a, (box.x0 - 1, box.y0 - 1), (box.x1 + 1, box.y1 + 1)) - (x0, y0)
            return np.round(a, 2).tolist()

        def _add(mark, gid):
            mark["c"] = np.round(np.asarray(mark["c"], dtype=float).reshape(-1, 4), 5).tolist()
            if gid:
                mark["g"] = str(gid)
            out.append(mark)

        def walk(artist, gid):  # findobj's order, each artist with its own gid or its parent's
            for c in artist.get_children():
                if not c.get_visible():  # nor anything inside it
                    continue
                g = c.get_gid() or gid
                yield c, g
                yield from walk(c, g)

        for a, gid in walk(fig, None):
            if isinstance(a, Line2D):
                xy = a.get_transform().transform(a.get_xydata()) if len(a.get_xydata()) else []
                props = [a.get_linestyle(), str(a.get_marker()), round(a.get_linewidth(), 6),
                         round(float(a.get_markersize()), 6), a.get_drawstyle()]
                cols = [matplotlib.colors.to_rgba(a.get_color(), a.get_alpha()),
                        matplotlib.colors.to_rgba(a.get_markerfacecolor(), a.get_alpha()),
                        matplotlib.colors.to_rgba(a.get_markeredgecolor(), a.get_alpha())]
                _add({"k": "line", "p": props, "xy": px(xy, a), "c": _rgba(cols)}, gid)
            elif isinstance(a, Text):
                s = a.get_text()
                if not s:
                    continue
                xy = a.get_transform().transform([a.get_unitless_position()])
                props = [s, round(float(a.get_fontsize()), 6), round(float(a.get_rotation()), 6),
                         a.get_horizontalalignment(), a.get_verticalalignment()]
                _add({"k": "text", "p": props, "xy": px(xy),
                      "c": _rgba(matplotlib.colors.to_rgba(a.get_color(), a.get_alpha()))}, gid)
            elif isinstance(a, Collection):
                if hasattr(a, "update_scalarmappable"):
                    a.update_scalarmappable()
                offs = a.get_offsets()
                xy = [a.get_offset_transform().transform(offs)] if len(offs) and np.any(offs) else []
                if type(a).__name__ != "PathCollection":  # scatter markers: shape fixed, size in p
                    tr = a.get_transform()
                    xy += [tr.transform(p.vertices) for p in a.get_paths() if len(p.vertices)]
                xy = np.concatenate([np.asarray(v, dtype=float).reshape(-1, 2) for v in xy]) if xy else []
                props = [type(a).__name__, np.round(np.asarray(a.get_sizes(), float), 6).tolist()
                         if hasattr(a, "get_sizes") else [],
                         np.round(np.asarray(a.get_linewidths(), float), 6).tolist()]
                cols = np.concatenate([_rgba(a.get_facecolor()), _rgba(a.get_edgecolor())])
                _add({"k": "collection", "p": props, "xy": px(xy, a), "c": cols}, gid)
            elif isinstance(a, Patch):
                path = a.get_path()
                xy = a.get_transform().transform(path.vertices) if len(path.vertices) else []
                props = [type(a).__name__, round(float(a.get_linewidth()), 6), str(a.get_linestyle()),
                         str(a.get_hatch())]
                cols = [a.get_facecolor(), a.get_edgecolor()]
                _add({"k": "patch", "p": props, "xy": px(xy, a), "c": _rgba(cols)}, gid)
            elif isinstance(a, AxesImage):
                x_0, x_1, y_0, y_1 = a.get_extent()
                xy = a.get_transform().transform([[x_0, y_0], [x_1, y_1]])
                arr = a.get_array()
                cols = a.to_rgba(arr, norm=True) if arr is not None else np.zeros((0, 4))
                props = [a.get_interpolation() or "", list(np.shape(arr))[:2]]
                _add({"k": "image", "p": props, "xy": px(xy, a), "c": _rgba(cols)}, gid)
        size = [round(float(v) * dpi, 3) for v in fig.get_size_inches()]
        box = [] if bbox is None else [round(float(v) * dpi, 3) for v in (bbox.x0, bbox.y0, bbox.x1, bbox.y1)]
        return bbox, {"version": MARKS_VERSION, "matplotlib": matplotlib.__version__, "dpi": dpi,
                      "px_tol": PX_TOL, "color_tol": COLOR_TOL, "size_px": size, "box_px": box, "marks": out}
    finally:
        fig.set_dpi(old_dpi)


def compare_marks(old: dict, new: dict, precision: dict | None = None) -> tuple[bool, str, float, float]:
    """``(same, why, largest move [px], largest colour change)`` of two marks records: same
    when the versions, matplotlib, dpi, size, crop box, counts, kinds, gids and exact
    properties agree and no position moved, no colour channel changed, by more than the
    precision of its mark: ``precision[gid]`` (``{"px": .., "colour": ..}``, declared in
    :data:`PRECISION_FILE` for the marks of designs the method leaves undetermined), else
    PX_TOL and COLOR_TOL. ``why`` names the first difference (or says how close they are);
    the largest move and colour change are those of the marks held to the default."""
    import numpy as np

    precision = precision or {}
    inf = float("inf")
    for key in ("version", "matplotlib", "dpi"):
        if old.get(key) != new.get(key):
            return False, f"{key} {old.get(key)!r} -> {new.get(key)!r}", inf, inf
    move = 0.0
    for key in ("size_px", "box_px"):
        a, b = np.asarray(old.get(key, []), float), np.asarray(new.get(key, []), float)
        if a.shape != b.shape:
            return False, f"{key} {a.tolist()} -> {b.tolist()}", inf, inf
        if a.size:
            move = max(move, float(np.max(np.abs(a - b))))
    om, nm = old.get("marks", []), new.get("marks", [])
    if len(om) != len(nm):
        return False, f"{len(om)} marks -> {len(nm)}", inf, inf
    dcol, declared = 0.0, {}
    for i, (a, b) in enumerate(zip(om, nm)):
        what = repr(a["p"][0]) if a["k"] == "text" else a["k"]
        tol = precision.get(a.get("g"))
        if a["k"] != b["k"] or a.get("g") != b.get("g") or not _same_props(a, b, tol):
            return False, f"mark {i} ({what}) changed: {a['p']} -> {b['p']}", inf, inf
        xa, xb = np.asarray(a["xy"], float), np.asarray(b["xy"], float)
        ca, cb = np.asarray(a["c"], float), np.asarray(b["c"], float)
        if tol and tol.get("path") and a["k"] == "line" and len(xa) and len(xb):
            # a declared path (an optimizer's iterations): neither its length nor where its
            # last iteration falls is determined; its start and the height of its end are
            xa, xb = np.array([xa[0], [0.0, xa[-1][1]]]), np.array([xb[0], [0.0, xb[-1][1]]])
        if xa.shape != xb.shape or ca.shape != cb.shape:
            return False, f"mark {i} ({what}) has {len(xa)} -> {len(xb)} points", inf, inf
        if np.any(np.isfinite(xa) != np.isfinite(xb)):
            return False, f"mark {i} ({what}): a point became (non)finite", inf, inf
        fin = np.isfinite(xa)
        m = float(np.max(np.abs(xa - xb)[fin], initial=0.0)) if xa.size else 0.0
        c = float(np.max(np.abs(ca - cb), initial=0.0)) if ca.size else 0.0
        if tol is None:
            move, dcol = max(move, m), max(dcol, c)
        else:
            g = declared.setdefault(a["g"], [0.0, 0.0, tol])
            g[0], g[1] = max(g[0], m), max(g[1], c)
    same = move <= PX_TOL and dcol <= COLOR_TOL
    why = (f"largest move {move:.3g} px, colour {dcol:.3g} (precision {PX_TOL} px, {COLOR_TOL:.3g})")
    for gid, (m, c, tol) in sorted(declared.items()):
        ok = m <= tol["px"] and c <= tol["colour"]
        same = same and ok
        why += f"; '{gid}' marks {m:.3g} px, colour {c:.3g} (declared {tol['px']} px, {tol['colour']:.3g})"
    return same, why, move, dcol


_NUMBER = re.compile(r"[-+\u2212]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


def _same_props(a: dict, b: dict, tol: dict | None) -> bool:
    """The exact properties of two marks agree; a declared text (``text_rtol`` > 0) may differ
    in the numbers it prints by that relative amount (the J2 of a flat-valley optimum in a
    legend), never in its words."""
    if a["p"] == b["p"]:
        return True
    rtol = (tol or {}).get("text_rtol", 0.0)
    if a["k"] != "text" or not rtol or a["p"][1:] != b["p"][1:]:
        return False
    sa, sb = a["p"][0], b["p"][0]
    if _NUMBER.sub("#", sa) != _NUMBER.sub("#", sb):
        return False
    na = [float(x.replace("\u2212", "-")) for x in _NUMBER.findall(sa)]
    nb = [float(x.replace("\u2212", "-")) for x in _NUMBER.findall(sb)]
    return all(abs(x - y) <= rtol * max(abs(x), abs(y)) for x, y in zip(na, nb))


#: gid of the marks that draw a searched optimum (one member of a flat valley) or what is
#: computed from it; their precision is declared in :data:`PRECISION_FILE`
VALLEY = "valley"
#: gid of the marks that draw a near-optimal set's spread (results/forbes2011/design_spread:
#: the range over a few members of a flat valley, a sample statistic); precision declared there too
SPREAD = "spread"

PRECISION_FILE = Path(__file__).resolve().parents[2] / "workflow" / "figure-precision.yaml"
"""The declared precision of marks that draw what the method does not determine (the
coordinates of a flat-valley optimum and what is simulated with it): per figure
``<paper>/<name>``, per gid, ``px``, ``colour``, ``reason`` and ``measured``. A repository
without the file holds every mark to PX_TOL and COLOR_TOL."""


def load_precision(key: str, path=None) -> dict:
    """``{gid: {"px": .., "colour": ..}}`` declared for figure ``key`` (``<paper>/<name>``) in
    :data:`PRECISION_FILE` (or ``path``); ``{}`` when the file or the figure is not there. A
    malformed entry is a :class:`~replicate.errors.ParameterError` naming it."""
    from replicate.params import ParameterError, load_yaml

    path = Path(path) if path is not None else PRECISION_FILE
    if not path.is_file():
        return {}
    doc = load_yaml(path)
    figs = doc.get("figures", {}) if isinstance(doc, dict) else None
    if not isinstance(figs, dict) or set(doc) - {"figures", "measured_on"}:
        raise ParameterError(f"{path}: expected a mapping with 'figures' (and 'measured_on')")
    out = {}
    for gid, ent in (figs.get(key) or {}).items():
        where = f"{path}: figures.{key}.{gid}"
        if not isinstance(ent, dict) or set(ent) - {"px", "colour", "text_rtol", "path", "reason", "measured"} \
                or "px" not in ent:
            raise ParameterError(f"{where}: expected px, colour, text_rtol, path, reason and measured")
        if not isinstance(ent.get("path", False), bool):
            raise ParameterError(f"{where}.path: must be true or false")
        for k in ("px", "colour", "text_rtol"):
            v = ent.get(k, {"colour": COLOR_TOL, "text_rtol": 0.0}.get(k))
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not v >= 0:
                raise ParameterError(f"{where}.{k}: must be a number >= 0, got {v!r}")
        if not isinstance(ent.get("reason"), str) or not ent["reason"].strip():
            raise ParameterError(f"{where}.reason: a declared precision needs its reason")
        out[str(gid)] = {"px": float(ent["px"]), "colour": float(ent.get("colour", COLOR_TOL)),
                         "text_rtol": float(ent.get("text_rtol", 0.0)), "path": ent.get("path", False)}
    return out


def read_marks(path) -> dict | None:
    """A marks record, or ``None`` when it is missing or unreadable (the figure is then drawn)."""
    import gzip
    import json

    try:
        return json.loads(gzip.decompress(Path(path).read_bytes()))
    except (OSError, ValueError, EOFError):
        return None


def _marks_bytes(rec: dict) -> bytes:
    import gzip
    import json

    return gzip.compress(json.dumps(rec, separators=(",", ":"), allow_nan=True).encode(), mtime=0)


def siso_response(sysd: dict, w):
    """``C (jw I - A)^-1 B + D`` of a saved SISO system (``{A, B, C, D}`` of ``systems.json``)
    on ``w`` [rad/s] (:func:`replicate.core.lti.freqresp`; numpy only)."""
    import numpy as np

    from replicate.core.lti import freqresp

    A, B, C, D = (np.array(sysd[k], dtype=float) for k in "ABCD")
    return freqresp(A, B, C, D, w)[:, 0, 0]


#: two curves overlap when, in every panel they are drawn in, they differ by less than this
#: fraction of the panel's plotted range (the span of every curve drawn there): at the figures'
#: panel heights (~2 in) 1 % is ~1.4 pt, about one line width, so the two read as one line
OVERLAP_FRACTION = 0.01


def overlap_groups(curves, frac: float = OVERLAP_FRACTION, ranges=None) -> list[list[int]]:
    """Groups of curves that overlap (:data:`OVERLAP_FRACTION`), a decision on computed numbers
    with a stated band and a deterministic tie-break: in the given order, each curve joins the
    first earlier group whose first member it overlaps, else starts its own.

    Parameters
    ----------
    curves : sequence
        One entry per curve: a sequence of arrays, one per panel (the same grid per panel).
    frac : float
        The band [-]: overlap when ``max |y_i - y_j| < frac * range`` in every panel.
    ranges : sequence of float, optional
        The plotted range of each panel (default: max - min of the finite values of all curves).

    Returns
    -------
    list of list of int
        Indices of ``curves``, each group in order, groups ordered by their first member.
    """
    import numpy as np

    ys = [[np.asarray(p, dtype=float) for p in c] for c in curves]
    if not ys:
        return []
    if ranges is None:
        ranges = []
        for k in range(len(ys[0])):
            v = np.concatenate([c[k][np.isfinite(c[k])] for c in ys])
            ranges.append(float(v.max() - v.min()) if v.size else 0.0)
    groups: list[list[int]] = []
    for i, c in enumerate(ys):
        for g in groups:
            ref = ys[g[0]]
            if all(np.max(np.abs(a - b)) < frac * r if r > 0 else np.array_equal(a, b)
                   for a, b, r in zip(c, ref, ranges)):
                g.append(i)
                break
        else:
            groups.append([i])
    return groups


def overlap_label(names, prefix: str = "") -> str:
    """Legend text of one :func:`overlap_groups` group: ``"n = 1, 2 (overlap)"``, or the name alone."""
    names = [str(n) for n in names]
    return prefix + ", ".join(names) + (" (overlap)" if len(names) > 1 else "")
