"""Nonlinear slew theta_a -> theta_b of the two-link arm under the three SPR designs
(Forbes & Damaren 2011, Figs. 10, 12, 14), from the saved MCAP logs."""
from __future__ import annotations

import numpy as np

from replicate.figures_common import pyplot, save
from replicate.io.mcaplog import read_log

__all__ = ["plot", "DESIGNS"]

DESIGNS = (("twolink_decoupled", "decoupled (6.1)", "C4"), ("table4", "g(s) Z, n = 5 (6.2)", "C0"),
           ("twolink_full_order", "full order (6.3)", "C3"))


def plot(results, png, pdf):
    plt = pyplot()
    fig, ax = plt.subplots(3, 2, figsize=(8.0, 7.2), sharex=True)
    for k, (res, lab, c) in enumerate(DESIGNS):
        log = read_log(results / res / "tracking.mcap", metadata=False)
        tip, tq, el = log.channels["/tip"], log.channels["/torques"], log.channels["/elastic"]
        t = tip["log_time"] * 1e-9
        rho, rd = np.asarray(tip["rho"]), np.asarray(tip["rho_d"])
        v = np.asarray(tip["rho_dot"])
        if k == 0:
            ax[0, 0].plot(t, rd[:, 0], "k:", label="desired")
            ax[0, 1].plot(t, rd[:, 1], "k:")
        ax[0, 0].plot(t, rho[:, 0], color=c, label=lab)
        ax[0, 1].plot(t, rho[:, 1], color=c)
        ax[1, 0].plot(t, v[:, 0], color=c)
        ax[1, 1].plot(t, v[:, 1], color=c)
        tau = np.asarray(tq["tau"])
        ax[2, 0].plot(t, tau[:, 0], color=c)
        ax[2, 0].plot(t, tau[:, 1], color=c, ls="--")
        qe = np.hstack([np.asarray(el["q_e1"]), np.asarray(el["q_e2"])])
        ax[2, 1].plot(t, 1e3 * qe[:, 0], color=c)
        ax[2, 1].plot(t, 1e3 * qe[:, qe.shape[1] // 2], color=c, ls="--")
    ax[0, 0].set_ylabel("tip x [m]")
    ax[0, 1].set_ylabel("tip y [m]")
    ax[1, 0].set_ylabel("tip rate x [m/s]")
    ax[1, 1].set_ylabel("tip rate y [m/s]")
    ax[2, 0].set_ylabel("torque [N m] (- joint 1, -- joint 2)")
    ax[2, 1].set_ylabel("q_e [mm] (- link 1, -- link 2, mode 1)")
    for a in ax[2]:
        a.set_xlabel("time [s]")
    ax[0, 0].legend(fontsize=7)
    fig.suptitle("Two-link slew [0, 0] -> [-15, -30] deg: feedforward + Kp + SPR feedback (nonlinear model)")
    save(fig, png, pdf)
