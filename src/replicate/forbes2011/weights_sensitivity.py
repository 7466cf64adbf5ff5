"""Result ``weights_sensitivity``: how the paper's qualitative claims depend on the unstated
weights. For each weight family of ``calibration`` with finite gains (values 'families'):
the unconstrained H2 controller (J2, SPR certificate, robustness map) and the Table 2
n = 5 SPR design re-optimized under that family (J2, certificate, robustness map). Sec. 4 of Forbes & Damaren 2011 states that their
weights give an H2 controller "that is not SPR, and hence not robust to mass and
stiffness perturbations"; whether that holds is a property of the weights."""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from replicate.core.result import Result
from replicate.forbes2011 import analysis, controllers, design
from replicate.forbes2011.model import Model
from replicate.forbes2011.params import load

__all__ = ["compute", "slug"]


def slug(family: str) -> str:
    """Key suffix of a weight family: what it adds to torque + rate noise
    ("torque + rate noise + tip force" -> "tip_force")."""
    tail = family.replace("torque + rate noise", "").strip(" +")
    return (tail or "torque_rate_noise").replace(" + ", "_").replace(" ", "_")


def compute(options, data_dir, needs) -> Result:
    from scipy.optimize import minimize_scalar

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
        res = minimize_scalar(lambda lk: design.lqg_J2(M, np.exp(lk))[0], bounds=(np.log(1e-2), np.log(1e3)),
                              method="bounded", options={"xatol": 1e-8})
        Kp = float(np.exp(res.x))
        Jh, (Ac, Bc, Cc) = design.lqg_J2(M, Kp)
        cert = analysis.certify(Ac, Bc, Cc)
        fm, fe, Jm, sa = analysis.robustness_map(Pw, Kp, Ac, Bc, Cc)
        x5 = np.asarray(s["designs"]["ritz_x"][-1], dtype=float)  # Table 2 n = 5 re-optimized (calibration)
        d = design.Design("ritz", x5, s["designs"]["ritz_J2"][-1], True, "")
        c = controllers.ritz(d.x[-2], d.x[:-2])
        cert5 = analysis.certify(c.Ac, c.Bc, c.Cc)
        _, _, Jm5, sa5 = analysis.robustness_map(Pw, d.x[-1], c.Ac, c.Bc, c.Cc)
        out.append({"family": s["family"], "weights": s["weights"],
                    "max_abs_J2_residual": s["max_abs_J2_residual"], "trend_preserved": s["trend_preserved"],
                    "h2_J2": float(Jh), "h2_Kp": Kp, "h2_is_spr": cert["spr_certified"], "h2_min_re_g": cert["min_re_g"],
                    "h2_kyp_status": cert["kyp_status"], "h2_unstable_cells": int(np.sum(sa >= 0)),
                    "ritz5_J2": float(d.J2), "ritz5_spr_certified": cert5["spr_certified"],
                    "ritz5_unstable_cells": int(np.sum(sa5 >= 0)),
                    "h2_map": {"tip_mass_factor": fm.tolist(), "EI_factor": fe.tolist(), "J2": Jm.tolist(),
                               "spectral_abscissa": sa.tolist()}})
    chosen = next(o for o in out if o["family"] == needs["calibration"]["primary"])
    values = {"sets": out, "cells": int(len(out[0]["h2_map"]["J2"]) * len(out[0]["h2_map"]["J2"][0])),
              "h2_not_spr_under_some_fitted_weights": bool(any(not o["h2_is_spr"] for o in out)),
              "h2_is_spr_under_chosen_weights": bool(chosen["h2_is_spr"]),
              "spr_designs_always_stable": bool(all(o["ritz5_unstable_cells"] == 0 for o in out))}
    # flat per-set keys the published rows and the claims read (check.py indexes lists, not mappings)
    for o in out:
        tag = slug(o["family"])
        values.update({f"h2_is_spr_{tag}": bool(o["h2_is_spr"]),
                       f"h2_robust_{tag}": bool(o["h2_unstable_cells"] == 0),
                       f"h2_unstable_cells_{tag}": o["h2_unstable_cells"],
                       f"ritz5_robust_{tag}": bool(o["ritz5_unstable_cells"] == 0),
                       f"trend_preserved_{tag}": bool(o["trend_preserved"]),
                       f"max_abs_J2_residual_{tag}": o["max_abs_J2_residual"]})
    units = {"sets": "h2_map J2 null where unstable"}
    units.update({k: "cells of the tip-mass/EI map (of 'cells')" for k in values if k.startswith("h2_unstable_cells_")})
    units.update({k: "relative, at the printed Table 2 controllers" for k in values if k.startswith("max_abs_J2_res")})
    return Result(values, units)
