"""Figure ``spr_h2_history``: J2 per iteration of the sequential-LMI synthesis, cold and
warm start, against the unconstrained H2 bound, the printed Ritz designs evaluated under
the primary weights and the forbes2011 NLP designs.

Reads only ``results/synthesis/forbes2011_spr_h2/summary.json``.
"""
from __future__ import annotations

from pathlib import Path

__all__ = ["plot"]


def plot(results_dir: Path, png, pdf) -> None:
    from replicate.figures_common import pyplot, save
    from replicate.io.tables import read_summary

    v = read_summary(Path(results_dir) / "forbes2011_spr_h2" / "summary.json")["values"]
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    hc, hw = v["J2_history"], v["J2_history_warm"]
    ax.plot(range(len(hc)), hc, "o-", color="C0", label="sequential LMI, cold start")
    ax.plot(range(len(hw)), hw, "s-", color="C1", label="sequential LMI, warm start (best NLP)")
    ax.axhline(v["J2_lower_bound"], color="k", lw=1.2, label="unconstrained H2 bound")
    for i, (name, J) in enumerate(sorted(v["J2_nlp_designs"].items())):
        ax.axhline(J, color="C2", lw=0.8, ls="--", label="forbes2011 NLP designs" if i == 0 else None)
    for i, (name, J) in enumerate(sorted(v["J2_paper_designs"].items())):
        ax.axhline(J, color="C3", lw=0.8, ls=":", label="printed Ritz designs (these weights)" if i == 0 else None)
    ax.set_xlabel("iteration")
    ax.set_ylabel("J2")
    lo = v["J2_lower_bound"]
    ax.set_ylim(lo - 0.005, max(hc[0], max(v["J2_paper_designs"].values())) + 0.005)
    ax.legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    save(fig, png, pdf)
