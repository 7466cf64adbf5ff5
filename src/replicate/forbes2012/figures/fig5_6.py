"""Figs. 5-6 of Forbes 2012: Bode and Nyquist plots of the open loops g1* g2*, g1* g2 (Fig. 5) and
g1 g2 (Fig. 6). The loop g1 g2* is not drawn: its closed loop is unstable, and the paper calls
plotting its open loop meaningless, "as is stating gain and phase margins" (Sec. V-C); the text
panel states its stability only."""
from __future__ import annotations

import numpy as np

from replicate.figures_common import pyplot, save, siso_response
from replicate.io.systems import read_systems
from replicate.io.tables import read_summary


def plot(results, png, pdf):
    plt = pyplot()
    S = read_systems(results / "margins" / "systems.json")
    v = read_summary(results / "margins" / "summary.json")["values"]
    w = np.logspace(-1, 3.5, 2500)
    fig, axs = plt.subplots(2, 2, figsize=(10, 6))
    loops = (("g1star", "h2_controller", "g1* g2* (Fig. 5)"), ("g1star", "hybrid_controller", "g1* g2 (Fig. 5)"),
             ("g1", "hybrid_controller", "g1 g2 (Fig. 6)"))
    for p, c, lab in loops:
        L = siso_response(S[p], w) * siso_response(S[c], w)
        axs[0, 0].semilogx(w, 20 * np.log10(np.abs(L)), "-", label=lab)
        axs[1, 0].semilogx(w, np.degrees(np.unwrap(np.angle(L))), "-", label=lab)
        axs[0, 1].plot(L.real, L.imag, "-", label=lab)
    axs[0, 0].axhline(0, color="k", lw=0.6)
    axs[1, 0].axhline(-180, color="k", lw=0.6)
    axs[0, 0].set_ylabel("|L| [dB]")
    axs[1, 0].set_ylabel("arg L [deg]")
    axs[1, 0].set_xlabel("frequency [rad/s]")
    axs[0, 1].plot([-1], [0], "k+", ms=10)
    axs[0, 1].set_xlim(-3, 2)
    axs[0, 1].set_ylim(-3, 3)
    axs[0, 1].set_title("Nyquist (zoom on -1)")
    axs[0, 0].legend(fontsize=7)

    def f(x, fmt):
        return "inf" if x is None else format(x, fmt)

    txt = [f"H2 on g1*: GM {f(v['h2_g1star_gm_db'], '.1f')} dB ({v['h2_g1star_gm_direction']}) at "
           f"{f(v['h2_g1star_gm_freq'], '.1f')} rad/s, PM {f(v['h2_g1star_pm_deg'], '.1f')} deg at "
           f"{f(v['h2_g1star_pm_freq'], '.0f')} rad/s  [paper 5.1 dB @ 25.0, 49.6 deg @ 131]",
           f"H2 on g1: closed loop stable = {v['h2_g1_stable']}  [paper: unstable; open loop not drawn, "
           f"'meaningless' (Sec. V-C)]",
           f"hybrid on g1*: GM {f(v['hybrid_g1star_gm_db'], '.1f')} dB, PM {f(v['hybrid_g1star_pm_deg'], '.1f')} deg "
           f"[paper inf, 86.9 deg @ 8.16]",
           f"hybrid on g1: GM {f(v['hybrid_g1_gm_db'], '.1f')} dB at {f(v['hybrid_g1_gm_freq'], '.1f')} rad/s, PM "
           f"{f(v['hybrid_g1_pm_deg'], '.1f')} deg  [paper 14.3 dB @ 66.0, 64.3 deg @ 8.1]",
           f"hybrid controller SPR: {v['hybrid_is_spr']}"]
    axs[1, 1].axis("off")
    axs[1, 1].text(0.0, 1.0, "\n".join(txt), va="top", fontsize=7, family="monospace", wrap=True)
    save(fig, png, pdf)
