"""Result ``ordering``: the comparisons between designs that Forbes & Damaren 2011 state
in words (Secs. 4, 5.2, 5.3 and 7), computed from the saved summaries of ``table2``,
``third_order``, ``full_order`` and ``h2_optimal`` (no recomputation)."""
from __future__ import annotations

from replicate.core.decide import J2_BAND
from replicate.runtime.result import Result, Values

__all__ = ["compute", "STRICT"]

#: relative decrease of J2 below which a step n -> n+1 counts as "no decrease": the band of
#: core.decide (the searches' resolution; an order that lowers J2 by less is the padded
#: order-(n-1) design itself, with the same J2 exactly)
STRICT = J2_BAND


def compute(options, data_dir, needs) -> Result:
    """The orderings of J2 the paper states in words, from the saved designs.

    Parameters
    ----------
    options : dict
        Unused (the result has no options).
    data_dir : Path
        Unused (nothing is read from ``data/forbes2011/``).
    needs : dict
        ``values`` of ``table2`` (``J2_optimized``), ``third_order``, ``full_order`` and
        ``h2_optimal`` (``J2``; ``full_order`` also ``J2_eq7_best``).

    Returns
    -------
    Result
        The J2 of each design [-] and the comparisons of Secs. 4, 5.2, 5.3 and 7 (booleans).
    """
    t2, t3, fo, h2 = (needs[k] for k in ("table2", "third_order", "full_order", "h2_optimal"))
    ritz = t2["J2_optimized"]
    spr = ritz + [t3["J2"], fo["J2"]]
    v = Values()
    v.update({"J2_ritz": ritz, "J2_third_order": t3["J2"], "J2_full_order": fo["J2"], "J2_h2_optimal": h2["J2"]}, "")
    # Sec. 4: the unconstrained H2 controller is the lower bound, and it is not SPR
    v.add("h2_below_every_spr_design", bool(h2["J2"] < min(spr)), "bool (J2 H2 optimal < every SPR design)")
    # Table 2: J2 strictly decreases with the Ritz order n (2.9226 > 2.8656 > ... > 2.7925). A step
    # counts as a decrease when it lowers J2 by more than STRICT (relative): the order-(n+1)
    # start that pads h_{n+1} = 0 is the order-n optimum itself, so a stalled step is equal
    # exactly (its J2 carried over)
    v.add("ritz_decrease_per_order", [a - b for a, b in zip(ritz, ritz[1:])], "J2(n) - J2(n+1)")
    v.add("ritz_strictly_decreasing", bool(all(b < a * (1 - STRICT) for a, b in zip(ritz, ritz[1:]))),
          "bool (every step n -> n + 1 lowers the Ritz J2 by more than STRICT, relative)")
    # Sec. 5.2: "the variable controllers of order four and five yield objective function
    # values that are reduced more than the controller of Section 5.1"
    v.add("ritz_n4_n5_below_third_order", bool(max(ritz[3], ritz[4]) < t3["J2"]),
          "bool (J2 Ritz n = 4 and n = 5 < third order)")
    # printed J2: full order 2.8049 < third order 2.8293. "<=" holds by construction (the
    # full-order search starts from the embedded third-order design); "<" is the claim
    v.add("full_order_below_third_order", bool(fo["J2"] < t3["J2"]), "bool (J2 full order < third order)")
    # the same printed ordering for the paper's own parameterization, eq. (7) (full_order
    # J2_eq7_best: the better eq. (7) optimum of the primary family). eq. (7) does not contain
    # the third-order design, so nothing guarantees "<=" here (issue 29, item 3)
    v.add("J2_eq7", fo["J2_eq7_best"], "[-] (full_order J2_eq7_best)")
    v.add("eq7_below_third_order", bool(fo["J2_eq7_best"] < t3["J2"]), "bool (J2 eq. (7) < third order)")
    v.add("full_order_le_third_order", bool(fo["J2"] <= t3["J2"]),
          "bool (J2 full order <= third order, exactly: the embedded third-order design is a reference of the "
          "full-order search's selection, families._best_of)")
    # Sec. 7: "the evidence put forth in this paper suggests that an optimal SPR controller does
    # not have to be observer-based": a design that is not observer-based (the Ritz and third-order
    # controllers, of order below the plant's) reaches the lowest SPR J2 (the full-order search,
    # which contains the observer-based ones) within the searches' resolution
    best_low = min(ritz + [t3["J2"]])
    v.add("best_not_observer_based_J2", float(best_low), "(lowest J2 of the Ritz and third-order designs)")
    v.add("not_observer_based_reaches_optimum", bool(best_low <= fo["J2"] * (1 + J2_BAND)),
          "bool (lowest Ritz or third-order J2 within core.decide.J2_BAND of the full-order J2)")
    v.add("full_order_is_h2_optimum", bool(abs(fo["J2"] - h2["J2"]) <= J2_BAND * h2["J2"]),
          "bool (the best full-order SPR design's J2 within core.decide.J2_BAND of the unconstrained H2 optimum: "
          "the observer-based LQG controller is itself SPR-optimal)")
    # Sec. 7: "all very close, in the range of J2 = 2.8"
    v.add("spread_of_spr_designs", float(max(spr) - min(spr)), "")
    v.add("all_spr_designs_near_2_8", bool(all(abs(j - 2.8) < 0.15 for j in spr)),
          "bool (every SPR design's J2 within 0.15 of 2.8)")
    return Result(v)
