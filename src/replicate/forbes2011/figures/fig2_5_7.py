"""Controller frequency responses (Figs. 2, 5, 7 of Forbes & Damaren 2011): gain, phase
and Re g(jw) of the re-optimized Ritz n = 1..5, third-order, full-order and H2
controllers, evaluated from the saved ``systems.json`` (numpy only, :func:`replicate.core.lti.freqresp`)."""
from __future__ import annotations

import json

import numpy as np

from replicate.core.lti import freqresp
from replicate.figures_common import VALLEY, pyplot, save

__all__ = ["plot"]


def _g(ctrl, w):
    """g(jw) of a saved SISO controller (a solve per frequency)."""
    Ac, Bc, Cc = (np.array(ctrl[k], dtype=float) for k in ("A", "B", "C"))  # a systems.json controller, D = 0
    return freqresp(Ac, Bc, Cc, None, w, method="solve")[:, 0, 0]


def plot(results, png, pdf):
    plt = pyplot()
    w = np.logspace(-2, 4, 400)
    fig, (a1, a2, a3) = plt.subplots(3, 1, figsize=(7, 7.5), sharex=True)
    curves = []
    p = results / "table2" / "systems.json"
    if p.is_file():
        for k, obj in enumerate(json.loads(p.read_text())["designs_optimized"]):
            curves.append((f"Ritz n={k + 1}", obj["controller"], "-", 0.6 + 0.1 * k))
    for name, label in (("third_order", "third order"), ("full_order", "full order"), ("h2_optimal", "unconstrained H2")):
        p = results / name / "systems.json"
        if p.is_file():
            curves.append((label, json.loads(p.read_text())["controller"], "--", 1.2))
    for k, (label, ctrl, ls, lw) in enumerate(curves):
        g = _g(ctrl, w)
        # every curve is a searched optimum: one member of a flat valley (workflow/figure-precision.yaml)
        a1.semilogx(w, 20 * np.log10(np.abs(g)), ls, lw=lw, label=label, color=f"C{k}", gid=VALLEY)
        a2.semilogx(w, np.degrees(np.angle(g)), ls, lw=lw, color=f"C{k}", gid=VALLEY)
        a3.semilogx(w, g.real, ls, lw=lw, color=f"C{k}", gid=VALLEY)
    a1.set_ylabel("|g(jw)| [dB]")
    a2.set_ylabel("phase [deg]")
    a3.set_ylabel("Re g(jw)")
    a3.set_yscale("symlog", linthresh=1e-2)
    a3.axhline(0, color="k", lw=0.6)
    a3.set_xlabel("frequency [rad/s]")
    a1.legend(fontsize=7, ncol=2)
    save(fig, png, pdf)
