"""Fig. 4 of Damaren 2000: tip tracking error theta3 - rho_d for PD, PD + feedforward and
adaptive feedforward (mu* = 0.973, mu = 0.96)."""
from __future__ import annotations

import numpy as np

from replicate.figures_common import pyplot, save
from replicate.io.mcaplog import read_log
from replicate.io.tables import read_summary

LABELS = {"pd": "PD", "ff": "PD + feedforward (eq. 30)", "adaptive": "adaptive feedforward (eq. 41)"}


def plot(results, png, pdf):
    plt = pyplot()
    s = read_summary(results / "fig4" / "summary.json")["values"]
    fig, ax = plt.subplots(figsize=(7, 3.2))
    for law, label in LABELS.items():
        log = read_log(results / "fig4" / f"{law}.mcap", metadata=False)
        e = log.channels["/errors"]
        ax.plot(e["log_time"] * 1e-9, np.degrees(e["tip_error"]), label=label)
    ax.set_xlabel("time [s]")
    ax.set_ylabel(r"$\theta_3 - \rho_d$ [deg]")
    ax.set_title(f"Tracking errors (mu* = {s['mu_star']:.3f}, mu = {s['mu']:.2f}); "
                 f"paper: PD error on the order of $\\pm$4 deg")
    ax.legend(loc="upper right", title=f"friction b1 = b3 = {s['b1']:.1e} N m s/rad", title_fontsize=7)
    save(fig, png, pdf)
