"""Sensitivity of the computed mu_cr (Table 2) to the modal damping ratio, which the paper
does not state, with the calibrated value marked."""
from __future__ import annotations

import numpy as np

from replicate.figures_common import pyplot, save
from replicate.io.tables import read_summary


def plot(results, png, pdf):
    plt = pyplot()
    s = read_summary(results / "table2" / "summary.json")["values"]
    sens = s["mu_cr_zeta_sensitivity"]
    ms = np.array(s["mu_star"])
    fig, ax = plt.subplots(figsize=(6, 3.5))
    for z, vals in sens.items():
        v = np.array([np.nan if x is None else x for x in vals])
        ax.plot(ms, v - ms, "o-", ms=3, lw=0.8, label=f"zeta = {float(z):g}")
    v = np.array(s["mu_cr"]) - ms
    ax.plot(ms, v, "k*", ms=8, label=f"calibrated zeta = {s['zeta_calibrated']:.4f}")
    ax.set_xlabel(r"$\mu^\star$")
    ax.set_ylabel(r"$\mu_{cr} - \mu^\star$")
    ax.set_title("mu_cr vs modal damping (zeta = 0, zero delay: a knife-edge, no stable mu but row 6)", fontsize=9)
    ax.legend(fontsize=7)
    save(fig, png, pdf)
