"""Max singular value and minimum Hermitian part of the MIMO SPR controllers
(Forbes & Damaren 2011, Figs. 9, 11, 13), from the saved summaries."""
from __future__ import annotations

import numpy as np

from replicate.figures_common import VALLEY, pyplot, save
from replicate.io.tables import read_summary

__all__ = ["plot"]


def plot(results, png, pdf):
    plt = pyplot()
    t4 = read_summary(results / "table4" / "summary.json")["values"]
    dec = read_summary(results / "twolink_decoupled" / "summary.json")["values"]
    full = read_summary(results / "twolink_full_order" / "summary.json")["values"]
    curves = [("decoupled (6.1)", dec["frequency"], "C4", 1.6)]
    for k in sorted(t4["frequency"], key=int):
        curves.append((f"g(s) Z, n = {k} (6.2)", t4["frequency"][k], plt.cm.viridis(int(k) / 6), 1.0))
    curves.append(("full order (6.3)", full["frequency"], "C3", 1.6))
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(6.4, 5.6), sharex=True)
    for lab, f, c, lw in curves:
        w = np.asarray(f["omega"])
        # searched optima: one member of a flat valley each (workflow/figure-precision.yaml)
        a1.loglog(w, f["sigma_max"], color=c, lw=lw, label=lab, gid=VALLEY)
        a2.semilogx(w, f["min_hermitian"], color=c, lw=lw, gid=VALLEY)
    a1.set_ylabel("max singular value of G(jw) [N s/m]")
    a1.legend(fontsize=7, ncol=2)
    a2.set_yscale("symlog", linthresh=1e-6)
    a2.axhline(0, color="k", lw=0.6)
    a2.set_ylabel("min eig (G + G^H)/2 [N s/m]")
    a2.set_xlabel("frequency [rad/s]")
    a1.set_title("MIMO SPR controllers: gain and Hermitian part (> 0: SPR)")
    save(fig, png, pdf)
