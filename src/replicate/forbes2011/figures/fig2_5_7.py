"""Controller frequency responses (Figs. 2, 5, 7 of Forbes & Damaren 2011): gain, phase
and Re g(jw). Left: the Ritz controllers of Table 2, n = 1..5, at the printed parameters
(solid, Fig. 5) and re-optimized under the fitted weights (dashed); orders whose curves
overlap (:func:`replicate.figures_common.overlap_groups`) share one legend entry. Right: the
re-optimized third-order (Fig. 2), full-order (Fig. 7) and unconstrained H2 controllers.
Evaluated from the saved ``systems.json`` (numpy only, :func:`replicate.core.lti.freqresp`)."""
from __future__ import annotations

import json

import numpy as np

from replicate.core.lti import freqresp
from replicate.figures_common import VALLEY, overlap_groups, overlap_label, pyplot, save

__all__ = ["plot", "OTHERS"]

#: (result, label, colour) of the right-hand column
OTHERS = (("third_order", "third order (Fig. 2)", "C5"), ("full_order", "full order (Fig. 7)", "C6"),
          ("h2_optimal", "unconstrained H2", "C7"))


def _g(ctrl, w):
    """g(jw) of a saved SISO controller (a solve per frequency)."""
    Ac, Bc, Cc = (np.array(ctrl[k], dtype=float) for k in ("A", "B", "C"))  # a systems.json controller, D = 0
    return freqresp(Ac, Bc, Cc, None, w, method="solve")[:, 0, 0]


def _panels(g):
    """What the three rows draw: gain [dB], phase [deg], Re g [N s/m]."""
    return [20 * np.log10(np.abs(g)), np.degrees(np.angle(g)), g.real]


def _draw(axes, w, ys, ls, lw, color, label, gid=None):
    for ax, y in zip(axes, ys):
        ax.semilogx(w, y, ls, lw=lw, color=color, label=label, gid=gid)
        label = None


def plot(results, png, pdf):
    plt = pyplot()
    w = np.logspace(-2, 4, 400)
    fig, axes = plt.subplots(3, 2, figsize=(10, 8), sharex=True, sharey="row")
    left, right = axes[:, 0], axes[:, 1]
    p = results / "table2" / "systems.json"
    sets = []
    if p.is_file():
        doc = json.loads(p.read_text())
        # (designs, line style, line width, legend prefix, gid): the printed rows are fixed numbers;
        # the re-optimized ones searched optima, members of a flat valley (workflow/figure-precision.yaml)
        sets = [([_panels(_g(o["controller"], w)) for o in doc["designs"]], "-", 1.6, "printed Table 2", None),
                ([_panels(_g(o["controller"], w)) for o in doc["designs_optimized"]], "--", 1.2, "re-optimized",
                 VALLEY)]
    allc = [c for curves, *_ in sets for c in curves]
    ranges = [float(np.ptp(np.concatenate([c[k] for c in allc]))) for k in range(3)] if allc else None
    for curves, ls, lw, what, gid in sets:
        for grp in overlap_groups(curves, ranges=ranges):
            _draw(left, w, curves[grp[0]], ls, lw, f"C{grp[0]}",
                  f"{what}, " + overlap_label([k + 1 for k in grp], "n = "), gid)
    others = [(label, color, _panels(_g(json.loads(p.read_text())["controller"], w)))
              for res, label, color in OTHERS if (p := results / res / "systems.json").is_file()]
    for grp in overlap_groups([c for *_, c in others]):
        label, color, ys = others[grp[0]]
        _draw(right, w, ys, "--", 1.2, color, overlap_label([others[k][0] for k in grp]), VALLEY)
    left[0].set_title("Ritz controllers, Table 2 (Fig. 5): solid = printed parameters, dashed = re-optimized",
                      fontsize=8.5)
    right[0].set_title("re-optimized (dashed): Secs. 5.1, 5.3 and the H2 optimum", fontsize=8.5)
    for col in (left, right):
        col[0].set_ylabel("gain |g(jw)| [dB]")
        col[1].set_ylabel("phase of g(jw) [deg]")
        col[2].set_ylabel("Re g(jw) [N s/m]")
        col[2].set_yscale("symlog", linthresh=1e-2)
        col[2].axhline(0, color="k", lw=0.6)
        col[2].set_xlabel("frequency w [rad/s]")
        col[1].set_yticks(np.arange(-180, 181, 90))
        col[0].legend(fontsize=7, loc="lower left")
    fig.tight_layout()
    save(fig, png, pdf)
