"""Nonlinear slew theta_a -> theta_b of the two-link arm under the three SPR designs
(Forbes & Damaren 2011, Figs. 10, 12, 14), from the saved MCAP logs.

Rows 1-4: feedforward + Kp + SPR feedback, as printed (each design's ``tracking.mcap``): tip
position, tip rate, joint torques and elastic coordinates, then the tip error and the tip x rate
after the slew (the residual vibration of Secs. 6.1.1-6.3.1). Row 5: the same slew with
feedback only, no feedforward (``twolink_tracking/feedback_only.mcap``), where the designs
differ: tip error against the 2 % band of the tip travel, and the tip position."""
from __future__ import annotations

import numpy as np

from replicate.figures_common import pyplot, save
from replicate.io.mcaplog import read_log, topic_name
from replicate.io.tables import read_summary

__all__ = ["plot", "DESIGNS"]

#: (design result, label, colour, feedback-only channel of twolink_tracking)
DESIGNS = (("twolink_decoupled", "decoupled (Sec. 6.1)", "C4", "decoupled"),
           ("table4", "g(s) Z, n = 5 (Sec. 6.2)", "C0", "ritz_n5"),
           ("twolink_full_order", "full order (Sec. 6.3)", "C3", "full_order"))


def _tracking(ax, results):
    """Rows 1-4 (feedforward + feedback); returns the end of the slew t_b [s]."""
    tb = None
    for k, (res, lab, c, _) in enumerate(DESIGNS):
        log = read_log(results / res / "tracking.mcap", metadata=True)
        if tb is None:
            tb = float(log.metadata["solver"]["tb_minus_ta"])  # the slew's end, as the run logged it
        tip, tq, el = log.channels["/tip"], log.channels["/torques"], log.channels["/elastic"]
        t = tip["log_time"] * 1e-9
        rho, rd = np.asarray(tip["rho"]), np.asarray(tip["rho_d"])
        v = np.asarray(tip["rho_dot"])
        if k == 0:
            ax[0, 0].plot(t, rd[:, 0], "k:", label="desired rho_d")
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
        ax[3, 0].semilogy(t, np.maximum(np.asarray(tip["error_norm"]), 1e-7), color=c)
        late = t >= tb
        ax[3, 1].plot(t[late], 1e3 * v[late, 0], color=c)
    return tb


def plot(results, png, pdf):
    plt = pyplot()
    fig = plt.figure(figsize=(10, 13.5))
    gs = fig.add_gridspec(5, 2, height_ratios=(1, 1, 1, 1, 1.15), hspace=0.42, wspace=0.25, top=0.955)
    ax = np.empty((5, 2), dtype=object)
    ax[0, 0] = fig.add_subplot(gs[0, 0])
    for i, j in [(i, j) for i in range(4) for j in range(2)][1:]:  # rows 1-4 on the slew's time axis...
        ax[i, j] = fig.add_subplot(gs[i, j], sharex=None if (i, j) == (3, 1) else ax[0, 0])
    ax[4, 0] = fig.add_subplot(gs[4, 0])  # ... but the zoom after the slew and the 10 s feedback-only row
    ax[4, 1] = fig.add_subplot(gs[4, 1], sharex=ax[4, 0])
    tb = _tracking(ax, results)
    ax[0, 0].set_ylabel("tip x [m]")
    ax[0, 1].set_ylabel("tip y [m]")
    ax[1, 0].set_ylabel("tip rate x [m/s]")
    ax[1, 1].set_ylabel("tip rate y [m/s]")
    ax[2, 0].set_ylabel("joint torque [N m]\n(solid joint 1, dashed joint 2)")
    ax[2, 1].set_ylabel("elastic q_e [mm], mode 1\n(solid link 1, dashed link 2)")
    ax[3, 0].set_ylabel("tip error |rho - rho_d| [m]")
    ax[3, 1].set_ylabel("tip rate x after the slew [mm/s]")
    ax[3, 1].set_title(f"residual x motion, t >= t_b = {tb:g} s (Secs. 6.1.1, 6.3.1)", fontsize=8.5)
    for a in ax[3]:
        a.set_xlabel("time t [s]")
    ax[0, 0].legend(fontsize=7, loc="upper right")
    ax[0, 0].set_title("feedforward + Kp + SPR feedback, as printed (Figs. 10, 12, 14)", fontsize=8.5, loc="left")
    # row 5: feedback only
    p = results / "twolink_tracking" / "feedback_only.mcap"
    if p.is_file():
        ch = read_log(p, metadata=False).channels
        vals = read_summary(results / "twolink_tracking" / "summary.json")["values"]
        band = vals["feedback_only_band"]
        for k, (_, lab, c, tag) in enumerate(DESIGNS):
            d = ch[topic_name(tag)]
            t = d["log_time"] * 1e-9
            ts = vals[f"{tag}_feedback_only_settling_time"]
            ax[4, 0].plot(t, np.asarray(d["error_norm"]), color=c,
                          label=f"{lab.split(' (')[0]}: " + (f"not settled in {vals['feedback_only_horizon']:g} s"
                                                             if ts is None else f"settles at {ts:.2f} s"))
            rho, rd = np.asarray(d["rho"]), np.asarray(d["rho_d"])
            if k == 0:
                ax[4, 1].plot(t, rd[:, 0], "k:", label="desired rho_d")
                ax[4, 1].plot(t, rd[:, 1], "k:")
            ax[4, 1].plot(t, rho[:, 0], color=c)
            ax[4, 1].plot(t, rho[:, 1], color=c, ls="--")
        ax[4, 0].axhline(band, color="0.4", lw=0.8, ls="-.", label=f"2 % of the tip travel ({1e3 * band:.1f} mm)")
        top = max(float(np.max(ch[topic_name(tag)]["error_norm"])) for *_, tag in DESIGNS)
        ax[4, 0].set_ylim(0, 1.6 * top)  # room for the legend above the curves
        ax[4, 0].legend(fontsize=7, loc="upper right")
        ax[4, 1].legend(fontsize=7, loc="center right")
    ax[4, 0].set_title("feedback only (no feedforward), same slew, 10 s", fontsize=8.5, loc="left")
    ax[4, 0].set_ylabel("tip error |rho - rho_d| [m]")
    ax[4, 1].set_ylabel("tip position [m]\n(solid x, dashed y)")
    for a in ax[4]:
        a.set_xlabel("time t [s]")
    fig.suptitle("Two-link slew [0, 0] -> [-15, -30] deg on the nonlinear model", y=0.985)
    save(fig, png, pdf)
