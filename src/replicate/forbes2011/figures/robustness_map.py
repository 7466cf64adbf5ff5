"""Robustness map: J2 of each design over tip-mass and EI multipliers (blank = unstable).

Top row: J2 per cell. For a searched design with a near-optimal set (results/forbes2011/
design_spread; parameters.yaml design_spread.claim_design) the cell shows the set's worst
member (the largest J2; blank when any member is unstable), the member the paper's
robustness claim is tested on; otherwise the reported design. Bottom row: the width of
the set's spread per cell, (hi - lo) / lo in percent: what J2 at the nominal plant does not
pin down off-nominal.
"""
from __future__ import annotations

import numpy as np

from replicate.figures_common import SPREAD, VALLEY, pyplot, save
from replicate.io.tables import read_summary

__all__ = ["plot", "ITEMS"]

#: top of the spread row's (fixed, logarithmic) colour scale [%]: from the set's J2 band at
#: the nominal plant to 1 %, so the scale does not move with the set (a wider cell saturates;
#: the panel title prints the largest)
SPREAD_TOP_PCT = 1.0
#: (result, summary key, title, design_spread design or None)
ITEMS = (("table2", "robustness_map_n5", "Ritz n=5 (SPR)", "table2_n5"),
         ("third_order", "robustness_map", "third order (SPR)", "third_order"),
         ("full_order", "robustness_map", "full order (SPR)", "full_order"),
         ("h2_optimal", "robustness_map", "unconstrained H2", None))


def _grid(rows, pick):
    return np.array([[np.nan if (x := pick(c)) is None else x for c in row] for row in rows], dtype=float)


#: ticks of the multiplier axes (the map spans parameters.yaml robustness.map_tip_mass, map_EI)
TICKS = (0.25, 0.5, 1.0, 2.0, 4.0)


def _log_axes(ax):
    from matplotlib.ticker import FixedLocator, NullFormatter, NullLocator

    ax.set_xscale("log")
    ax.set_yscale("log")
    for a in (ax.xaxis, ax.yaxis):
        a.set_major_locator(FixedLocator(TICKS))
        a.set_major_formatter("{x:g}")
        a.set_minor_locator(NullLocator())
        a.set_minor_formatter(NullFormatter())
    ax.plot([1.0], [1.0], "w+", ms=10)


def _pooled_norm(maps):
    """One colour scale for a row of J2 maps (shared by their one colour bar): from the lowest finite J2 of the row to the 95th
    percentile of all its finite cells (a few cells near instability would wash the rest out)."""
    from matplotlib.colors import Normalize

    v = np.concatenate([J[np.isfinite(J)] for J in maps]) if maps else np.zeros(0)
    return Normalize(vmin=float(v.min()), vmax=float(np.percentile(v, 95))) if v.size else Normalize(0, 1)


def plot(results, png, pdf):
    plt = pyplot()
    sp_path = results / "design_spread" / "summary.json"
    spread = read_summary(sp_path)["values"] if sp_path.is_file() else {}
    worst = spread.get("claim_design", "worst") == "worst"
    fig, axes = plt.subplots(2, 4, figsize=(13, 6.8), sharey=True, height_ratios=(1, 1), layout="constrained")
    # first pass: every panel's J2 map, so the top row shares one colour scale
    panels = []
    for k, (res, key, title, sd) in enumerate(ITEMS):
        ax, axw = axes[0, k], axes[1, k]
        p = results / res / "summary.json"
        if not p.is_file():
            ax.set_title(f"{title}: missing")
            axw.set_visible(False)
            continue
        vals = read_summary(p)["values"]
        m = vals[key]
        if "is_spr" in vals:
            title += " (SPR)" if vals["is_spr"] else " (not SPR)"
        fm, fe = np.array(m["tip_mass_factor"]), np.array(m["EI_factor"])
        J = np.array([[np.nan if v is None else v for v in row] for row in m["J2"]], dtype=float)
        cells = spread.get(sd, {}).get("robustness_map", {}).get("design_spread") if sd else None
        if cells is not None:
            n = spread[sd]["n_in_band"]
            lo, hi = _grid(cells, lambda c: c[0]), _grid(cells, lambda c: c[1])
            if worst:
                J = hi
                title += f"\nworst of {n} near-optimal designs"
        panels.append((k, title, fm, fe, J, cells, sd, lo if cells is not None else None,
                       hi if cells is not None else None))
    norm = _pooled_norm([J for *_, J, _c, _s, _l, _h in panels])
    im = imw = None
    for k, title, fm, fe, J, cells, sd, lo, hi in panels:
        ax, axw = axes[0, k], axes[1, k]
        im = ax.pcolormesh(fe, fm, J, shading="nearest", norm=norm)
        _log_axes(ax)
        ax.set_title(f"{title}\nunstable (white): {int(np.sum(~np.isfinite(J)))}/{J.size}", fontsize=8)
        # the off-nominal costs of a searched optimum, one member of a flat valley, and the
        # colour scale they set (workflow/figure-precision.yaml)
        ax.set_gid(VALLEY)
        if cells is None:
            axw.text(0.5, 0.5, "a unique optimum:\nno near-optimal set" if sd is None else "no design spread",
                     ha="center", va="center", transform=axw.transAxes, fontsize=8, color="0.35")
            axw.axis("off")
            continue
        from matplotlib.colors import LogNorm

        width = 100 * (hi - lo) / lo
        b = 100 * spread["band"]  # a fixed scale, from the band (the set at the nominal plant) up
        imw = axw.pcolormesh(fe, fm, np.clip(width, b, None), shading="nearest", cmap="magma",
                             norm=LogNorm(vmin=b, vmax=SPREAD_TOP_PCT))
        _log_axes(axw)
        axw.set_title(f"J2 spread over the set [%]\nlargest: {np.nanmax(width):.2g} %", fontsize=8)
        # the range over a few members of a flat valley: a sample statistic (figure-precision.yaml)
        axw.set_gid(SPREAD)
    # one colour scale per row, one colour bar each
    if im is not None:
        cb = fig.colorbar(im, ax=axes[0, :].tolist(), shrink=0.9, pad=0.01, extend="max")
        cb.set_label("closed-loop J2 [-]")
        cb.ax.set_gid(VALLEY)
    if imw is not None:
        cb = fig.colorbar(imw, ax=axes[1, :].tolist(), shrink=0.9, pad=0.01, extend="both")
        cb.set_label("J2 spread over the set [%]")
        cb.ax.set_gid(SPREAD)
    for ax in axes[1]:
        ax.set_xlabel("EI multiplier")
    axes[0, 0].set_ylabel("tip mass multiplier")
    axes[1, 0].set_ylabel("tip mass multiplier")
    if spread:
        fig.text(0.5, 0.005, f"Set: the reported design and every re-search from a perturbed start that ends with J2 "
                 f"within {spread['band']:g} (relative) of it (results/forbes2011/design_spread). Bottom: "
                 f"(hi - lo) / lo of J2 over the set, per cell, on a fixed scale from the band to "
                 f"{SPREAD_TOP_PCT:g} %.", ha="center", va="bottom", fontsize=7.5,
                 color="0.3")
        fig.get_layout_engine().set(rect=(0, 0.035, 1, 0.965))  # room for the note
    save(fig, png, pdf)
