"""Figure ``montecarlo``: per controller, the probability of closed-loop stability over the
sampled plants (95% Wilson interval), the distribution of the stability margin alpha
(largest real part of the closed-loop poles, ECDF; stable left of 0), and the
distribution of the paper's cost over the stable samples (one panel per cost and unit,
so that, e.g., the H2 and SPR/hybrid designs of one paper share an axis).

Reads only ``results/robustness/montecarlo/{summary.json, samples.mcap}``.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

__all__ = ["plot"]


def plot(results_dir: Path, png, pdf) -> None:
    from replicate.figures_common import pyplot, save
    from replicate.io.mcaplog import read_log
    from replicate.io.tables import read_summary

    res = Path(results_dir) / "montecarlo"
    summary = read_summary(res / "summary.json")
    log = read_log(res / "samples.mcap", metadata=False)
    v, units = summary["values"], summary["units"]
    names = list(v.get("controllers", []))
    labels = dict(summary.get("provenance", {}).get("labels", {}))
    groups: dict[str, list[str]] = {}
    for c in names:
        # one panel per paper and cost (the paper is the name's prefix): a paper's H2 and
        # SPR/hybrid designs share an axis, different papers' J2 do not
        unit = units.get(f"{c}_cost_median", "cost").split(";")[0].strip()
        groups.setdefault(f"{c.split('_')[0]}: {unit}", []).append(c)
    plt = pyplot()
    ncol = 2 + len(groups)
    fig, axes = plt.subplots(1, ncol, figsize=(3.3 * ncol, 0.45 * len(names) + 2.2), squeeze=False)
    axes = axes[0]
    y = np.arange(len(names))[::-1]
    lab = [labels.get(c, c) for c in names]

    ax = axes[0]
    p = np.array([v[f"{c}_p_stable"] for c in names])
    lo = np.array([v[f"{c}_p_stable_lo"] for c in names])
    hi = np.array([v[f"{c}_p_stable_hi"] for c in names])
    ax.barh(y, p, color="0.75", height=0.6)
    ax.errorbar(p, y, xerr=[p - lo, hi - p], fmt="none", ecolor="k", capsize=3, lw=1)
    for yi, pi, c in zip(y, p, names):
        ax.text(0.02, yi, f"{pi:.2f} (n={v[f'{c}_n']})", va="center", fontsize=7)
    ax.set_yticks(y, lab)
    ax.set_xlim(0, 1.0)
    ax.set_xlabel("P(stable)")
    ax.set_title("(a) stability probability", fontsize=9)

    ax = axes[1]
    colors = plt.get_cmap("tab10" if len(names) <= 10 else "tab20").colors
    for i, c in enumerate(names):
        a = np.sort(log.field(f"/{c}", "alpha"))
        ax.step(a, np.arange(1, a.size + 1) / max(a.size, 1), where="post", label=labels.get(c, c),
                color=colors[i % len(colors)])
    ax.axvline(0.0, color="k", lw=0.8, ls="--")
    ax.set_xlabel(r"$\alpha = \max\,\mathrm{Re}\,\lambda$ [1/s]")
    ax.set_ylabel("fraction of samples")
    ax.set_title("(b) stability margin (ECDF)", fontsize=9)
    ax.legend(fontsize=6, loc="upper center", bbox_to_anchor=(0.5, -0.2), ncol=2)

    for g, (ax, (unit, members)) in enumerate(zip(axes[2:], groups.items())):
        shown = [c for c in members if np.isfinite(log.field(f"/{c}", "cost")).any()]
        pos = np.arange(len(shown))[::-1]  # top to bottom in sweep order, as in (a)
        if shown:
            data = [log.field(f"/{c}", "cost")[np.isfinite(log.field(f"/{c}", "cost"))] for c in shown]
            ax.boxplot(data, positions=pos, orientation="horizontal", widths=0.5, flierprops={"markersize": 2})
            for j, c in zip(pos, shown):
                nom = v.get(f"{c}_nominal_cost")
                if nom is not None:
                    ax.plot([nom], [j], "r|", ms=12, mew=1.5)
            ax.set_yticks(pos, [labels.get(c, c) for c in shown])
            lo_, hi_ = min(float(d.min()) for d in data), max(float(d.max()) for d in data)
            if lo_ > 0 and hi_ / lo_ > 10:
                from matplotlib.ticker import NullFormatter

                ax.set_xscale("log")
                ax.xaxis.set_minor_formatter(NullFormatter())
        ax.set_xlabel(unit)
        ax.set_title(f"({chr(ord('c') + g)}) cost over stable samples (red: nominal)", fontsize=9)
    fig.tight_layout()
    save(fig, png, pdf)
