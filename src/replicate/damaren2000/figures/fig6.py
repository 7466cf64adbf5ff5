"""Fig. 6 of Damaren 2000: tracking errors theta3 - rho_d and rho~_mu, and the estimate,
for mu* = 0.567, mu = 0.55."""
from __future__ import annotations

import numpy as np

from replicate.figures_common import pyplot, save
from replicate.io.mcaplog import read_log
from replicate.io.tables import read_summary


def plot(results, png, pdf):
    plt = pyplot()
    s = read_summary(results / "fig6" / "summary.json")["values"]
    log = read_log(results / "fig6" / "adaptive.mcap", metadata=False)
    e, est = log.channels["/errors"], log.channels["/estimates"]
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7, 4.5), sharex=True)
    t = e["log_time"] * 1e-9
    ax1.plot(t, np.degrees(e["tip_error"]), label=r"$\theta_3 - \rho_d$")
    ax1.plot(t, np.degrees(e["rho_mu_error"]), label=r"$\tilde\rho_\mu$")
    ax1.axhline(12, color="k", lw=0.8, ls=":", label="paper: within 12 deg")
    ax1.axhline(-12, color="k", lw=0.8, ls=":")
    ax1.set_ylabel("error [deg]")
    ax1.set_ylim(-20, 26)
    ax1.legend(loc="upper right", ncol=3, fontsize=7, title=f"friction b1 = b3 = {s['b1']:.1e} N m s/rad",
               title_fontsize=7)
    ax1.set_title(f"mu* = {s['mu_star']:.3f}, mu = {s['mu']:.2f}")
    ax2.plot(est["log_time"] * 1e-9, est["M_t_hat"] * 1e3)
    ax2.set_ylabel(r"$\hat a$ [g m$^2$]")
    ax2.set_xlabel("time [s]")
    save(fig, png, pdf)
