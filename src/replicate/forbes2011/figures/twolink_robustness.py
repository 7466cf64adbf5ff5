"""Tip tracking error of each two-link SPR design with the link-2 payload (mass and
inertia) x0.5, x1, x1.5 on the nonlinear model: the passivity robustness claim of
Forbes & Damaren 2011 (Secs. 1, 3.1), from the saved MCAP logs."""
from __future__ import annotations

import numpy as np

from replicate.figures_common import pyplot, save
from replicate.forbes2011.figures.fig10_12_14 import DESIGNS
from replicate.io.mcaplog import read_log

__all__ = ["plot"]

RUNS = (("tracking", "payload x1", "k"), ("tracking_payload150", "payload x1.5", "C1"),
        ("tracking_payload050", "payload x0.5", "C2"))


def plot(results, png, pdf):
    plt = pyplot()
    fig, ax = plt.subplots(1, 3, figsize=(9.0, 3.2), sharey=True)
    for a, (res, lab, *_) in zip(ax, DESIGNS):
        for stem, rl, c in RUNS:
            log = read_log(results / res / f"{stem}.mcap", metadata=False)
            tip = log.channels["/tip"]
            t = tip["log_time"] * 1e-9
            a.semilogy(t, np.maximum(np.asarray(tip["error_norm"]), 1e-7), color=c, label=rl)
        a.set_title(lab, fontsize=9)
        a.set_xlabel("time t [s]")
    ax[0].set_ylabel("tip error |rho - rho_d| [m]")
    ax[0].legend(fontsize=7)
    save(fig, png, pdf)
