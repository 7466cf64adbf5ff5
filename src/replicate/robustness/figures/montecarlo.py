"""Figure ``montecarlo``: the robustness Monte Carlo grouped by paper (one row per plant:
Damaren 2000, Forbes 2011 single link, Forbes 2011 two link, Forbes 2012), three panels
per row:

(a) the probability of closed-loop stability over the sampled plants with its 95% Wilson
    interval, per controller;
(b) the distribution of the stability margin alpha (largest real part of the closed-loop
    poles [1/s]; stable left of 0) over the samples, per controller;
(c) the distribution of the paper's cost over the stable samples, per controller (log
    scale when it spans more than a decade), the nominal plant's cost marked.

A controller with a near-optimal set (``<c>_design_spread``, issue 24) gets a blue bar above
its row: the set's [lo, hi] of P(stable) in (a) and of the median cost in (c).

Box plots (median, quartiles, whiskers at the 0.5 and 99.5 percentiles, no single points)
instead of overlaid ECDFs: a row holds at most four controllers, each on its own line,
labelled once on the left. One legend, below the panels, inside the figure (the test
checks that it lies within the figure and that no two panels overlap).

Reads only ``results/robustness/montecarlo/{summary.json, samples.mcap}``.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

__all__ = ["plot", "draw", "GROUP_TITLES", "WHISKERS"]

#: row titles of the plants of data/robustness/montecarlo.yaml (another plant: its name)
GROUP_TITLES = {"damaren2000": "Damaren 2000: three-disk apparatus (Sec. 5)",
                "forbes2011": "Forbes & Damaren 2011: single link (Sec. 5)",
                "forbes2011_twolink": "Forbes & Damaren 2011: two-link arm, linearized (Sec. 6)",
                "forbes2012": "Forbes & Damaren 2012: Quanser link (Sec. V)"}
#: box-plot whiskers [percentiles]
WHISKERS = (0.5, 99.5)


def _groups(summary) -> dict:
    """``{plant: [controllers]}`` in sweep order (provenance.groups; else the name's paper prefix)."""
    names = list(summary["values"].get("controllers", []))
    plant_of = dict(summary.get("provenance", {}).get("groups", {}))
    out: dict[str, list[str]] = {}
    for c in names:
        out.setdefault(plant_of.get(c, c.split("_")[0]), []).append(c)
    return out


#: colour of a near-optimal set's [lo, hi] (``<controller>_design_spread``)
SPREAD_COLOR = "tab:blue"


def _spread_bar(ax, lohi, y):
    """A design spread [lo, hi] as a thick bar just above row ``y`` (at least 2 pt long, so a
    spread of zero still shows where it is)."""
    lo, hi = lohi
    if lo is None or hi is None:
        return
    from replicate.figures_common import SPREAD

    ax.plot([lo, hi], [y + 0.36, y + 0.36], color=SPREAD_COLOR, lw=3.0, solid_capstyle="butt", gid=SPREAD)
    ax.plot([0.5 * (lo + hi)], [y + 0.36], marker="|", color=SPREAD_COLOR, ms=5, mew=2.0, ls="none", gid=SPREAD)


def _box(ax, data, pos, color="0.55"):
    ax.boxplot(data, positions=pos, orientation="horizontal", widths=0.55, whis=WHISKERS, showfliers=False,
               patch_artist=True, manage_ticks=False, boxprops={"facecolor": "0.9", "edgecolor": color},
               medianprops={"color": "k", "linewidth": 1.2}, whiskerprops={"color": color},
               capprops={"color": color})


def draw(summary: dict, log):
    """The figure (matplotlib Figure) from a summary dict and a decoded ``samples`` log."""
    from matplotlib.lines import Line2D
    from matplotlib.ticker import FixedLocator, FuncFormatter, LogLocator, MaxNLocator, NullFormatter

    plain = FuncFormatter(lambda x, _: f"{x:g}")

    from replicate.figures_common import VALLEY, pyplot

    v, units = summary["values"], summary["units"]
    labels = dict(summary.get("provenance", {}).get("labels", {}))
    groups = _groups(summary)
    plt = pyplot()
    heights = [len(cs) + 1.6 for cs in groups.values()]
    fig = plt.figure(figsize=(7.4, 0.36 * sum(heights) + 0.6), layout="constrained")
    rows = fig.subfigures(len(groups), 1, height_ratios=heights, squeeze=False)[:, 0]
    for sub, (plant, cs) in zip(rows, groups.items()):
        y = np.arange(len(cs))[::-1].astype(float)  # top to bottom in sweep order
        axp, axa, axc = sub.subplots(1, 3, sharey=True, width_ratios=(1.0, 1.05, 1.05))
        if plant.startswith("forbes2011"):  # searched optima: one member of a flat valley each
            for ax in (axp, axa, axc):
                ax.set_gid(VALLEY)
        sub.suptitle(GROUP_TITLES.get(plant, plant), x=0.01, ha="left", fontsize=8.5, fontweight="bold")
        # (a) P(stable) and its Wilson interval
        p = np.array([v[f"{c}_p_stable"] for c in cs])
        lo = np.array([v[f"{c}_p_stable_lo"] for c in cs])
        hi = np.array([v[f"{c}_p_stable_hi"] for c in cs])
        axp.barh(y, p, color="0.8", height=0.55)
        axp.errorbar(p, y, xerr=[p - lo, hi - p], fmt="none", ecolor="k", capsize=2.5, lw=0.9)
        for yi, pi, hii in zip(y, p, hi):
            axp.text(0.03 if pi >= 0.25 else hii + 0.03, yi, f"{pi:.3f}", va="center", ha="left", fontsize=7)
        axp.set_xlim(0, 1.05)
        axp.set_xticks([0, 0.5, 1])
        for yi, c in zip(y, cs):  # the near-optimal set's spread of P(stable) (issue 24)
            if (ds := v.get(f"{c}_design_spread")) is not None:
                _spread_bar(axp, ds["p_stable"], yi)
        # (b) alpha over all samples
        alphas = [np.asarray(log.field(f"/{plant}", f"{c}_alpha"), dtype=float) for c in cs]
        _box(axa, alphas, y)
        axa.axvline(0.0, color="tab:red", lw=0.8, ls="--")
        spread = max(float(np.abs(a).max()) for a in alphas)
        typical = float(np.median([abs(np.median(a)) for a in alphas]))
        if typical > 0 and spread / typical > 20:  # one loop far off: keep the others readable
            axa.set_xscale("symlog", linthresh=typical)
            lim = axa.get_xlim()
            decades = [s * 10.0**k for k in range(-3, 4) for s in (-1, 1)] + [0.0]
            axa.xaxis.set_major_locator(FixedLocator(sorted(t for t in decades if lim[0] <= t <= lim[1]
                                                            and (t == 0 or abs(t) >= 3 * typical))))
            axa.xaxis.set_major_formatter(plain)
            axa.xaxis.set_minor_formatter(NullFormatter())
        # (c) cost over the stable samples; the nominal plant's cost marked
        costs = [np.asarray(log.field(f"/{plant}", f"{c}_cost"), dtype=float) for c in cs]
        costs = [x[np.isfinite(x)] for x in costs]
        shown = [(yi, x) for yi, x in zip(y, costs) if x.size]
        if shown:
            _box(axc, [x for _, x in shown], [yi for yi, _ in shown])
        for yi, c, x in zip(y, cs, costs):
            if (ds := v.get(f"{c}_design_spread")) is not None and None not in ds["cost_median"]:
                _spread_bar(axc, ds["cost_median"], yi)
            nom = v.get(f"{c}_nominal_cost")
            if nom is not None:
                axc.plot([nom], [yi], marker="|", color="tab:red", ms=11, mew=1.8, ls="none")
            if not x.size:
                axc.text(0.5, yi, "no stable sample", transform=axc.get_yaxis_transform(), ha="center",
                         va="center", fontsize=7, color="0.35")
        data = np.concatenate([x for _, x in shown]) if shown else np.array([])
        if data.size and data.min() > 0 and data.max() / data.min() > 10:
            axc.set_xscale("log")
            axc.xaxis.set_major_locator(LogLocator(base=10, subs=(1.0, 3.0)))
            axc.xaxis.set_major_formatter(plain)
            axc.xaxis.set_minor_formatter(NullFormatter())
        unit = units.get(f"{cs[0]}_cost_median", "cost").split(";")[0].strip()
        axp.set_yticks(y, [labels.get(c, c) for c in cs], fontsize=8)
        axp.set_ylim(-0.7, len(cs) - 0.3)
        for ax in (axa, axc):
            ax.tick_params(axis="y", left=False, labelleft=False)
            ax.tick_params(axis="x", labelsize=7.5)
            if ax.get_xscale() == "linear":
                ax.xaxis.set_major_locator(MaxNLocator(nbins=5))
        axp.tick_params(axis="x", labelsize=7.5)
        axp.set_xlabel("P(stable), 95 % interval", fontsize=7.5)
        axa.set_xlabel(r"$\alpha = \max\,\mathrm{Re}\,\lambda$ [1/s] (stable < 0)", fontsize=7.5)
        axc.set_xlabel(f"{unit}, stable samples", fontsize=7.5)
    handles = [Line2D([], [], marker="|", color="tab:red", ms=9, mew=1.8, ls="none", label="nominal plant"),
               Line2D([], [], color="k", lw=1.2, label="median"),
               Line2D([], [], color="0.55", lw=1.0, label=f"box: quartiles, whiskers {WHISKERS[0]:g}-{WHISKERS[1]:g} %"),
               Line2D([], [], color="tab:red", lw=0.8, ls="--", label="stability limit")]
    if any(k.endswith("_design_spread") for k in v):
        handles.append(Line2D([], [], color=SPREAD_COLOR, lw=3.0, solid_capstyle="butt",
                              label="near-optimal set: P(stable), median cost"))
    n = summary["values"].get(f"{next(iter(groups.values()))[0]}_n") if groups else None
    handles.append(Line2D([], [], ls="none", label=f"N = {n} plants per controller"))
    fig.legend(handles=handles, loc="outside lower center", ncols=3, fontsize=7, frameon=False, handlelength=1.4,
               columnspacing=1.2)
    return fig


def plot(results_dir: Path, png, pdf) -> None:
    """Draw the figure from ``results_dir/montecarlo/`` and save it (PNG and PDF)."""
    from replicate.figures_common import save
    from replicate.io.mcaplog import read_log
    from replicate.io.tables import read_summary

    res = Path(results_dir) / "montecarlo"
    fig = draw(read_summary(res / "summary.json"), read_log(res / "samples.mcap", metadata=False))
    save(fig, png, pdf)
