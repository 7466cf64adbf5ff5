"""The figure of a paper's ``counterfactual`` result (issue 31, item 8): its findings' rows
against their candidate inputs, each cell the change the row needs on a log scale (log10 of
needed / printed, +-2 decades), typographic patterns marked. A reader sees at a glance which
inconsistencies look like typos (a pattern, a small change, plausible) and which are
structural (outside the range, or only changes that break reproduced rows)."""
from __future__ import annotations

from replicate.figures_common import pyplot, save
from replicate.io.tables import read_summary

__all__ = ["plot_counterfactual"]


#: the column of a row's printed output that no pattern it declares (``outputs``) matches
OUTPUT_COLUMN = "printed output (nearest pattern)"


def _cells(values: dict):
    rows, cols, cells = [], [], {}
    for fid, f in values["findings"].items():
        for r in f["rows"]:
            near = r.get("output_nearest")
            if near is not None and not near["matches"]:
                label = f"{fid}: {r['row']}"
                rows.append(label) if label not in rows else None
                cols.append(OUTPUT_COLUMN) if OUTPUT_COLUMN not in cols else None
                cells[(label, OUTPUT_COLUMN)] = {"status": "output", **near}
            for c in r["candidates"]:
                label = f"{fid}: {r['row']}" + (f" [{c['reading']}]" if c.get("reading") else "")
                if label not in rows:
                    rows.append(label)
                if c["parameter"] not in cols:
                    cols.append(c["parameter"])
                cells[(label, c["parameter"])] = c
    return rows, cols, cells


def plot_counterfactual(results, png, pdf, paper: str):
    """Draw ``figures/<paper>/counterfactual.{png,pdf}`` from ``results/<paper>/counterfactual/summary.json``."""
    import numpy as np

    plt = pyplot()
    values = read_summary(results / "counterfactual" / "summary.json")["values"]
    rows, cols, cells = _cells(values)
    fig, ax = plt.subplots(figsize=(max(6.0, 0.55 * len(cols) + 4.5), max(2.5, 0.32 * len(rows) + 1.6)))
    grid = np.full((len(rows), len(cols)), np.nan)
    for (r, p), c in cells.items():
        if c["status"] in ("agrees", "agrees as printed") and c.get("log10_change") is not None:
            grid[rows.index(r), cols.index(p)] = max(-2.0, min(2.0, c["log10_change"]))
    im = ax.imshow(np.ma.masked_invalid(grid), cmap="coolwarm", vmin=-2, vmax=2, aspect="auto")
    for (r, p), c in cells.items():
        i, j = rows.index(r), cols.index(p)
        if c["status"] == "outside the range":
            ax.text(j, i, "<<" if c.get("side") == "below" else ">>", ha="center", va="center", fontsize=6, color="0.3")
        elif c["status"] == "no value in range":
            ax.text(j, i, "-", ha="center", va="center", fontsize=7, color="0.5")
        elif c["status"] == "output":  # no pattern of the printed output: the nearest and how far
            ax.text(j, i, f"none; {c['meant']}\ncomputed x{c['ratio']:.3g}", ha="center", va="center", fontsize=5,
                    color="0.3")
        else:
            txt = f"{c['rel_change']:+.0%}" if abs(c["rel_change"]) < 10 else f"x{1 + c['rel_change']:.3g}"
            ax.text(j, i, txt, ha="center", va="center", fontsize=5.5, color="k" if c["plausible"] else "0.45")
            if c.get("pattern"):
                ax.add_patch(plt.Rectangle((j - 0.48, i - 0.46), 0.96, 0.92, fill=False, lw=1.4, ec="k"))
            if not c["plausible"]:
                ax.plot([j - 0.45, j + 0.45], [i + 0.4, i - 0.4], color="0.4", lw=0.6)
    ax.set_xticks(range(len(cols)), cols, rotation=40, ha="right", fontsize=6.5)
    ax.set_yticks(range(len(rows)), rows, fontsize=6)
    cb = fig.colorbar(im, ax=ax, fraction=0.03, pad=0.02)
    cb.set_label("log10(needed / printed)", fontsize=7)
    cb.ax.tick_params(labelsize=6)
    ax.set_title(f"{paper}: what would agree (boxed: a typographic pattern; struck: breaks a reproduced row; "
                 f">> / <<: outside +-2 decades; -: no value in range"
                 + ("; none: no pattern of the printed output" if OUTPUT_COLUMN in cols else "") + ")", fontsize=7)
    if not rows:
        ax.text(0.5, 0.5, "no finding row searched", transform=ax.transAxes, ha="center")
    save(fig, png, pdf)
