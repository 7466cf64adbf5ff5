"""Discretization convergence: free-joint natural frequencies and J2 of the printed
Table 2 controllers against the number of elastic coordinates."""
from __future__ import annotations

import numpy as np

from replicate.figures_common import pyplot, save
from replicate.io.tables import read_summary

__all__ = ["plot"]


def plot(results, png, pdf):
    plt = pyplot()
    s = read_summary(results / "model" / "summary.json")["values"]["convergence"]
    ne = s["n_elastic"]
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9, 3.5))
    kmax = max(len(w) for w in s["natural_frequencies"])
    for k in range(min(kmax, 4)):
        xs = [n for n, w in zip(ne, s["natural_frequencies"]) if len(w) > k]
        ys = [w[k] for w in s["natural_frequencies"] if len(w) > k]
        a1.semilogy(xs, ys, "o-", label=f"mode {k + 1}")
    a1.set_xlabel("elastic coordinates")
    a1.set_ylabel("natural frequency [rad/s]")
    a1.axvline(2, color="k", ls=":", lw=0.8)
    a1.legend(fontsize=7)
    J = np.array(s["J2_at_published"])
    for k in range(J.shape[1]):
        a2.plot(ne, J[:, k], "o-", label=f"Table 2 n={k + 1}")
    if "J2_reoptimized_n1" in s:
        a2.plot(ne, s["J2_reoptimized_n1"], "k^--", label="n=1 re-optimized")
    a2.axvline(2, color="k", ls=":", lw=0.8)
    a2.set_xlabel("elastic coordinates (2 = the paper's order-6 plant)")
    a2.set_ylabel("J2 at printed parameters")
    a2.legend(fontsize=7)
    save(fig, png, pdf)
