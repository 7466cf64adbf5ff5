"""Robustness map: J2 of each design over tip-mass and EI multipliers (blank = unstable)."""
from __future__ import annotations

import numpy as np

from replicate.figures_common import VALLEY, pyplot, save
from replicate.io.tables import read_summary

__all__ = ["plot"]


def plot(results, png, pdf):
    plt = pyplot()
    items = [("table2", "robustness_map_n5", "Ritz n=5 (SPR)"), ("third_order", "robustness_map", "third order (SPR)"),
             ("full_order", "robustness_map", "full order (SPR)"), ("h2_optimal", "robustness_map", "unconstrained H2")]
    fig, axes = plt.subplots(1, 4, figsize=(13, 3.4), sharey=True)
    for ax, (res, key, title) in zip(axes, items):
        p = results / res / "summary.json"
        if not p.is_file():
            ax.set_title(f"{title}: missing")
            continue
        vals = read_summary(p)["values"]
        m = vals[key]
        if "is_spr" in vals:
            title += " (SPR)" if vals["is_spr"] else " (not SPR)"
        J = np.array([[np.nan if v is None else v for v in row] for row in m["J2"]], dtype=float)
        fm, fe = np.array(m["tip_mass_factor"]), np.array(m["EI_factor"])
        im = ax.pcolormesh(fe, fm, J, shading="nearest", vmin=np.nanmin(J) if np.isfinite(J).any() else 0,
                           vmax=np.nanpercentile(J, 95) if np.isfinite(J).any() else 1)
        ax.set_xscale("log")
        ax.set_yscale("log")
        from matplotlib.ticker import NullFormatter

        ax.xaxis.set_minor_formatter(NullFormatter())
        ax.yaxis.set_minor_formatter(NullFormatter())
        ax.plot([1.0], [1.0], "w+", ms=10)
        ax.set_title(f"{title}\nunstable: {int(np.sum(~np.isfinite(J)))}/{J.size}", fontsize=8)
        ax.set_xlabel("EI multiplier")
        # the off-nominal costs of a searched optimum, one member of a flat valley, and the
        # colour scale they set (workflow/figure-precision.yaml)
        ax.set_gid(VALLEY)
        fig.colorbar(im, ax=ax).ax.set_gid(VALLEY)
    axes[0].set_ylabel("tip mass multiplier")
    save(fig, png, pdf)
