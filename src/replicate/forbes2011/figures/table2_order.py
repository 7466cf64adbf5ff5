"""Headline figure: J2 against controller order n (Table 2 of Forbes & Damaren 2011):
printed, evaluated at the printed parameters under the calibrated weights, re-optimized;
third-order, full-order and unconstrained H2 levels for reference."""
from __future__ import annotations

from replicate.figures_common import pyplot, save
from replicate.io.tables import read_summary

__all__ = ["plot"]


def plot(results, png, pdf):
    plt = pyplot()
    s = read_summary(results / "table2" / "summary.json")["values"]
    fig, ax = plt.subplots(figsize=(6, 4))
    n = s["n"]
    ax.plot(n, s["J2_published"], "ks-", label="printed (Table 2)")
    ax.plot(n, s["J2_at_published"], "o--", label="printed parameters, calibrated weights")
    ax.plot(n, s["J2_optimized"], "^-", label="re-optimized (this work)")
    for name, style, label, pub in (("third_order", "C3", "third order (Sec. 5.1)", 2.8293),
                                    ("full_order", "C4", "full order (Sec. 5.3)", 2.8049),
                                    ("h2_optimal", "C5", "unconstrained H2", None)):
        p = results / name / "summary.json"
        if p.is_file():
            vals = read_summary(p)["values"]
            v = vals.get("J2")
            if "is_spr" in vals:
                label += " (SPR)" if vals["is_spr"] else " (not SPR)"
            if v is not None:
                ax.axhline(v, color=style, ls=":", label=f"{label}: {v:.4f}")
        if pub is not None:
            ax.plot([3 if name == "third_order" else 5.3], [pub], "x", color=style, ms=9, label=f"{label} printed")
    ax.set_xlabel("controller order n")
    ax.set_ylabel("closed-loop H2 norm J2")
    ax.set_xticks(n)
    ax.legend(fontsize=7)
    ax.set_title("SPR order evolution (Forbes & Damaren 2011, Table 2)")
    save(fig, png, pdf)
