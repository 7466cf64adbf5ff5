"""Robustness map of the unconstrained H2 controller under each weight set of the
calibration search (lambda = 0.1): whether "H2 is not SPR and not robust" (Sec. 4 of
Forbes & Damaren 2011) holds depends on the unstated weights."""
from __future__ import annotations

import numpy as np

from replicate.figures_common import VALLEY, pyplot, save
from replicate.io.tables import read_summary

__all__ = ["plot"]


def plot(results, png, pdf):
    from matplotlib.ticker import NullFormatter

    plt = pyplot()
    sets = read_summary(results / "weights_sensitivity" / "summary.json")["values"]["sets"]
    fig, axes = plt.subplots(1, len(sets), figsize=(3.4 * len(sets), 3.4), sharey=True, squeeze=False)
    for ax, s in zip(axes[0], sets):
        m = s["h2_map"]
        J = np.array([[np.nan if v is None else v for v in row] for row in m["J2"]], dtype=float)
        im = ax.pcolormesh(m["EI_factor"], m["tip_mass_factor"], J, shading="nearest")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.xaxis.set_minor_formatter(NullFormatter())
        ax.yaxis.set_minor_formatter(NullFormatter())
        ax.plot([1.0], [1.0], "w+", ms=10)
        ax.set_title(f"{s['family']}\nH2 {'SPR' if s['h2_is_spr'] else 'not SPR'}, unstable "
                     f"{s['h2_unstable_cells']}/{J.size}; Ritz n=5: {s['ritz5_unstable_cells']}", fontsize=7)
        ax.set_xlabel("EI multiplier")
        # off-nominal costs of searched optima (flat valleys; workflow/figure-precision.yaml)
        ax.set_gid(VALLEY)
        fig.colorbar(im, ax=ax).ax.set_gid(VALLEY)
    axes[0, 0].set_ylabel("tip mass multiplier")
    save(fig, png, pdf)
