"""Fig. 4 of Forbes 2012: Bode plot of the H2 controller g2* and the hybrid controller g2."""
from __future__ import annotations

import numpy as np

from replicate.figures_common import pyplot, save, siso_response
from replicate.io.systems import read_systems


def plot(results, png, pdf):
    plt = pyplot()
    S = read_systems(results / "margins" / "systems.json")
    w = np.logspace(-1, 3.5, 1500)
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(6, 5), sharex=True)
    for name, lab in (("h2_controller", "g2* (H2)"), ("hybrid_controller", "g2 (hybrid, GKYP SDP)")):
        g = siso_response(S[name], w)
        a1.semilogx(w, 20 * np.log10(np.abs(g)), label=lab)
        a2.semilogx(w, np.degrees(np.angle(g)), label=lab)
    a1.set_ylabel("magnitude [dB re 1 N s/m]")
    a2.set_ylabel("phase [deg]")
    a2.set_xlabel("frequency [rad/s]")
    a1.legend()
    a1.set_title("Fig. 4: H2 and hybrid controllers (u = -g2 y)")
    save(fig, png, pdf)
