"""``python -m replicate diff A B --html OUT.html``: the diff as one page a person reads (issues 17, 32).

One self-contained HTML file (inline CSS, figures as base64 PNG, no external reference),
readable offline, with in this order:

1. **Verdict changes**: claims (``data/<paper>/claims.yaml``, :mod:`replicate.claims`) whose
   verdict differs, both verdicts and the evidence rows that moved;
2. **Status changes**: report rows whose status changed, then rows whose reproduced value
   moved by more than the row's own tolerance (``abs + rel |published|``), then rows that
   moved within it: value before and after, the difference and the tolerance;
3. **Figures that differ** (two run directories, or results trees beside their ``figures/``):
   each PNG whose bytes differ, A beside B, then the view of the pixel difference
   (:func:`difference_png`: B faded, the differing pixels red, a box around them) and how many
   pixels differ; figures of other sizes side by side and flagged; figures on one side only
   listed (as ``dvc plots diff`` does);
4. **Summary values that differ**, grouped by paper and result, largest relative change
   first; a file on one side only is listed as such;
5. **Time series**: for each MCAP file whose decoded messages differ, one figure per changed
   channel, at most ``--max-channels`` per file, largest relative difference first. Each
   figure overlays A (solid) and B (dashed) against ``log_time`` with ``B - A`` in a panel
   below; series of different lengths are drawn as they are and flagged;
6. **Provenance of both sides**: git commit, dirty flag, environment.lock hash and the
   options each result ran with (``provenance.options`` of its summary).

Two identical inputs give a page that says so in one line.

The claims, rows and figures are the diff's own (:func:`replicate.diff.diff_paths`: its
``claims``, ``rows`` and ``figures``; the rows of a tree from its ``report.json`` or computed
from its summaries with ``root``'s ``data/``, :func:`replicate.diff.tree_report`), and the
page says where each side's rows come from. MCAP and summary pairs have no report rows.

Each file is read once: :func:`replicate.diff.walk_paths` hands every decoded pair (and each
changed figure's bytes) to this module's visitor, so the terminal table, ``--json`` and the
figures come from one read. The
terminal output and exit code are those of ``diff`` without ``--html``. A file unreadable on
one side (truncated, corrupt) is listed on the page with the reader's message, the rest of
the diff is written, and the exit code is 2 with that message as the one line on stderr.
The page is written atomically to OUT, whose directory must exist; nothing is written next
to the inputs.
"""
from __future__ import annotations

import base64
import io
import json
import math
import sys
import time
from pathlib import Path

from replicate import diff
from replicate.report import kit
from replicate.diff import DiffError

__all__ = ["DEFAULT_MAX_CHANNELS", "MAX_FIELDS", "collect", "render", "write", "draw_channel",
           "check_output", "main"]

#: changed channels drawn per MCAP file when ``--max-channels`` is not given
DEFAULT_MAX_CHANNELS = 6
#: fields drawn per channel figure (the most changed first; the rest are named in the caption)
MAX_FIELDS = 6
#: colours of the figures' palette PNG
PNG_COLORS = 64
#: vector components drawn per field
MAX_COMPONENTS = 6
#: figure width [in] at :data:`DPI` dots per inch: 1000 px, legible on a ~1000 px page
WIDTH_IN, DPI = 10.0, 100


# --------------------------------------------------------------------------- ranking
def _rank_channels(rows: list[dict]) -> list[tuple[str, list[dict]]]:
    """``[(channel, its differing rows most-changed first)]``, the most-changed channel first."""
    by: dict[str, list[dict]] = {}
    for r in rows:
        if not r["equal"]:
            by.setdefault(r["channel"], []).append(r)
    for v in by.values():
        v.sort(key=lambda r: (-diff.field_score(r), r["field"]))
    return sorted(by.items(), key=lambda kv: (-max(map(diff.field_score, kv[1])), kv[0]))


# --------------------------------------------------------------------------- figures
def _components(y):
    """``[(suffix, 1-D float array)]`` of a field column (a vector field gives one per component)."""
    import numpy as np

    y = np.asarray(y)
    if y.dtype == object:
        return None
    if y.ndim == 1:
        return [("", y.astype(float))]
    y = y.reshape(y.shape[0], -1).astype(float)
    return [(f"[{j}]", y[:, j]) for j in range(min(y.shape[1], MAX_COMPONENTS))]


def draw_channel(channel: str, ca: dict | None, cb: dict | None, fields: list[str], title: str = "",
                 max_fields: int | None = None) -> bytes:
    """PNG of one channel: per field, A (solid) and B (dashed) against log_time [s], B - A below.

    Parameters
    ----------
    channel : str
        Channel (topic) name, for the title.
    ca, cb : dict or None
        Decoded columns of the channel on side A and B (``{"log_time": int64 [ns], field:
        array}``); None when the channel exists on one side only (that side alone is drawn).
    fields : list of str
        Fields to draw, in order.
    title : str, optional
        Figure title (default: the channel name).
    max_fields : int, optional
        How many of ``fields`` are drawn (default :data:`MAX_FIELDS`).

    Returns
    -------
    bytes
        The PNG, :data:`WIDTH_IN` x :data:`DPI` = 1000 px wide.
    """
    import numpy as np
    from matplotlib.figure import Figure
    from matplotlib.lines import Line2D

    fields = list(fields)[:MAX_FIELDS if max_fields is None else max_fields]
    n = max(len(fields), 1)
    ncols = 1 if n == 1 else 2
    nrows = math.ceil(n / ncols)
    height = 1.0 + 3.2 * nrows  # [in]
    fig = Figure(figsize=(WIDTH_IN, height), dpi=DPI)
    outer = fig.add_gridspec(nrows, ncols, hspace=0.32, wspace=0.22, left=0.08, right=0.98,
                             top=1 - 0.7 / height, bottom=0.45 / height)
    fig.suptitle(title or channel, fontsize=11, y=1 - 0.12 / height, va="top")
    t = {side: (c["log_time"].astype(float) * 1e-9 if c is not None else None) for side, c in (("A", ca), ("B", cb))}
    for i, f in enumerate(fields):
        row, col = divmod(i, ncols)
        cell = outer[row, col].subgridspec(2, 1, height_ratios=[2.0, 1.0], hspace=0.08)
        top = fig.add_subplot(cell[0])
        bot = fig.add_subplot(cell[1], sharex=top)
        ya = _components(ca[f]) if ca is not None and f in ca else []
        yb = _components(cb[f]) if cb is not None and f in cb else []
        if ya is None or yb is None:
            top.text(0.5, 0.5, f"{f}: not numeric (compared as text)", ha="center", va="center",
                     transform=top.transAxes, fontsize=9)
            continue
        na = len(ya[0][1]) if ya else 0
        nb = len(yb[0][1]) if yb else 0
        vector = len(ya or yb) > 1
        for j, (_, y) in enumerate(ya):  # a scalar: A blue, B orange; a vector: one colour per component
            top.plot(t["A"][:len(y)], y, color=f"C{j}" if vector else "C0", lw=1.3)
        for j, (_, y) in enumerate(yb):
            top.plot(t["B"][:len(y)], y, color=f"C{j}" if vector else "C1", lw=1.3, ls=(0, (4, 3)))
        label = f + (f"  (components {', '.join(s for s, _ in (ya or yb))})" if (ya or yb) and (ya or yb)[0][0] else "")
        flagged = na != nb and ca is not None and cb is not None
        if flagged:
            label += f"  [lengths differ: A {na}, B {nb} samples]"
        top.set_title(label, fontsize=9, loc="left", color="#9a2a00" if flagged else "black")
        if ya and yb:
            m = min(na, nb)
            for j, ((_, y1), (_, y2)) in enumerate(zip(ya, yb)):
                with np.errstate(invalid="ignore"):
                    bot.plot(t["A"][:m], y2[:m] - y1[:m], color=f"C{j}" if vector else "C3", lw=1.0)
        bot.axhline(0.0, color="#888", lw=0.6)
        bot.set_ylabel("B − A", fontsize=8)
        top.tick_params(labelbottom=False, labelsize=8)
        bot.tick_params(labelsize=8)
        bot.yaxis.get_offset_text().set_fontsize(7)
        top.yaxis.get_offset_text().set_fontsize(7)
        if row == nrows - 1 or i + ncols >= len(fields):
            bot.set_xlabel("log_time [s]", fontsize=8)
        for ax in (top, bot):
            ax.grid(True, lw=0.3, alpha=0.5)
        if i == 0:
            top.legend([Line2D([], [], color="k" if vector else "C0", lw=1.3),
                        Line2D([], [], color="k" if vector else "C1", lw=1.3, ls=(0, (4, 3)))],
                       [f"A{'' if ca is not None else ' (absent)'}", f"B{'' if cb is not None else ' (absent)'}"],
                       fontsize=8, loc="best", framealpha=0.8)
    return _png(fig)


def _png(fig) -> bytes:
    """The figure as a palette PNG (:data:`PNG_COLORS` colours: line plots need no more, and
    the page is about a third of the size of a full-colour one), without metadata."""
    import numpy as np
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    return _png_array(np.asarray(canvas.buffer_rgba())[..., :3])


def _png_array(rgb) -> bytes:
    """An RGB array ``(height, width, 3)`` uint8 as a palette PNG of :data:`PNG_COLORS` colours."""
    from PIL import Image

    buf = io.BytesIO()
    Image.fromarray(rgb).quantize(colors=PNG_COLORS, method=Image.Quantize.FASTOCTREE).save(buf, format="PNG")
    return buf.getvalue()


# --------------------------------------------------------------------------- one pass
class _Visitor:
    """Keeps, while :func:`replicate.diff.walk_paths` walks, what the page needs of each pair:
    the figures of changed MCAP channels (drawn at once, so no decoded log outlives its file),
    every summary pair (values and provenance), MCAP provenance and the report documents."""

    def __init__(self, max_channels: int):
        self.max_channels = max_channels
        self.series: list[dict] = []
        self.summaries: dict[str, tuple[dict, dict]] = {}
        self.log_prov: dict[str, tuple[dict, dict]] = {}
        self.reports: tuple[dict, dict] | None = None
        self.plots: list[dict] = []
        self.draw_seconds = 0.0

    def __call__(self, rel: str, kind: str, xa, xb, rows: list[dict]) -> None:
        if kind == "summary":
            self.summaries[rel] = (xa, xb)
        elif kind == "report":
            self.reports = (xa, xb)
        elif kind == "mcap":
            self.log_prov[rel] = (_log_provenance(xa), _log_provenance(xb))
            if not all(r["equal"] for r in rows):
                self.series.append(self._figures(rel, xa, xb, rows))
        elif kind == "figure":
            self.plots.append(_plot_pair(rows[0], xa, xb))

    def _figures(self, rel: str, la, lb, rows: list[dict]) -> dict:
        ranked = _rank_channels(rows)
        out = {"file": rel, "figures": [], "not_drawn": [ch for ch, _ in ranked[self.max_channels:]]}
        for ch, changed in ranked[:self.max_channels]:
            ca, cb = la.channels.get(ch), lb.channels.get(ch)
            present = sorted((set(ca or {}) | set(cb or {})) - {"log_time"})
            fields = [r["field"] for r in changed if r["field"] in present]
            if not fields:  # only log_time (or the whole channel) differs: draw what it carries
                fields = present
            flags = []
            if ca is None or cb is None:
                flags.append(f"channel only in {'A' if cb is None else 'B'}")
            else:
                na, nb = len(ca["log_time"]), len(cb["log_time"])
                if na != nb:
                    flags.append(f"lengths differ: A {na}, B {nb} samples (drawn as they are; B − A over the first "
                                 f"{min(na, nb)})")
                lt = next((r for r in changed if r["field"] == "log_time"), None)
                if lt is not None and lt["n_diverged"]:
                    flags.append(f"log_time differs (max {diff.fmt(lt['max_abs'])} s)")
            t0 = time.perf_counter()
            png = draw_channel(ch, ca, cb, fields, title=f"{rel} — {ch}")
            self.draw_seconds += time.perf_counter() - t0
            stats = [r for r in changed if r["field"] != "log_time"]
            out["figures"].append({
                "channel": ch, "png": base64.b64encode(png).decode("ascii"), "flags": flags,
                "fields": fields[:MAX_FIELDS], "more_fields": fields[MAX_FIELDS:],
                "max_rel": max((r["max_rel"] for r in stats if r["max_rel"] is not None), default=None),
                "first_time_s": min((r["first_time_s"] for r in stats if r["first_time_s"] is not None),
                                    default=None)})
        return out


def _plot_pair(entry: dict, xa: bytes | None, xb: bytes | None) -> dict:
    """What the page shows of one figure whose bytes differ (:func:`replicate.diff.compare_figures`):
    both PNGs as they are (base64) and, when their sizes agree, the view of the pixel difference
    (:func:`difference_png`)."""
    def b64(x):
        return None if x is None else base64.b64encode(x).decode("ascii")

    view = None
    if entry["pixels_differ"]:
        ia, ib = diff.decode_png(xa), diff.decode_png(xb)
        view = b64(difference_png(ib, diff.pixel_difference(ia, ib)[0], entry["box"]))
    return {"entry": entry, "a": b64(xa), "b": b64(xb), "difference": view}


#: the colour of differing pixels and of the box around them in the difference view (RGB)
DIFF_RGB, BOX_RGB = (214, 0, 0), (0, 90, 200)


def difference_png(ib, d, box) -> bytes:
    """The view of a pixel difference: figure B in faded grey, each pixel that differs from A
    in red (at least a third opaque, fully where a channel differs by 255: one-level changes
    show), and a blue box around them all.

    ``ib`` is B's RGBA pixels ``(height, width, 4)`` uint8, ``d`` the per-pixel difference
    ``(height, width)`` uint8 and ``box`` ``[x0, y0, x1, y1]`` or None (both from
    :func:`replicate.diff.pixel_difference`)."""
    import numpy as np

    alpha = ib[..., 3:4].astype(float) / 255.0
    rgb = ib[..., :3].astype(float) * alpha + 255.0 * (1.0 - alpha)  # over white
    grey = 255.0 - 0.25 * (255.0 - rgb.mean(axis=2, keepdims=True))  # faded: a quarter of the contrast
    strength = np.where(d > 0, 0.35 + 0.65 * d.astype(float) / 255.0, 0.0)[..., None]
    out = grey * (1.0 - strength) + np.array(DIFF_RGB, dtype=float) * strength
    out = out.round().astype(np.uint8)
    if box is not None:
        h, w = d.shape
        x0, y0, x1, y1 = max(box[0] - 3, 0), max(box[1] - 3, 0), min(box[2] + 3, w - 1), min(box[3] + 3, h - 1)
        for t in range(2):  # a two-pixel outline
            out[y0:y1 + 1, [min(x0 + t, w - 1), max(x1 - t, 0)]] = BOX_RGB
            out[[min(y0 + t, h - 1), max(y1 - t, 0)], x0:x1 + 1] = BOX_RGB
    return _png_array(out)


def _log_provenance(log) -> dict:
    """``{git_commit, git_dirty, lock_sha256, options, numerics}`` of an MCAP log's metadata records."""
    def load(x):
        try:
            return json.loads(x)
        except (TypeError, ValueError):
            return x

    p = {k: load(v) for k, v in (log.metadata.get("provenance") or {}).items()}
    cfg = {k: load(v) for k, v in (log.metadata.get("config") or {}).items()}
    return {"git_commit": p.get("git_commit"), "git_dirty": p.get("git_dirty"), "lock_sha256": p.get("lock_sha256"),
            "options": cfg.get("options", p.get("options")), "numerics": diff.numerics_of("mcap", log)}


def _summary_provenance(s: dict) -> dict:
    p = s.get("provenance") or {}
    return {k: p.get(k) for k in ("git_commit", "git_dirty", "lock_sha256", "options", "numerics")}


# --------------------------------------------------------------------------- collect
def collect(a, b, *, rtol: float = 1e-9, atol: float = 1e-12, max_channels: int = DEFAULT_MAX_CHANNELS,
            root=None, tolerances=None) -> dict:
    """Everything the page shows, from one pass over the inputs.

    Parameters
    ----------
    a, b : path-like
        Two run directories, results trees, MCAP files, summaries or reports (as
        :func:`replicate.diff.diff_paths`).
    rtol, atol : float
        The diff's tolerances (relative [-], absolute [unit of each value]).
    max_channels : int
        Changed channels drawn per MCAP file (the most changed first).
    root : path-like, optional
        Project root whose ``data/`` checks a tree's summaries when it has no current
        ``report.json`` (``cli`` passes its ``ROOT``); without it such a tree shows no rows.
    tolerances : path-like or replicate.diff.Tolerances, optional
        A ``--tolerances`` file (:func:`replicate.diff.load_tolerances`): the fields it declares
        are compared within their rule's tolerance, as in the terminal's table.

    Returns
    -------
    dict
        ``doc`` (what :func:`replicate.diff.diff_paths` returns: the terminal's table),
        ``errors`` (unreadable files: ``{file, side, message}``), ``changes`` (the document's
        claims and its rows by change: ``status``, ``beyond``, ``within``), ``report_source``,
        ``series`` (figures per changed MCAP file), ``plots`` (each figure whose bytes differ:
        its entry, both PNGs and the difference view, base64), ``summaries``, ``provenance`` and
        ``seconds`` (``total``, ``draw``: time spent drawing figures).

    Raises
    ------
    DiffError
        Bad input (one line): neither tree, MCAP, summary nor report; kinds that differ.
    """
    t0 = time.perf_counter()
    vis = _Visitor(max_channels)
    errors: list[dict] = []
    doc = diff.walk_paths(a, b, rtol, atol, visit=vis, errors=errors, metadata=True, tol=tolerances, root=root)
    changes = {"claims": doc["claims"]}
    changes.update((k, [r for r in doc["rows"] if r["change"] == c]) for k, c in (
        ("status", "status"), ("beyond", "beyond_tolerance"), ("within", "within_tolerance")))
    sides = doc.get("sides") if doc["mode"] in ("tree", "report") else None
    if doc["mode"] == "report":
        ra, rb = vis.reports
        keys = ("git_commit", "git_dirty", "lock_sha256", "numerics")
        prov = [("report.json", {k: ra.get("provenance", {}).get(k) for k in keys},
                 {k: rb.get("provenance", {}).get(k) for k in keys})]
    elif doc["mode"] == "mcap":
        prov = [(rel, pa, pb) for rel, (pa, pb) in vis.log_prov.items()]
    else:
        prov = [(str(Path(rel).parent) if doc["mode"] == "tree" else rel, _summary_provenance(sa),
                 _summary_provenance(sb)) for rel, (sa, sb) in sorted(vis.summaries.items())]
    return {"doc": doc, "errors": errors, "changes": changes,
            "report_source": sides and {s: sides[s]["report"] for s in "AB"}, "series": vis.series,
            "plots": vis.plots, "summaries": vis.summaries, "provenance": prov,
            "seconds": {"total": time.perf_counter() - t0, "draw": vis.draw_seconds}}


# --------------------------------------------------------------------------- render
EXTRA_CSS = """
td.chg{background:#fff8c5}
.same{font-size:17px;font-weight:600;margin:18px 0}
.flag{color:#9a2a00;font-weight:600}
td code,td.code{word-break:break-all;font-size:12.5px}
p.src{font-size:13.5px;color:#444;margin:4px 0}
.figpair{display:grid;grid-template-columns:repeat(2,minmax(0,1fr));gap:10px;align-items:start;margin-bottom:18px}
.figpair figure{margin:0}
.figpair p.src{align-self:center}
"""


def _section(P: list, anchor: str, title: str) -> None:
    P.append(f'<h2 id="{anchor}">{title}</h2>')


def _status_cell(status):

    return kit.badge(status) if status else kit.Raw("<td>absent</td>")


def _verdict_cell(v):

    return kit.verdict_badge(v) if v else kit.Raw("<td>absent</td>")


def _fv(x) -> str:

    return kit.fmt_value(x)


def _num(x) -> str:
    return "—" if x is None else ("∞" if isinstance(x, float) and math.isinf(x) else f"{x:.3g}")


def _row_table(entries: list[dict]) -> str:

    body = []
    for e in entries:
        body.append([e["key"], e.get("quantity", ""), kit.cmp_word(e) + _fv(e.get("published")), _fv(e["reproduced_a"]),
                     _fv(e["reproduced_b"]), _num(e["max_abs"]), kit.fmt_tol(e.get("tolerance") or {}),
                     e.get("unit", ""), _status_cell(e["status_a"]), _status_cell(e["status_b"])])
    return kit.html_table(["row", "quantity", "published", "A", "B", "|B − A|", "tolerance", "unit", "status A",
                        "status B"], body, num_cols=(2, 3, 4, 5, 6))


def _summary_section(page: dict) -> list[str]:

    doc = page["doc"]
    if doc["mode"] == "report":
        return ["<p>No summaries: two report.json files are compared row by row (above).</p>"]
    one_sided = [r for r in doc["fields"] if r["channel"] == "*" and r["field"] == "*"]
    groups: dict[str, list[dict]] = {}
    for r in doc["fields"]:
        if not r["equal"] and r["file"] in page["summaries"]:
            groups.setdefault(r["file"], []).append(r)
    P = []
    if not groups and not one_sided:
        return ["<p>No summary value differs and every file exists on both sides.</p>"]
    for rel in sorted(groups):
        sa, sb = page["summaries"][rel]
        label = str(Path(rel).parent) if doc["mode"] == "tree" else rel
        rows = sorted(groups[rel], key=lambda r: (-diff.field_score(r), r["field"]))
        body = []
        for r in rows:
            if r["channel"] == "summary":
                va, vb, unit = sa.get("status"), sb.get("status"), ""
            else:
                va, vb = sa["values"].get(r["field"]), sb["values"].get(r["field"])
                unit = (sb.get("units") or {}).get(r["field"]) or (sa.get("units") or {}).get(r["field"], "")
            body.append([r["field"], _fv(va) if r["field"] in sa.get("values", {}) or r["channel"] == "summary"
                         else "absent", _fv(vb) if r["field"] in sb.get("values", {}) or r["channel"] == "summary"
                         else "absent", unit or "", _num(r["max_abs"]), _num(r["max_rel"]),
                         f"{r['n_diverged']} of {max(r['n_a'], r['n_b'])}" if r["n_diverged"] is not None else "—",
                         r["note"]])
        P.append(f'<h3 id="summary-{kit.escape(label)}">{kit.escape(label)}</h3>')
        P.append(kit.html_table(["value", "A", "B", "unit", "max |B − A|", "max rel", "elements differing", "note"],
                             body, num_cols=(1, 2, 4, 5)))
    if one_sided:
        P.append('<h3 id="one-sided">Files on one side only</h3>')
        P.append(kit.html_table(["file", "present in"], [[r["file"], r["note"].replace("only in ", "")]
                                                      for r in one_sided]))
    return P


def _series_section(page: dict) -> list[str]:

    P = []
    if not page["series"]:
        return ["<p>No MCAP log differs.</p>"]
    for s in page["series"]:
        P.append(f'<h3 id="series-{kit.escape(s["file"])}">{kit.escape(s["file"])}</h3>')
        for f in s["figures"]:
            cap = [f"<code>{kit.escape(s['file'])}</code>, channel <code>{kit.escape(f['channel'])}</code>: A solid, B dashed, "
                   f"B − A below; fields {kit.escape(', '.join(f['fields']))}"]
            if f["more_fields"]:
                cap.append(f"not drawn (more than {MAX_FIELDS} changed): {kit.escape(', '.join(f['more_fields']))}")
            if f["max_rel"] is not None:
                cap.append(f"max relative difference {_num(f['max_rel'])}")
            if f["first_time_s"] is not None:
                cap.append(f"first divergence at t = {f['first_time_s']:.6g} s")
            cap += [f'<span class="flag">{kit.escape(x)}</span>' for x in f["flags"]]
            P.append(f'<figure><img alt="{kit.escape(s["file"])} {kit.escape(f["channel"])}" src="data:image/png;base64,{f["png"]}">'
                     f"<figcaption>{'; '.join(cap)}.</figcaption></figure>")
        if s["not_drawn"]:
            P.append(f"<p>Also changed, not drawn (<code>--max-channels</code>): "
                     f"{kit.escape(', '.join(s['not_drawn']))}.</p>")
    return P


def _plots_section(page: dict) -> list[str]:
    """Each PNG figure whose bytes differ: A beside B, then the view of their pixel difference
    and what differs; sizes that differ are flagged; figures on one side only are listed."""
    doc = page["doc"]
    if doc["figures_note"] is not None:
        return [f"<p>Figures {kit.escape(doc['figures_note'])}.</p>"]
    src = " and ".join(f"<code>{kit.escape(doc['sides'][s]['figures'])}</code>" for s in "AB")
    if not doc["figures"]:
        return [f"<p>Every one of the {doc['n_figures']} PNG figures of {src} is the same, byte for byte.</p>"]
    P = [f"<p>{len(doc['figures'])} of the {doc['n_figures']} PNG figures of {src} differ.</p>"]
    one_sided = []
    for f in page["plots"]:
        e = f["entry"]
        name = kit.escape(e["file"])
        if e["change"] != "differs":
            one_sided.append([e["file"], e["change"].replace("only in ", ""),
                              "×".join(map(str, e["size_a"] or e["size_b"] or [])) or "—"])
            continue
        size = "×".join(map(str, e["size_a"] or [])) or "?"
        if e["pixels_differ"] is None:
            what = (f'<span class="flag">sizes differ: A {kit.escape(size)}, B '
                    f'{kit.escape("×".join(map(str, e["size_b"] or [])) or "?")} px (shown side by side, no '
                    "difference view)</span>")
        elif e["pixels_differ"]:
            x0, y0, x1, y1 = e["box"]
            share = 100 * e["pixels_differ"] / e["pixels"]
            what = (f"{e['pixels_differ']} of {e['pixels']} pixels differ ({share:.2g} %), by at most {e['max_abs']} "
                    f"of 255 in a channel, within x {x0}–{x1}, y {y0}–{y1} px ({size} px)")
        else:
            what = f"the same pixels ({size} px) in other bytes (PNG encoding or metadata)"
        P.append(f'<h3 id="figure-{name}">{name}</h3><div class="figpair">' + "".join(
            f'<figure><img alt="{name}, {s}" src="data:image/png;base64,{f[s.lower()]}"><figcaption>{s}</figcaption>'
            "</figure>" for s in "AB"))
        if f["difference"] is not None:
            P.append(f'<figure><img alt="{name}, pixels that differ" src="data:image/png;base64,{f["difference"]}">'
                     "<figcaption>Pixels that differ: B faded, a pixel that differs from A in red (the more it "
                     "differs the stronger), a blue box around them.</figcaption></figure>")
        P.append(f'<p class="src">{what}.</p></div>')
    if one_sided:
        P.append('<h3 id="figures-one-sided">Figures on one side only</h3>')
        P.append(kit.html_table(["figure", "present in", "size [px]"], one_sided))
    return P


def _short(x, n: int = 12) -> str:
    return "—" if x is None else (str(x)[:n] if isinstance(x, str) else json.dumps(x, sort_keys=True))


def _prov_section(page: dict) -> list[str]:
    from replicate.io.provenance import numerics_label

    note = page["doc"].get("numerics_note")
    P = [f'<p class="flag" id="numerics-note">{kit.escape(note)}</p>'] if note else []
    if not page["provenance"]:
        return P + ["<p>No provenance recorded on either side.</p>"]
    keys = (("git_commit", 12), ("git_dirty", 8), ("lock_sha256", 12), ("options", 400), ("numerics", 0))
    body, n_diff = [], 0
    for label, pa, pb in page["provenance"]:
        row = [label]
        for k, n in keys:
            if k == "numerics":  # the kernel in a few words; changed when any part differs
                na, nb = pa.get(k), pb.get(k)
                same = diff.numerics_core(na) == diff.numerics_core(nb)
                opts = {} if same else diff.label_options(na, nb)
                x, y = numerics_label(na, **opts), numerics_label(nb, **opts)
            else:
                x, y = _short(pa.get(k), n), _short(pb.get(k), n)
                same = x == y
            row.append(kit.Raw(f'<td class="code">{kit.escape(x)}</td>' if same else
                            f'<td class="code chg">A: {kit.escape(x)}<br>B: {kit.escape(y)}</td>'))
        n_diff += any('class="code chg"' in c for c in row[1:])
        body.append(row)
    head = ["result" if page["doc"]["mode"] == "tree" else "file", "git commit", "dirty", "environment.lock sha256",
            "options", "numerics"]
    return P + [f"<p>{n_diff} of {len(body)} differ between A and B (highlighted).</p>", kit.html_table(head, body)]


def render(page: dict) -> str:
    """The page (one self-contained HTML document) of :func:`collect`'s output."""

    doc, ch, errors = page["doc"], page["changes"], page["errors"]
    verdict = diff.verdict_line(doc)
    title = f"replicate diff: {Path(doc['a']).name} vs {Path(doc['b']).name}"
    P = ["<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">',
         '<meta name="viewport" content="width=device-width, initial-scale=1">',
         f"<title>{kit.escape(title)}</title>", f"<style>{kit.CSS}{EXTRA_CSS}</style></head><body>",
         "<h1>Diff of two runs</h1>",
         f"<p>A: <code>{kit.escape(doc['a'])}</code><br>B: <code>{kit.escape(doc['b'])}</code></p>"]
    tol = doc.get("tolerances")
    if tol is not None:  # where the declared tolerances come from, and what they let pass
        P.append(f'<p class="src">Declared tolerances: <code>{kit.escape(tol["file"])}</code> ({tol["n_rules"]} rules): '
                 f'{tol["n_absorbed"]} of {doc["n_compared"]} fields within them; report.json {kit.escape(tol["report"])}.</p>')
    identical = doc["equal"] and not errors and not any(ch.values()) and not doc["figures"]
    if identical:
        P += [f'<p class="same">A and B are identical: {doc["n_compared"]} '
              f'{"rows" if doc["mode"] == "report" else "fields"} compared ({doc["mode"]} mode, atol={doc["atol"]:g}, '
              f'rtol={doc["rtol"]:g}{", and the declared tolerances" if tol is not None else ""}).</p>',
              "</body></html>"]
        return "\n".join(P) + "\n"
    counts = [f"{len(ch['claims'])} claim{'s' if len(ch['claims']) != 1 else ''} changed verdict",
              f"{len(ch['status'])} row{'s' if len(ch['status']) != 1 else ''} changed status",
              f"{len(ch['beyond'])} moved beyond their tolerance, {len(ch['within'])} within it",
              f"{len(doc['figures'])} of {doc['n_figures']} figure{'s' if doc['n_figures'] != 1 else ''} differ"
              if doc["figures_note"] is None else f"figures {doc['figures_note']}",
              f"{sum(len(s['figures']) + len(s['not_drawn']) for s in page['series'])} changed channels in "
              f"{len(page['series'])} MCAP file{'s' if len(page['series']) != 1 else ''}"]
    P += [f'<p class="headline">{kit.escape(verdict)}</p>', '<ul class="headline">'
          + "".join(f"<li>{kit.escape(c)}</li>" for c in counts) + "</ul>",
          "<nav>" + "".join(f'<a href="#{k}">{t}</a>' for k, t in (
              ("verdicts", "verdicts"), ("status", "status"), ("figures", "figures"), ("summary", "summary values"),
              ("series", "time series"), ("provenance", "provenance"))) + "</nav>"]
    for e in errors:
        P.append(f'<div class="note">Unreadable on side {e["side"]}: <code>{kit.escape(e["file"])}</code>: {kit.escape(e["message"])}'
                 "</div>")
    src = page["report_source"]
    _section(P, "verdicts", "Verdict changes")
    if src:
        P.append(f'<p class="src">Rows and verdicts of A: {kit.escape(src["A"])}. Of B: {kit.escape(src["B"])}.</p>')
    if ch["claims"]:
        body = []
        for c in ch["claims"]:
            ev = "; ".join(f"{e['key']}: {e['status_a'] or 'absent'} → {e['status_b'] or 'absent'}"
                           + (f" ({_fv(e['reproduced_a'])} → {_fv(e['reproduced_b'])})" if e["reproduced_a"]
                              != e["reproduced_b"] else "") for e in c["evidence"]) or "none moved"
            body.append([c["key"], c["claim"], c["source"], _verdict_cell(c["verdict_a"]),
                         _verdict_cell(c["verdict_b"]), f"{c['why_b']}. Evidence that moved: {ev}"])
        P.append(kit.html_table(["claim", "statement", "source", "verdict A", "verdict B", "why (B)"], body))
    else:
        P.append("<p>No claim changed verdict.</p>" if src else "<p>No claims: MCAP or summary inputs.</p>")
    _section(P, "status", "Status changes")
    if not src:
        P.append("<p>No report rows: MCAP or summary inputs.</p>")
    for key, head, none in (("status", "Rows whose status changed", "No row changed status."),
                            ("beyond", "Rows that moved beyond their tolerance",
                             "No row moved beyond its tolerance."),
                            ("within", "Rows that moved within their tolerance", "No row moved within its tolerance.")):
        if src:
            P.append(f"<h3>{head}</h3>")
            P.append(_row_table(ch[key]) if ch[key] else f"<p>{none}</p>")
    _section(P, "figures", "Figures that differ")
    P += _plots_section(page)
    _section(P, "summary", "Summary values that differ")
    P += _summary_section(page)
    _section(P, "series", "Time series")
    P += _series_section(page)
    _section(P, "provenance", "Provenance of both sides")
    P += _prov_section(page)
    P.append("</body></html>")
    return "\n".join(P) + "\n"


# --------------------------------------------------------------------------- write / CLI
def check_output(path) -> Path:
    """The page's path, refused (:class:`~replicate.diff.DiffError`, one line) when its
    directory does not exist or it is a directory."""
    path = Path(path)
    if path.is_dir():
        raise DiffError(f"{path}: --html needs a file name, not a directory")
    if not path.parent.is_dir():
        raise DiffError(f"{path}: directory {path.parent} does not exist (--html writes one file into an existing "
                        "directory)")
    return path


def write(path, text: str) -> None:
    """Write the page atomically (a temporary file beside ``path``, then a rename)."""
    from replicate.io.atomic import atomic_write_bytes

    try:
        atomic_write_bytes(Path(path), text.encode("utf-8"))
    except OSError as exc:
        raise DiffError(f"{path}: cannot write ({exc.strerror or exc})") from None


def main(args, root=None) -> int:
    """``diff A B --html OUT [--max-channels N]``: the terminal output and exit code of the
    diff, plus the page; 2 with one line for bad input (then no page) or an unreadable file
    (then the page lists it)."""
    n = getattr(args, "max_channels", DEFAULT_MAX_CHANNELS)
    try:
        if n is None or n < 0:
            raise DiffError(f"--max-channels must be >= 0 (got {n})")
        out = check_output(args.html)
        for p in (args.a, args.b):
            if Path(p).exists() and Path(p).resolve() == out.resolve():
                raise DiffError(f"{out}: --html would overwrite the input {p}")
        tol = diff.load_tolerances(args.tolerances) if getattr(args, "tolerances", None) else None
        page = collect(args.a, args.b, rtol=args.rtol, atol=args.atol, max_channels=n, root=root, tolerances=tol)
        write(out, render(page))
    except DiffError as exc:
        print(f"replicate: error: {exc}", file=sys.stderr)
        return 2
    if page["errors"]:
        e = page["errors"][0]
        more = f" and {len(page['errors']) - 1} more" if len(page["errors"]) > 1 else ""
        print(f"replicate: error: {e['message']}{more} (listed in {out}, with the rest of the diff)", file=sys.stderr)
        return 2
    return diff.print_doc(page["doc"], args.json, getattr(args, "fields", False))
