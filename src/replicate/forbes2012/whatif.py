"""The passive-mu what-if reading of Forbes 2012 (issue 30, item 2), computed inside the ``margins``
result (keys ``whatif_*``: one cvxpy process instead of two keeps the DAG inside its budget).

On the printed inertias g1* is not positive real at the mu = 0.6 the paper uses (finding
g1star_not_pr, the mu cascade). This reading asks which of its consequences flip where the
premise holds: mu is set to ``MU_FRACTION`` (0.9) times the binding passive limit of the
calibrated model (:func:`replicate.forbes2012.model.mu_passive_limits`), the hub damping is
refitted so that g1 stops being positive real at omega_c = 8.25 rad/s again (Sec. V-B; the fit
of :func:`replicate.forbes2012.calibration.fit_hub_damping`), the H2 weights are held at their
fitted values (parameters.yaml h2), and the H2 and hybrid controllers are redesigned (the same
GKYP SDP, omega_c = 8.25 rad/s and gamma1 = 0.85 m/(N s) as printed). Its rows are predictions
under that documented reading (claims.yaml: the readings "mu = 0.9 x the binding passive limit"; published rows ``*_whatif``).
"""
from __future__ import annotations

import warnings
from dataclasses import replace

import numpy as np

from replicate.core import hybrid as hy
from replicate.core.lti import poles
from replicate.core.margins import MarginGridWarning, margins_dense
from replicate.forbes2012 import design as D
from replicate.forbes2012 import model
from replicate.forbes2012.calibration import fit_hub_damping
from replicate.forbes2012.hybrid_design import design_hybrid

__all__ = ["reading_values", "MU_FRACTION", "whatif_params"]

#: mu of the reading, as a fraction of the binding passive limit (strictly inside it, so every
#: modal residue of eq. (5) is positive, not zero)
MU_FRACTION = 0.9
GRID = np.logspace(-2, 4, 40001)  # as the margins result
PR_GRID = np.logspace(-2, 4, 20001)  # as the model result


def whatif_params(P):
    """``(P_w, mu_w, binding limit, its mode)``: the parameters of the reading (module docstring)."""
    lim, mode = model.binding_limit(model.mu_passive_limits(P.beam(), P.loop.n_modes))
    mu = MU_FRACTION * lim
    Pw = replace(P, loop=replace(P.loop, mu=mu))
    bh = fit_hub_damping(Pw, P.hybrid.omega_c, (0.02, 1.0), points=4001, xtol=1e-7)
    return replace(Pw, calibrated=replace(Pw.calibrated, hub_damping=bh)), mu, lim, mode


def _margins(p, c):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", MarginGridWarning)  # the margins of the grid, as in margins
        d = margins_dense(lambda w: model.freqresp(p, w) * model.freqresp(c, w), GRID)
    return d, bool(np.max(D.closed_loop_poles(p, c).real) < 0)


def reading_values(P) -> tuple:
    """``(values, units)`` of the what-if reading (module docstring), keys without the ``whatif_``
    prefix the margins result adds.

    Parameters
    ----------
    P : Params
        The Forbes 2012 parameters (:func:`replicate.forbes2012.params.load`).

    Returns
    -------
    tuple of dict
        mu of the reading [-], the refitted hub damping [N m s/rad], the model's omega_c
        [rad/s] and gamma1 [m/(N s)], the PR premise of g1*, and the margins [dB, deg] and
        crossovers [rad/s] of the hybrid loops on g1* and g1 and the stability of the four loops.
    """
    Pw, mu, lim, mode = whatif_params(P)
    pl = D.plants(Pw)
    prem = model.pr_premise(pl.g1star, PR_GRID)
    wc = hy.passivity_loss_frequency(pl.g1.A, pl.g1.B, pl.g1.C, pl.g1.D, PR_GRID)
    hp = hy.hybrid_parameters(pl.g1.A, pl.g1.B, pl.g1.C, pl.g1.D, P.hybrid.omega_c, PR_GRID)
    syn = design_hybrid(Pw, pl)
    g2s, g2 = syn.g2star, syn.g2
    cert = D.certify(g2, P.hybrid.omega_c, P.hybrid.gamma1)
    values = {"mu": mu, "mu_passive_limit_binding": lim, "mu_passive_limit_binding_mode": mode,
              "mu_fraction": MU_FRACTION, "hub_damping": Pw.calibrated.hub_damping,
              "omega_c": wc, "gamma1": hp.gamma,
              "g1star_is_pr": bool(prem["min_re"] >= 0 and prem["stable"]), "g1star_min_re": prem["min_re"],
              "hybrid_is_spr": cert["spr"], "hybrid_gamma1_gamma2": cert["gamma1_gamma2"],
              "hybrid_J_relative": syn.design.J / D.objective(np.zeros(g2s.n_states), g2s.C, syn.L)}
    for name, (p, c) in {"h2_g1star": (pl.g1star, g2s), "h2_g1": (pl.g1, g2s),
                         "hybrid_g1star": (pl.g1star, g2), "hybrid_g1": (pl.g1, g2)}.items():
        d, stable = _margins(p, c)
        values[f"{name}_stable"] = stable
        if name.startswith("hybrid"):
            values[f"{name}_gm_db"] = None if d["gm_db"] is None else abs(d["gm_db"])
            values[f"{name}_gm_freq"] = d["gm_freq"]
            values[f"{name}_pm_deg"] = d["pm_deg"]
            values[f"{name}_pm_freq"] = d["pm_freq"]
    p = poles(pl.g1star)
    values["g1star_loop_frequencies"] = np.sort(np.abs(p[p.imag > 0])).tolist()
    units = {"mu": "- (MU_FRACTION x the binding passive limit of the calibrated model)",
             "mu_passive_limit_binding": "- (calibrated model, as the model result)",
             "mu_passive_limit_binding_mode": "- (1-based flexible mode)", "mu_fraction": "-",
             "hub_damping": "N m s/rad (refitted: omega_c of g1 = 8.25 rad/s at this mu)",
             "omega_c": "rad/s (where g1 stops being positive real)",
             "gamma1": "m/(N s) (sup |g1| beyond the printed omega_c)",
             "g1star_is_pr": "bool", "g1star_min_re": "m/(N s)", "hybrid_is_spr": "bool",
             "hybrid_gamma1_gamma2": "- (printed gamma1 x the design's gamma2)", "hybrid_J_relative": "-",
             "g1star_loop_frequencies": "rad/s (|poles| of g1*, Kp loop closed)"}
    for k in values:
        units.setdefault(k, "dB (|GM|; null: infinite)" if k.endswith("gm_db") else "deg (null: no gain crossover)"
                         if k.endswith("pm_deg") else "rad/s" if k.endswith("freq") else "bool")
    units["reading"] = "the reading, in words"
    values["reading"] = (f"mu = {MU_FRACTION} x binding passive limit, hub damping refitted to omega_c = "
                         f"{P.hybrid.omega_c} rad/s, H2 weights held, controllers redesigned")
    return values, units
