"""Robustness map of the unconstrained H2 controller under each weight set of the
calibration search (lambda = 0.1): whether "H2 is not SPR and not robust" (Sec. 4 of
Forbes & Damaren 2011) holds depends on the unstated weights. The panels share one
(logarithmic) colour scale, so the J2 levels of the weight sets compare directly."""
from __future__ import annotations

import numpy as np

from replicate.figures_common import VALLEY, pyplot, save
from replicate.forbes2011.figures.robustness_map import TICKS
from replicate.io.tables import read_summary

__all__ = ["plot"]


def plot(results, png, pdf):
    from matplotlib.colors import LogNorm
    from matplotlib.ticker import FixedLocator, NullFormatter, NullLocator

    plt = pyplot()
    sets = read_summary(results / "weights_sensitivity" / "summary.json")["values"]["sets"]
    fig, axes = plt.subplots(1, len(sets), figsize=(3.6 * len(sets) + 1.0, 3.6), sharey=True, squeeze=False,
                             layout="constrained")
    maps = [np.array([[np.nan if v is None else v for v in row] for row in s["h2_map"]["J2"]], dtype=float)
            for s in sets]
    v = np.concatenate([J[np.isfinite(J)] for J in maps])
    # one scale for the row: the lowest finite J2 to the 95th percentile of every finite cell
    norm = LogNorm(vmin=float(v.min()), vmax=float(np.percentile(v, 95)))
    im = None
    for ax, s, J in zip(axes[0], sets, maps):
        m = s["h2_map"]
        im = ax.pcolormesh(m["EI_factor"], m["tip_mass_factor"], J, shading="nearest", norm=norm)
        ax.set_xscale("log")
        ax.set_yscale("log")
        for a in (ax.xaxis, ax.yaxis):
            a.set_major_locator(FixedLocator(TICKS))
            a.set_major_formatter("{x:g}")
            a.set_minor_locator(NullLocator())
            a.set_minor_formatter(NullFormatter())
        ax.plot([1.0], [1.0], "w+", ms=10)
        ax.set_title(f"{s['family']}\nH2 {'SPR' if s['h2_is_spr'] else 'not SPR'}; unstable (white): "
                     f"{s['h2_unstable_cells']}/{J.size} (Ritz n = 5: {s['ritz5_unstable_cells']})", fontsize=8)
        ax.set_xlabel("EI multiplier")
        # off-nominal costs of searched optima (flat valleys; workflow/figure-precision.yaml)
        ax.set_gid(VALLEY)
    cb = fig.colorbar(im, ax=axes[0].tolist(), shrink=0.95, pad=0.02, extend="max")
    cb.set_label("closed-loop J2 of the H2 optimum [-]")
    cb.ax.yaxis.set_major_formatter("{x:g}")
    cb.ax.yaxis.set_minor_formatter("{x:g}")
    cb.ax.set_gid(VALLEY)
    axes[0, 0].set_ylabel("tip mass multiplier")
    save(fig, png, pdf)
