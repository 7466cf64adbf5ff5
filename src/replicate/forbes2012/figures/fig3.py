"""Fig. 3 of Forbes 2012: Bode plot of the ideal g1* and the filtered g1 of the calibrated model."""
from __future__ import annotations

import numpy as np

from replicate.figures_common import pyplot, save, siso_response
from replicate.io.systems import read_systems
from replicate.io.tables import read_summary


def plot(results, png, pdf):
    plt = pyplot()
    S = read_systems(results / "model" / "systems.json")
    hp = read_summary(results / "hybrid_parameters" / "summary.json")["values"]
    w = np.logspace(-1, 3, 1500)
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(6, 5), sharex=True)
    for name, lab in (("g1star", "g1* (ideal, s)"), ("g1", "g1 (derivative filter f)")):
        g = siso_response(S[name], w)
        a1.semilogx(w, 20 * np.log10(np.abs(g)), label=lab)
        a2.semilogx(w, np.degrees(np.unwrap(np.angle(g))), label=lab)
    for a in (a1, a2):
        a.axvline(hp["omega_c"], color="k", ls=":", lw=0.8)
    a1.axhline(20 * np.log10(hp["gamma1_design"]), color="r", ls="--", lw=0.8, label="gamma1 = 0.85 (paper)")
    a1.axhline(20 * np.log10(hp["gamma1"]), color="g", ls="--", lw=0.8, label=f"gamma1 = {hp['gamma1']:.3f} (model)")
    a2.axhline(-90, color="grey", lw=0.6)
    a2.axhline(90, color="grey", lw=0.6)
    a1.set_ylabel("magnitude [dB re 1 m/(N s)]")
    a2.set_ylabel("phase [deg]")
    a2.set_xlabel("frequency [rad/s]")
    a1.legend(fontsize=7)
    a1.set_title(f"Fig. 3: omega_c = {hp['omega_c']:.2f} rad/s (calibrated model)")
    save(fig, png, pdf)
