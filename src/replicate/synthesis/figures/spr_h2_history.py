"""Figure ``spr_h2_history``: J2 per iteration of the sequential-LMI synthesis, cold and
warm start, against the unconstrained H2 bound, the printed Ritz designs evaluated under
the primary weights and the forbes2011 NLP designs.

Reads only ``results/synthesis/forbes2011_spr_h2/summary.json``.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

__all__ = ["plot"]


def plot(results_dir: Path, png, pdf) -> None:
    from replicate.core.decide import J2_BAND
    from replicate.figures_common import VALLEY, pyplot, save
    from replicate.io.tables import read_summary

    v = read_summary(Path(results_dir) / "forbes2011_spr_h2" / "summary.json")["values"]
    plt = pyplot()
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(10.0, 4.0))
    hc, hw = np.asarray(v["J2_history"]), np.asarray(v["J2_history_warm"])
    lo = v["J2_lower_bound"]
    # the iterations of a path through a flat valley: their number is not determined, their
    # start and end are (workflow/figure-precision.yaml); the x range is fixed by the decade
    top = 10.0 ** np.ceil(np.log10(max(hc.size, hw.size, 1) + 1))
    # the excess over the bound, drawn down to core.decide.J2_BAND: a design within the band of the
    # bound is at it (the searches' resolution; below it the log scale would draw round-off, which
    # differs between BLAS kernels by orders of magnitude when the bound itself is SPR-feasible)
    floor = J2_BAND
    for a, f in ((ax, lambda h: h), (ax2, lambda h: np.maximum((np.asarray(h) - lo) / lo, floor))):
        a.set_gid(VALLEY)
        a.set_xlim(1, top)
        a.plot(np.arange(1, hc.size + 1), f(hc), "-", marker="o", ms=2.5, color="C0",
               label="sequential LMI, cold start")
        a.plot(np.arange(1, hw.size + 1), f(hw), "-", marker="s", ms=2.5, color="C1",
               label="sequential LMI, warm start (best NLP design)")
        for i, J in enumerate(sorted(v["J2_nlp_designs"].values())):
            a.axhline(f(J), color="C2", lw=0.8, ls="--", label="forbes2011 NLP designs" if i == 0 else None)
        for i, J in enumerate(sorted(v["J2_paper_designs"].values())):
            a.axhline(f(J), color="C3", lw=0.8, ls=":",
                      label="printed Ritz designs (these weights)" if i == 0 else None)
        a.set_xscale("log")
        a.set_xlabel("iteration + 1")
    ax.axhline(lo, color="k", lw=1.2, label="unconstrained H2 bound")
    ax.set_ylabel("J2")
    ax.set_ylim(lo - 0.005, max(hc[0], max(v["J2_paper_designs"].values())) + 0.005)
    ax.legend(fontsize=7, loc="upper right")
    ax2.set_yscale("log")
    ax2.axhline(floor, color="k", lw=1.2, label=f"within J2_BAND = {floor:g} of the bound (drawn at it)")
    ax2.set_ylim(bottom=0.5 * floor)
    ax2.legend(fontsize=7, loc="upper right")
    ax2.set_ylabel("(J2 - H2 bound) / H2 bound")
    fig.tight_layout()
    save(fig, png, pdf)
