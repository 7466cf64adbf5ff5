"""Fig. 7 of Damaren 2000: the stability diagram, mu against mu*: Table 2 (experiment),
the sampled-data model, the continuous-time boundary and the line mu = mu* (eq. 21)."""
from __future__ import annotations

import numpy as np

from replicate.figures_common import pyplot, save
from replicate.io.tables import read_summary


def plot(results, png, pdf):
    plt = pyplot()
    s = read_summary(results / "table2" / "summary.json")["values"]
    pub = s["mu_cr_measured"]
    ms = np.array(s["mu_star"])
    fig, ax = plt.subplots(figsize=(5, 4.5))
    x = np.linspace(0, 1, 2)
    ax.fill_between(x, 0, x, color="tab:green", alpha=0.08)
    ax.fill_between(x, x, 1, color="tab:red", alpha=0.06)
    ax.plot(x, x, "k-", lw=1, label=r"$\mu = \mu^\star$ (eq. 21)")
    ax.plot(ms, [pub[i] for i in range(len(ms))], "ko", mfc="none", label=r"$\mu_{cr}$ measured (Table 2)")
    ax.plot(ms, s["mu_cr"], "x", color="tab:blue", label=r"$\mu_{cr}$ sampled-data model")
    ax.plot(ms, s["mu_cr_continuous"], "+", color="tab:orange", label=r"$\mu_{cr}$ continuous time")
    for i in s["calibration_rows"]:
        ax.annotate("cal", (ms[i - 1], s["mu_cr"][i - 1]), fontsize=6, xytext=(3, -8), textcoords="offset points")
    ax.text(0.65, 0.3, "stable", color="tab:green")
    ax.text(0.15, 0.75, "unstable", color="tab:red")
    ax.set_xlabel(r"$\mu^\star$")
    ax.set_ylabel(r"$\mu$")
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1)
    ax.set_aspect("equal")
    ax.set_title(f"Stability regions (zeta = {s['zeta_calibrated']:.4f}, calibrated)")
    ax.legend(loc="upper left", fontsize=7)
    save(fig, png, pdf)
