"""Weights x basis, side by side (Forbes & Damaren 2011; issue 29, item 1).

The unstated weights of eq. (4) are fitted to the printed Table 2 J2 in an assumed-mode
basis the paper does not state either (Sec. 3.2 says only that the plant has order six).
This module evaluates every pair (basis, weight family) by the hard points of
``data/forbes2011/parameters.yaml`` ``families.criterion`` (committed on its own in
afc3d7d, before this module) and picks the primary pair.

Bases (``replicate.forbes2011.params.BASES``; :func:`replicate.forbes2011.model.mode_shapes`):

- ``clamped_tip_mass``: eigenfunctions of the beam clamped at the hub and carrying the tip
  mass, ``1 + cos(bL) cosh(bL) + alpha bL (cos(bL) sinh(bL) - sin(bL) cosh(bL)) = 0``,
  ``alpha = m_tip / (rho L)``;
- ``clamped_free``: the clamped-free eigenfunctions (alpha = 0), the tip mass only in M.

Both are scaled by ``choices.normalization`` (``tip_unit``: phi_i(L) = 1, each elastic
coordinate a tip deflection [m]); J2 does not depend on the scaling (the weights act on
physical signals only; tested).

The hard points (the criterion's numbering):

0. ``paper_channels``: only the paper's channels (torque, rate_noise, position_noise);
1. ``printed_J2_decreasing``: the J2 of the printed controllers at the printed parameters
   falls at every step n -> n + 1 by more than ``core.decide.J2_BAND`` (``improves``);
2. ``printed_above_h2_bound``: the H2 bound (the unconstrained optimum's J2) is at most every
   printed J2 plus its printed rounding, :data:`PRINTED_ROUNDING`;
3. ``weights_interior``: tip position and tip rate weighted (c_p, c_v > 0) and no fitted log
   weight within :data:`BOUND_TOL` of a bound of the fit;
4. ``finite_gains``: the H2 optimum's Kp and every optimized gain of the pair's designs below
   ``families.FINITE`` (None where the pair's designs were not run: the option
   ``redesign_bases`` of the result ``calibration``).
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from replicate.core.decide import improves

__all__ = ["PRINTED_ROUNDING", "BOUND_TOL", "HARD_POINTS", "for_basis", "cheap_part", "entry", "hard_points",
           "choose", "admissible_pairs", "given_up"]

#: half a unit in the last printed digit of the Table 2 J2 (four decimals)
PRINTED_ROUNDING = 0.5e-4
#: a fitted log weight closer than this to a bound of the fit [-7, 3] is "at the bound"
BOUND_TOL = 1e-3
HARD_POINTS = ("paper_channels", "printed_J2_decreasing", "printed_above_h2_bound", "weights_interior",
               "finite_gains")


def for_basis(P, basis: str):
    """``P`` with the assumed-mode basis ``basis`` (every other choice unchanged)."""
    return replace(P, disc=replace(P.disc, basis=basis))


def h2_bound(P, W):
    """The unconstrained H2 optimum under weights ``W``: LQG with Kp searched on [1e-2, 1e3]
    N/m, as :func:`replicate.forbes2011.families.main_part` does; ``(J2, Kp, is_spr, min Re g)``."""
    from replicate.forbes2011 import evaluation, optimize as design
    from replicate.forbes2011.model import Model

    Jh, Kh, (Ah, Bh, Ch), _ = design.lqg_optimum(Model(P.link, P.disc, P.mu, W))
    cert = evaluation.certify(Ah, Bh, Ch)
    return float(Jh), Kh, bool(cert["spr_certified"]), float(cert["min_re_g"])


def cheap_part(P, W) -> dict:
    """What a pair costs without its designs: the H2 bound under the pair's weights ``W``."""
    Jh, Kh, spr, mre = h2_bound(P, W)
    return {"h2_J2": Jh, "h2_Kp": Kh, "h2_is_spr": spr, "h2_min_re_g": mre}


def entry(family, W, fit, H, J_pub, bound: dict, designs: dict | None, by_design: dict | None = None) -> dict:
    """One pair's row of ``families_by_basis``: its weights ``W`` (the fit's, or in the model's
    basis the parameters.yaml values, equal to the fit within 1e-3), J2 at the printed
    controllers under them, the H2 bound, the hard points, and (``designs``) the claim-deciding
    flags ``by_design``. The bound of point (3) is read on the fit itself (``fit``)."""
    from replicate.forbes2011.results.calibration import BOUNDS, NAMES, OFF, _weights_dict, fixed_of, weight_vector

    lp, res, _ = fit
    J = np.sqrt(H @ weight_vector(W))
    rel = J / J_pub - 1.0
    free = [i for i in range(len(NAMES)) if i not in fixed_of(family.channels)]
    at_bound = [NAMES[i] for i in free if lp[i] - BOUNDS[0] < BOUND_TOL or BOUNDS[1] - lp[i] < BOUND_TOL]
    out = {"channels": list(family.channels), "weights_fitted": _weights_dict(lp),
           "log_weights_fitted": [None if x <= OFF else float(x) for x in lp],
           "weights_at_bound": at_bound, "fit_cost": float(0.5 * np.sum(res ** 2)),
           "J2_at_published": J.tolist(), "relative_residual": rel.tolist(),
           "max_rel_err": float(np.max(np.abs(rel))),
           "printed_J2_steps_decrease": [bool(improves(b, a)) for a, b in zip(J, J[1:])],
           "h2_bound": bound["h2_J2"], "h2_Kp": bound["h2_Kp"], "h2_optimum_spr": bound["h2_is_spr"],
           "h2_min_re_g": bound["h2_min_re_g"],
           "printed_n5_above_h2_bound": bool(J_pub[-1] + PRINTED_ROUNDING >= bound["h2_J2"]),
           "printed_minus_h2_bound": (J_pub - bound["h2_J2"]).tolist(),
           "redesigned": designs is not None}
    if designs is not None:
        from replicate.forbes2011.results.calibration import max_gain

        out["max_gain"] = max_gain(designs)
        out["finite_gains"] = bool(designs["finite_gains"])
        out["spr_active"] = bool(designs["spr_active"])
        out["J2"] = {"table2": designs["ritz_J2"], "third_order": designs["third_order_J2"],
                     "full_order": designs["full_order_J2"], "full_order_eq7": designs["full_order_eq7_J2"],
                     "h2_optimal": designs["h2_J2"]}
        if by_design:
            out.update(by_design)
    else:
        from replicate.forbes2011.families import FINITE

        # point (4) on the H2 optimum alone cannot make it true; it can make it false
        out["max_gain"] = None
        out["finite_gains"] = None if bound["h2_Kp"] < 0.99 * FINITE else False
    out["hard_points"] = hard_points(out, J_pub)
    return out


def hard_points(e: dict, J_pub) -> dict:
    """The criterion's five hard points of one pair (None: not evaluated, see the module)."""
    from replicate.forbes2011.params import PAPER_CHANNELS

    return {"paper_channels": bool(all(c in PAPER_CHANNELS for c in e["channels"])),
            "printed_J2_decreasing": bool(all(e["printed_J2_steps_decrease"])),
            "printed_above_h2_bound": bool(np.all(np.asarray(J_pub) + PRINTED_ROUNDING >= e["h2_bound"])),
            "weights_interior": not e["weights_at_bound"],
            "finite_gains": e["finite_gains"]}


def given_up(e: dict, unknown_as: bool) -> int:
    return sum(1 for v in e["hard_points"].values() if not (unknown_as if v is None else v))


def choose(table: dict) -> dict:
    """The criterion's choice over ``{basis: {family: entry}}``: the admissible pair with the
    smallest ``max_rel_err``; if none, the pair giving up the fewest hard points (ties by the
    same error); ties of both by basis then family order of the table. A point not evaluated
    (None) is read both ways: ``determined`` says whether the choice is the same."""
    pairs = [(b, f) for b, fams in table.items() for f in fams]

    def pick(unknown_as):
        return min(pairs, key=lambda bf: (given_up(table[bf[0]][bf[1]], unknown_as),
                                          table[bf[0]][bf[1]]["max_rel_err"], pairs.index(bf)))

    hi, lo = pick(True), pick(False)
    b, f = lo
    return {"basis": b, "family": f, "determined": bool(hi == lo),
            "admissible": given_up(table[b][f], False) == 0,
            "given_up": [k for k, v in table[b][f]["hard_points"].items() if not v],
            "if_unevaluated_met": {"basis": hi[0], "family": hi[1]}}


def admissible_pairs(table: dict) -> list:
    """``[[basis, family], ...]`` over which the claims are tabulated: every admissible pair,
    or, if none, the pairs tied for the fewest hard points given up (unevaluated = not met)."""
    pairs = [(b, f) for b, fams in table.items() for f in fams]
    fewest = min(given_up(table[b][f], False) for b, f in pairs)
    return [[b, f] for b, f in pairs if given_up(table[b][f], False) == fewest]
