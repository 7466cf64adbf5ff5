"""Result ``twolink_ordering``: the comparisons Forbes & Damaren 2011 state for the two-link
designs (Secs. 6.2, 6.3, 7), and the units of the design results' tracking keys (read by
``twolink_tracking``), from the saved summaries of ``twolink_decoupled``, ``table4`` and
``twolink_full_order`` (no recomputation).

Printed ordering (Sec. 7): full order 80.9141 < g(s) Z n = 5 99.0982 < ... < n = 1 166.2870
< decoupled 5538.3361, and Table 4 decreases steadily with n. J2 is exactly proportional to
the one calibrated weight scale, so every ordering below is independent of it; it depends
only on the weights' shape and on which local optima the optimizers reach.
"""
from __future__ import annotations

from replicate.core.decide import J2_BAND
from replicate.runtime.result import Result, Values

__all__ = ["compute", "damping_corner", "tracking_unit", "TRACKING_UNITS", "STRICT"]

#: relative decrease of J2 below which a step n -> n+1 counts as "no decrease": the band of
#: core.decide (the searches' resolution; an order that lowers J2 by less is the padded
#: order-(n-1) design itself, with the same J2 exactly)
STRICT = J2_BAND


def _strictly_decreasing(J) -> bool:
    return bool(all(b < a * (1 - STRICT) for a, b in zip(J, J[1:])))


def compute(options, data_dir, needs) -> Result:
    """The orderings of the two-link J2 the paper states (Secs. 6.2, 6.3, 7), from the saved designs.

    Parameters
    ----------
    options : dict
        Unused (the result has no options).
    data_dir : Path
        Unused (nothing is read from ``data/forbes2011/``).
    needs : dict
        ``values`` of ``twolink_decoupled``, ``table4`` and ``twolink_full_order`` (their J2,
        printed J2, SPR certificates and frequency data).

    Returns
    -------
    Result
        J2 of each design [-], the printed and computed orderings (booleans), the J2 / J2
        squared convention test of issue 12 and the frequency features of Secs. 6.1.1, 6.3.1.
    """
    dec, t4, fo = (needs[k] for k in ("twolink_decoupled", "table4", "twolink_full_order"))
    ritz, chain = t4["J2_optimized"], t4["J2_optimized_chain"]
    v = Values()
    v.update({"J2_decoupled": dec["J2"], "J2_ritz": ritz, "J2_ritz_chain": chain, "J2_full_order": fo["J2"]}, "")
    # Sec. 7: the full-order parameterization attains the smallest J2
    v.add("full_order_below_ritz_n5", bool(fo["J2"] < ritz[4]), "bool (J2 full order < Table 4 n = 5)")
    # the same for the paper's eq. (7) parameterization alone (stage 1 of twolink_full_order)
    v.add("eq7_below_ritz_n5", bool(fo["J2_eq7"] < ritz[4]), "bool (J2 of the eq. (7) design < Table 4 n = 5)")
    v.add("J2_full_order_eq7", fo["J2_eq7"], "")
    v.add("full_order_below_ritz_chain_n5", bool(fo["J2"] < chain[4]), "bool (J2 full order < chain n = 5)")
    v.add("full_order_below_every_ritz", bool(all(fo["J2"] < r for r in ritz)),
          "bool (J2 full order < every Table 4 order)")
    # Sec. 7: the decoupled controller is "two orders of magnitude greater"
    v.add("decoupled_worst", bool(dec["J2"] > max(ritz + [fo["J2"]])), "bool (J2 decoupled > every other design)")
    v.add("decoupled_over_full_order", dec["J2"] / fo["J2"], "")
    v.add("printed_decoupled_over_full_order", dec["J2_printed"] / fo["J2_printed"], "")
    # Table 4: "steadily decreases"
    v.add("ritz_nonincreasing", bool(t4["J2_optimized_nonincreasing"]), "bool (table4 J2_optimized_nonincreasing)")
    v.add("ritz_chain_nonincreasing", bool(t4["J2_optimized_chain_nonincreasing"]),
          "bool (table4 J2_optimized_chain_nonincreasing)")
    # Sec. 6.2.1: "steadily decreases" read strictly: each order lowers J2 by more than STRICT
    # (non-increasing holds by construction of the warm starts, a strict decrease does not)
    v.add("ritz_strictly_decreasing", _strictly_decreasing(ritz),
          "bool (every order n -> n + 1 lowers J2 by more than STRICT, relative)")
    v.add("ritz_chain_strictly_decreasing", _strictly_decreasing(chain), "bool (the same for the chain)")
    v.add("printed_ordering_holds", bool(fo["J2"] < ritz[4] and all(b <= a for a, b in zip(ritz, ritz[1:]))
                                         and ritz[0] < dec["J2"]),
          "bool (Sec. 7: full order < n = 5 <= ... <= n = 1 < decoupled)")
    v.add("all_spr_certified", bool(dec["spr_certified"] and fo["spr_certified"] and all(t4["spr_certified"])),
          "bool (every design SPR-certified)")
    v.extend(conventions(dec, t4, fo))
    v.extend(frequency_features(dec, t4, fo))
    return Result(v)


def _rolloff(f) -> float:
    """Lowest frequency [rad/s] above which sigma_max of G(j omega) is non-increasing."""
    import numpy as np

    s = np.asarray(f["sigma_max"])
    up = np.nonzero(np.diff(s) > 1e-12 * s[:-1])[0]
    return float(f["omega"][up[-1] + 1]) if up.size else float(f["omega"][0])


def damping_corner(f) -> float:
    """The corner of a design's minimum Hermitian part (frequency data ``f`` of
    ``evaluation.frequency_data``): where it first falls below half its value at the bottom of
    the grid [rad/s]."""
    import numpy as np

    h = np.asarray(f["min_hermitian"])
    return float(f["omega"][int(np.argmax(h < 0.5 * h[0]))])


def frequency_features(dec, t4, fo) -> Values:
    """Sec. 6.1.1: the decoupled controller "adds damping at approximately 4 rad/s", read as the
    corner of its minimum Hermitian part (the frequency where it falls to half its value at the
    bottom of the grid; its maximum sits at that bottom, 1e-2 rad/s). Sec. 6.3.1: the full-order
    controller "begins to roll off above 10^4 rad/s, unlike both" other designs (roll-off
    frequency as :func:`_rolloff`). From the designs' saved frequency data (20 points/decade)."""
    import numpy as np

    f = dec["frequency"]
    h = np.asarray(f["min_hermitian"])
    corner = damping_corner(f)
    f5 = t4["frequency"][str(len(t4["J2_optimized"]))]
    r = {"decoupled": _rolloff(dec["frequency"]), "ritz_n5": _rolloff(f5), "full_order": _rolloff(fo["frequency"])}
    v = Values()
    v.add("decoupled_damping_corner", corner, "rad/s")
    v.add("decoupled_hermitian_peak_frequency", float(f["omega"][int(np.argmax(h))]), "rad/s")
    v.add("rolloff_frequency", r, "{design: rad/s}")
    v.add("full_order_rolloff_frequency", r["full_order"], "rad/s")
    v.add("full_order_rolls_off_last", bool(r["full_order"] > max(r["decoupled"], r["ritz_n5"])),
          "bool (the full-order roll-off frequency above the other two)")
    return v


def conventions(dec, t4, fo) -> Values:
    """Issue 12: is a printed two-link J2 the norm or its square? J2 is proportional to the one
    calibrated scale, so a convention is consistent when ``printed / value`` is the same for
    every printed design (value = J2 for "J2", J2^2 for "J2_squared"; "mixed": the decoupled
    printed as J2^2, the others as J2). Table 4 uses J2 at the printed (a, h_n); the decoupled
    and full-order designs print no parameters, so our optimum stands in (a lower bound of what
    the paper's design gives under our weights, if both searches found the global optimum)."""
    rows = [(f"table4_n{k + 1}", p, j) for k, (p, j) in enumerate(zip(t4["J2_printed"], t4["J2_at_published"]))]
    rows += [("decoupled", dec["J2_printed"], dec["J2"]), ("full_order", fo["J2_printed"], fo["J2"])]
    by = {name: {"printed": p, "J2": j, "J2_squared": j * j} for name, p, j in rows}

    def spread(ratios):
        return float(max(ratios) / min(ratios))

    r_j = [p / j for _, p, j in rows]
    r_sq = [p / (j * j) for _, p, j in rows]
    r_mix = [p / (j * j) if n == "decoupled" else p / j for n, p, j in rows]
    # under "mixed" with the Table 4 scale, the decoupled design would print sqrt(5538.3361) = 74.4:
    # below the printed full-order 80.9, against Sec. 7's ordering
    v = Values()
    v.add("J2_conventions_by_design", by, "printed, J2 and J2 squared of each printed design (Table 4: at the printed "
                                          "a, h_n; others: our optimum)")
    v.add("convention_ratio_spread", {"J2": spread(r_j), "J2_squared": spread(r_sq), "mixed": spread(r_mix)},
          "max/min over the printed designs of printed / value")
    v.add("convention_ratio_spread_without_decoupled", {"J2": spread(r_j[:5] + r_j[6:]),
                                                        "J2_squared": spread(r_sq[:5] + r_sq[6:])},
          "the same without the decoupled design")
    v.add("mixed_convention_contradicts_ordering", bool(dec["J2_printed"] ** 0.5 < fo["J2_printed"]),
          "bool (sqrt of the printed decoupled J2 < printed full-order J2)")
    return v


#: unit of a tracking key of the design results by its ending (twolink.evaluation.TRACKING_UNITS)
TRACKING_UNITS = (("error", "m"), ("elastic", "m"),
                  ("settling_time", "s (null: not inside the 1 mm band at the horizon)"),
                  ("peak_torque", "N m (joint 1, joint 2)"), ("J2_linear", ""),
                  ("residual_rate", "m/s (x, y): RMS of the tip rate from t_b to the horizon"),
                  ("linear_stable", "bool (linearized closed loop Hurwitz)"),
                  ("stable_all_payloads", "bool (payload x1, x1.5, x0.5: linearized closed loop Hurwitz and the "
                                          "nonlinear tip error at the horizon below its peak)"))


def tracking_unit(key: str) -> str:
    """The unit of a design result's tracking summary key (by its ending, :data:`TRACKING_UNITS`)."""
    for end, unit in TRACKING_UNITS:
        if key.endswith(end):
            return unit
    raise KeyError(f"no unit for the tracking key {key!r} (add its ending to TRACKING_UNITS)")
