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
   ``families.FINITE`` (None where the pair's designs were not run: the option ``redesign`` of
   the result ``calibration``).

This module judges a pair's summary (built by ``results.calibration.pair_entry``, its H2 bound
by ``families.h2_bound``) and imports neither: it is the criterion alone.
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np

__all__ = ["PRINTED_ROUNDING", "BOUND_TOL", "ERR_BAND", "HARD_POINTS", "for_basis", "hard_points", "choose", "admissible_pairs",
           "given_up"]

#: half a unit in the last printed digit of the Table 2 J2 (four decimals)
PRINTED_ROUNDING = 0.5e-4
#: a fitted log weight closer than this to a bound of the fit [-7, 3] is "at the bound"
BOUND_TOL = 1e-3
#: two pairs' largest relative J2 errors closer than this tie (round-off moves them by ~1e-8 between
#: BLAS kernels; the tie goes to the first pair in table order: the model's basis, then file order)
ERR_BAND = 1e-4
HARD_POINTS = ("paper_channels", "printed_J2_decreasing", "printed_above_h2_bound", "weights_interior",
               "finite_gains")


def for_basis(P, basis: str):
    """``P`` with the assumed-mode basis ``basis`` (every other choice unchanged)."""
    return replace(P, disc=replace(P.disc, basis=basis))


def hard_points(e: dict, J_pub) -> dict:
    """The criterion's five hard points of one pair (None: not evaluated, see the module)."""
    from replicate.forbes2011.params import PAPER_CHANNELS

    return {"paper_channels": bool(all(c in PAPER_CHANNELS for c in e["channels"])),
            "printed_J2_decreasing": bool(all(e["printed_J2_steps_decrease"])),
            "printed_above_h2_bound": bool(np.all(np.asarray(J_pub) + PRINTED_ROUNDING >= e["h2_bound"])),
            "weights_interior": not e["weights_at_bound"],
            "finite_gains": e["finite_gains"]}


def given_up(e: dict, unknown_as: bool) -> int:
    """How many hard points pair ``e`` gives up, a point not evaluated (None) read as ``unknown_as``."""
    return sum(1 for v in e["hard_points"].values() if not (unknown_as if v is None else v))


def choose(table: dict) -> dict:
    """The criterion's choice over ``{basis: {family: entry}}``: the admissible pair with the
    smallest ``max_rel_err``; if none, the pair giving up the fewest hard points (ties by the
    same error). Errors within :data:`ERR_BAND` of the smallest tie, and a tie goes to the first
    pair in table order (basis, then family). A point not evaluated (None) is read both ways:
    ``determined`` says whether the choice is the same."""
    pairs = [(b, f) for b, fams in table.items() for f in fams]

    def pick(unknown_as):
        n = {bf: given_up(table[bf[0]][bf[1]], unknown_as) for bf in pairs}
        fewest = [bf for bf in pairs if n[bf] == min(n.values())]
        low = min(table[b][f]["max_rel_err"] for b, f in fewest)
        return next(bf for bf in fewest if table[bf[0]][bf[1]]["max_rel_err"] <= low + ERR_BAND)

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
