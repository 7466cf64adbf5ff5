"""J2 of the two-link designs (Forbes & Damaren 2011, Table 4 and Secs. 6.1, 6.3): printed,
at the printed (a, h_n) with Z and Kp re-optimized, and re-optimized (chain and best)."""
from __future__ import annotations

import numpy as np

from replicate.figures_common import VALLEY, pyplot, save
from replicate.io.tables import read_summary

__all__ = ["plot"]


def plot(results, png, pdf):
    plt = pyplot()
    t4 = read_summary(results / "table4" / "summary.json")["values"]
    dec = read_summary(results / "twolink_decoupled" / "summary.json")["values"]
    full = read_summary(results / "twolink_full_order" / "summary.json")["values"]
    n = np.arange(1, 6)
    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    ax.plot(n, t4["J2_printed"], "ks-", label="Table 4 printed")
    # searched optima (flat valleys) carry gid VALLEY, and so do the legend entries that print
    # their J2 (workflow/figure-precision.yaml); the printed rows do not
    ax.plot(n, t4["J2_at_published"], "o--", label="at printed (a, h_n), Z and Kp re-optimized", gid=VALLEY)
    ax.plot(n, t4["J2_optimized_chain"], "^-", label="re-optimized, warm-start chain (Sec. 5.2)", gid=VALLEY)
    ax.plot(n, t4["J2_optimized"], "v-", label="re-optimized, best start", gid=VALLEY)
    searched = []
    for v, style, lab, ours in ((full["J2"], "C3-", f"full order, every SPR controller (start: {full['winning_start']})", True),
                                (full["J2_eq7"], "C3--", "full order, eq. (7) as printed (6.3), ours", True),
                                (full["J2_printed"], "C3:", "full order printed", False),
                                (dec["J2"], "C4-", "decoupled (6.1), ours", True)):
        ax.axhline(v, color=style[:2], ls=style[2:] or "-", lw=1, label=f"{lab}: {v:.1f}", gid=VALLEY if ours else None)
        searched += [f"{lab}: {v:.1f}"] if ours else []
    ax.plot([], [], " ", label=f"decoupled printed: {dec['J2_printed']:.0f} (off scale)")
    ax.set_xticks(n)
    ax.set_xlabel("Ritz order n")
    ax.set_ylabel("closed-loop H2 norm J2")
    ax.set_title("Two-link MIMO SPR designs (J2 weights: one calibrated scale, Table 4 row 1)")
    leg = ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0)
    for t in leg.get_texts():
        if t.get_text() in searched:
            t.set_gid(VALLEY)
    save(fig, png, pdf)
