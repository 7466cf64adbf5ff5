"""Result ``weights_sensitivity``: how the paper's qualitative claims depend on the unstated
weights. For each weight family of ``calibration`` with finite gains (values 'families'):
the unconstrained H2 controller (J2, SPR certificate, robustness map) and the Table 2
n = 5 SPR design re-optimized under that family (J2, certificate, robustness map). Sec. 4 of Forbes & Damaren 2011 states that their
weights give an H2 controller "that is not SPR, and hence not robust to mass and
stiffness perturbations"; whether that holds is a property of the weights."""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from replicate.runtime.result import Result, Values
from replicate.forbes2011.evaluation import ROBUSTNESS_MAP_UNIT
from replicate.forbes2011 import controllers
from replicate.forbes2011 import evaluation, optimize as design
from replicate.forbes2011.model import Model
from replicate.forbes2011.params import load

__all__ = ["compute", "slug"]


def slug(family: str) -> str:
    """Key suffix of a weight family: what it adds to torque + rate noise
    ("torque + rate noise + tip force" -> "tip_force")."""
    tail = family.replace("torque + rate noise", "").strip(" +")
    return (tail or "torque_rate_noise").replace(" + ", "_").replace(" ", "_")


def compute(options, data_dir, needs) -> Result:
    """The paper's qualitative claims under each fitted weight family with finite gains
    (module docstring).

    Parameters
    ----------
    options : dict
        Unused (the result has no options).
    data_dir : Path
        ``data/forbes2011/``: ``parameters.yaml`` (link, discretization, weight families,
        Table 2, optimizer settings).
    needs : dict
        ``{"calibration": values}``: the fitted weight families and every family's designs
        (``families``, ``primary``).

    Returns
    -------
    Result
        Per family (``sets``): the H2 controller (J2, Kp, SPR certificate, robustness map)
        and the Table 2 n = 5 design (J2, certificate, unstable cells); flat per-family flags.
    """

    P = load(data_dir)
    # families with finite gains ("torque + rate noise" has no Kp penalty: every design runs
    # towards the Kp bound, calibration 'families')
    sets = [dict(f, family=name, max_abs_J2_residual=f["max_rel_err"])
            for name, f in needs["calibration"]["families"].items() if f["finite_gains"]]
    out = []
    for s in sets:
        W = replace(P.weights, **s["weights"])
        Pw = replace(P, weights=W)
        M = Model(P.link, P.disc, P.mu, W)
        Jh, Kp, (Ac, Bc, Cc), _ = design.lqg_optimum(M)
        cert = evaluation.certify(Ac, Bc, Cc)
        fm, fe, Jm, sa = evaluation.robustness_map(Pw, Kp, Ac, Bc, Cc)
        x5 = np.asarray(s["designs"]["ritz_x"][-1], dtype=float)  # Table 2 n = 5 re-optimized (calibration)
        d = design.OptResult(x=x5, J2=s["designs"]["ritz_J2"][-1], n_iter=0, n_eval=0, success=True, message="")
        c = controllers.ritz(d.x[-2], d.x[:-2])
        cert5 = evaluation.certify(c.Ac, c.Bc, c.Cc)
        _, _, Jm5, sa5 = evaluation.robustness_map(Pw, d.x[-1], c.Ac, c.Bc, c.Cc)
        out.append({"family": s["family"], "weights": s["weights"],
                    "max_abs_J2_residual": s["max_abs_J2_residual"], "trend_preserved": s["trend_preserved"],
                    "h2_J2": float(Jh), "h2_Kp": Kp, "h2_is_spr": cert["spr_certified"], "h2_min_re_g": cert["min_re_g"],
                    "h2_kyp_status": cert["kyp_status"], "h2_unstable_cells": int(np.sum(sa >= 0)),
                    "ritz5_J2": float(d.J2), "ritz5_spr_certified": cert5["spr_certified"],
                    "ritz5_unstable_cells": int(np.sum(sa5 >= 0)),
                    "h2_map": {"tip_mass_factor": fm.tolist(), "EI_factor": fe.tolist(), "J2": Jm.tolist(),
                               "spectral_abscissa": sa.tolist()}})
    chosen = next(o for o in out if o["family"] == needs["calibration"]["primary"])
    v = Values()
    v.add("sets", out, "per weight family with finite gains: {family, weights, max_abs_J2_residual [-], "
                       "trend_preserved, h2_J2 [-], h2_Kp [N/m], h2_is_spr, h2_min_re_g [N s/m], h2_kyp_status, "
                       "h2_unstable_cells, ritz5_J2 [-], ritz5_spr_certified, ritz5_unstable_cells, h2_map "
                       + ROBUSTNESS_MAP_UNIT + "}")
    v.add("cells", int(len(out[0]["h2_map"]["J2"]) * len(out[0]["h2_map"]["J2"][0])),
          "cells of the tip-mass/EI robustness map")
    v.add("h2_not_spr_under_some_fitted_weights", bool(any(not o["h2_is_spr"] for o in out)),
          "bool (the H2 controller is not SPR under at least one family)")
    v.add("h2_is_spr_under_chosen_weights", bool(chosen["h2_is_spr"]), "bool (the H2 controller is SPR, primary)")
    v.add("spr_designs_always_stable", bool(all(o["ritz5_unstable_cells"] == 0 for o in out)),
          "bool (the Ritz n = 5 design stable in every cell under every family)")
    # flat per-set keys the published rows and the claims read (check.py indexes lists, not mappings)
    for o in out:
        tag = slug(o["family"])
        v.add(f"h2_is_spr_{tag}", bool(o["h2_is_spr"]), "bool (the H2 controller is SPR)")
        v.add(f"h2_robust_{tag}", bool(o["h2_unstable_cells"] == 0), "bool (the H2 controller stable in every cell)")
        v.add(f"h2_unstable_cells_{tag}", o["h2_unstable_cells"], "cells of the tip-mass/EI map (of 'cells')")
        v.add(f"ritz5_robust_{tag}", bool(o["ritz5_unstable_cells"] == 0),
              "bool (the Ritz n = 5 design stable in every cell)")
        v.add(f"trend_preserved_{tag}", bool(o["trend_preserved"]),
              "bool (J2 at the printed controllers strictly decreasing in n)")
        v.add(f"max_abs_J2_residual_{tag}", o["max_abs_J2_residual"], "relative, at the printed Table 2 controllers")
    return Result(v)
