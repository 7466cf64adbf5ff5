"""Tip position and rate from [rho(0), rho'(0)] = [pi/4, 1] (Figs. 3, 6, 8 of Forbes &
Damaren 2011). Columns: the Ritz controllers of Table 2, n = 1..5, at the printed parameters
(solid, Fig. 6; ``table2/responses_published.mcap``) and re-optimized under the fitted weights
(dashed; ``responses_optimized.mcap``), nominal plant; orders whose curves overlap
(:func:`replicate.figures_common.overlap_groups`) share one legend entry. Then the re-optimized
third-order (Fig. 3), full-order (Fig. 8) and unconstrained H2 designs, nominal (dashed) and
with the tip mass x1.5 (dotted)."""
from __future__ import annotations

import json

import numpy as np

from replicate.figures_common import overlap_groups, overlap_label, pyplot, save
from replicate.io.mcaplog import read_log, topic_name

__all__ = ["plot", "RITZ", "OTHERS"]

#: (log, line style, line width, column title): the printed Table 2 rows, then the re-optimized ones
RITZ = (("table2/responses_published.mcap", "-", 1.4, "Ritz n = 1..5, printed Table 2\nparameters (Fig. 6): solid"),
        ("table2/responses_optimized.mcap", "--", 1.2, "Ritz n = 1..5, re-optimized\n(this replication): dashed"))
#: (log, column title, colour)
OTHERS = (("third_order/responses.mcap", "third order (Sec. 5.1, Fig. 3)\nre-optimized", "C5"),
          ("full_order/responses.mcap", "full order (Sec. 5.3, Fig. 8)\nre-optimized", "C6"),
          ("h2_optimal/responses.mcap", "unconstrained H2\n({spr})", "C7"))
ORDERS = (1, 2, 3, 4, 5)


def _ritz(path):
    """``[(t, [rho, rhodot])]`` per n of a Table 2 responses log, nominal plant (None: no log)."""
    if not path.is_file():
        return None
    ch = read_log(path, metadata=False).channels
    out = []
    for n in ORDERS:
        c = ch[topic_name(f"n{n}_nominal")]
        out.append((c["log_time"] * 1e-9, [np.asarray(c["rho"]), np.asarray(c["rhodot"])]))
    return out


def plot(results, png, pdf):
    plt = pyplot()
    fig, axes = plt.subplots(2, len(RITZ) + len(OTHERS), figsize=(15, 5.6), sharex=True, sharey="row")
    sets = [_ritz(results / path) for path, *_ in RITZ]
    allc = [ys for s in sets if s for _, ys in s]
    ranges = [float(np.ptp(np.concatenate([c[k] for c in allc]))) for k in range(2)] if allc else None
    for col, (s, (_, ls, lw, title)) in enumerate(zip(sets, RITZ)):
        axes[0, col].set_title(title, fontsize=8.5)
        if s is None:
            continue
        for grp in overlap_groups([ys for _, ys in s], ranges=ranges):
            t, (rho, rd) = s[grp[0]]
            lab = overlap_label([ORDERS[k] for k in grp], "n = ")
            axes[0, col].plot(t, rho, ls, color=f"C{grp[0]}", lw=lw, label=lab)
            axes[1, col].plot(t, rd, ls, color=f"C{grp[0]}", lw=lw)
        axes[0, col].legend(fontsize=7)
    for col, (path, title, color) in enumerate(OTHERS, start=len(RITZ)):
        f = results / path
        if "{spr}" in title:  # the H2 optimum's certificate, as computed (h2_optimal is_spr)
            summ = f.parent / "summary.json"
            spr = json.loads(summ.read_text())["values"].get("is_spr") if summ.is_file() else None
            title = title.format(spr={True: "SPR", False: "not SPR", None: "SPR not known"}[spr])
        axes[0, col].set_title(title, fontsize=8.5)
        if not f.is_file():
            continue
        log = read_log(f, metadata=False)
        for tag, ls, lw, lab in (("nominal", "--", 1.2, "nominal"), ("tip_mass_x1.5", ":", 1.4, "tip mass x1.5")):
            ch = log.channels.get(topic_name(tag))
            if ch is None:
                continue
            t = ch["log_time"] * 1e-9
            axes[0, col].plot(t, ch["rho"], ls, color=color, lw=lw, label=lab)
            axes[1, col].plot(t, ch["rhodot"], ls, color=color, lw=lw)
        axes[0, col].legend(fontsize=7)
    for ax in axes[1]:
        ax.set_xlabel("time t [s]")
    for ax in axes.flat:
        ax.axhline(0, color="k", lw=0.5)
    axes[0, 0].set_ylabel("tip position rho [m]")
    axes[1, 0].set_ylabel("tip rate rho' [m/s]")
    fig.tight_layout()
    save(fig, png, pdf)
