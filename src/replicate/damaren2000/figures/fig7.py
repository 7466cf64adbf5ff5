"""Fig. 7 of Damaren 2000: the stability diagram, mu against mu*: Table 2 (experiment), the
stable intervals of mu of the sampled-data model for every row (not only their upper end
mu_cr), the continuous-time boundary and the line mu = mu* (eq. 21). Only the model's
stable intervals, in the chosen configuration, are shaded as stable (row 1 is unstable
below its lower end); the two sides of mu = mu* are labelled by passivity (eq. 21), which
is what the paper's regions mean ("stable" for a strictly passive feedback), not by the
stability of the sampled loop."""
from __future__ import annotations

import numpy as np

from replicate.figures_common import pyplot, save
from replicate.io.tables import read_summary


def plot(results, png, pdf):
    plt = pyplot()
    s = read_summary(results / "table2" / "summary.json")["values"]
    pub = s["mu_cr_measured"]
    ms = np.array(s["mu_star"])
    fig, ax = plt.subplots(figsize=(5.4, 4.8))
    x = np.linspace(0, 1, 2)
    ax.plot(x, x, "k-", lw=1, label=r"$\mu = \mu^\star$ (eq. 21)")
    w = 0.008
    for i, m in enumerate(ms):
        for k, (lo, hi) in enumerate(s["stable_intervals"][i]):
            ax.fill_between([m - w, m + w], lo, hi, color="tab:blue", alpha=0.35, lw=0,
                            label="stable $\\mu$, sampled-data model (chosen configuration)"
                            if i == 0 and k == 0 else None)
        for k, (lo, hi) in enumerate(s["unstable_intervals"][i]):
            ax.plot([m, m], [lo, hi], color="tab:red", lw=1.5, alpha=0.7,
                    label="unstable $\\mu$, sampled-data model" if i == 0 and k == 0 else None)
    lower = s["mu_cr_lower"]
    for i, lo in enumerate(lower):
        if lo is not None:
            ax.annotate(f"row {i + 1}: unstable below {lo:.2f}", (ms[i], lo), fontsize=6, xytext=(-100, -45),
                        textcoords="offset points", arrowprops={"arrowstyle": "-", "lw": 0.5})
    ax.plot(ms, [pub[i] for i in range(len(ms))], "ko", mfc="none", ms=5, label=r"$\mu_{cr}$ measured (Table 2)")
    ax.plot(ms, s["mu_cr"], "_", color="tab:blue", ms=9, mew=1.5, label=r"$\mu_{cr}$ sampled-data model")
    ax.plot(ms, s["mu_cr_continuous"], "+", color="tab:orange", label=r"$\mu_{cr}$ continuous time")
    for i in s["calibration_rows"]:
        ax.annotate("cal", (ms[i - 1], s["mu_cr"][i - 1]), fontsize=6, xytext=(4, 2), textcoords="offset points")
    box = {"facecolor": "white", "edgecolor": "none", "alpha": 0.85, "pad": 1}
    ax.text(0.62, 0.3, r"$\mu < \mu^\star$: passive (eq. 21)", color="0.3", fontsize=7, bbox=box)
    ax.text(0.12, 0.62, r"$\mu > \mu^\star$: not passive", color="0.3", fontsize=7, bbox=box)
    ax.set_xlabel(r"$\mu^\star$")
    ax.set_ylabel(r"$\mu$")
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1)
    ax.set_aspect("equal")
    ax.set_title(f"Stability regions (zeta = {s['zeta_calibrated']:.4f}, calibrated on rows 1-5)", fontsize=9)
    ax.legend(loc="upper left", fontsize=6)
    save(fig, png, pdf)
