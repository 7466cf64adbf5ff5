"""Results ``twolink_ordering`` and ``twolink_tracking``: the comparisons Forbes & Damaren
2011 state for the two-link designs (Secs. 6.2, 6.3, 7) and the tracking summary of the
three designs, from the saved summaries of ``twolink_decoupled``, ``table4`` and
``twolink_full_order`` (no recomputation).

Printed ordering (Sec. 7): full order 80.9141 < g(s) Z n = 5 99.0982 < ... < n = 1 166.2870
< decoupled 5538.3361, and Table 4 decreases steadily with n. J2 is exactly proportional to
the one calibrated weight scale, so every ordering below is independent of it; it depends
only on the weights' shape and on which local optima the optimizers reach.
"""
from __future__ import annotations

from replicate.core.result import Result

__all__ = ["compute", "compute_tracking", "STRICT"]

#: relative decrease of J2 below which a step n -> n+1 counts as "no decrease"
STRICT = 1e-6


def _strictly_decreasing(J) -> bool:
    return bool(all(b < a * (1 - STRICT) for a, b in zip(J, J[1:])))


def compute(options, data_dir, needs) -> Result:
    dec, t4, fo = (needs[k] for k in ("twolink_decoupled", "table4", "twolink_full_order"))
    ritz, chain = t4["J2_optimized"], t4["J2_optimized_chain"]
    values = {
        "J2_decoupled": dec["J2"], "J2_ritz": ritz, "J2_ritz_chain": chain, "J2_full_order": fo["J2"],
        # Sec. 7: the full-order parameterization attains the smallest J2
        "full_order_below_ritz_n5": bool(fo["J2"] < ritz[4]),
        # the same for the paper's eq. (7) parameterization alone (stage 1 of twolink_full_order)
        "eq7_below_ritz_n5": bool(fo["J2_eq7"] < ritz[4]), "J2_full_order_eq7": fo["J2_eq7"],
        "full_order_below_ritz_chain_n5": bool(fo["J2"] < chain[4]),
        "full_order_below_every_ritz": bool(all(fo["J2"] < r for r in ritz)),
        # Sec. 7: the decoupled controller is "two orders of magnitude greater"
        "decoupled_worst": bool(dec["J2"] > max(ritz + [fo["J2"]])),
        "decoupled_over_full_order": dec["J2"] / fo["J2"],
        "printed_decoupled_over_full_order": dec["J2_printed"] / fo["J2_printed"],
        # Table 4: "steadily decreases"
        "ritz_nonincreasing": bool(t4["J2_optimized_nonincreasing"]),
        "ritz_chain_nonincreasing": bool(t4["J2_optimized_chain_nonincreasing"]),
        # Sec. 6.2.1: "steadily decreases" read strictly: each order lowers J2 by more than STRICT
        # (non-increasing holds by construction of the warm starts, a strict decrease does not)
        "ritz_strictly_decreasing": _strictly_decreasing(ritz),
        "ritz_chain_strictly_decreasing": _strictly_decreasing(chain),
        "printed_ordering_holds": bool(fo["J2"] < ritz[4] and all(b <= a for a, b in zip(ritz, ritz[1:]))
                                       and ritz[0] < dec["J2"]),
        "all_spr_certified": bool(dec["spr_certified"] and fo["spr_certified"] and all(t4["spr_certified"])),
    }
    values.update(conventions(dec, t4, fo))
    values.update(frequency_features(dec, t4, fo))
    return Result(values, {"decoupled_over_full_order": "", "printed_decoupled_over_full_order": "",
                           "J2_conventions_by_design": "printed, J2 and J2 squared of each printed design (Table 4: "
                                                       "at the printed a, h_n; others: our optimum)",
                           "convention_ratio_spread": "max/min over the printed designs of printed / value"})


def _rolloff(f) -> float:
    """Lowest frequency [rad/s] above which sigma_max of G(j omega) is non-increasing."""
    import numpy as np

    s = np.asarray(f["sigma_max"])
    up = np.nonzero(np.diff(s) > 1e-12 * s[:-1])[0]
    return float(f["omega"][up[-1] + 1]) if up.size else float(f["omega"][0])


def frequency_features(dec, t4, fo) -> dict:
    """Sec. 6.1.1: the decoupled controller "adds damping at approximately 4 rad/s", read as the
    corner of its minimum Hermitian part (the frequency where it falls to half its value at the
    bottom of the grid; its maximum sits at that bottom, 1e-2 rad/s). Sec. 6.3.1: the full-order
    controller "begins to roll off above 10^4 rad/s, unlike both" other designs (roll-off
    frequency as :func:`_rolloff`). From the designs' saved frequency data (20 points/decade)."""
    import numpy as np

    f = dec["frequency"]
    h = np.asarray(f["min_hermitian"])
    corner = float(f["omega"][int(np.argmax(h < 0.5 * h[0]))])
    f5 = t4["frequency"][str(len(t4["J2_optimized"]))]
    r = {"decoupled": _rolloff(dec["frequency"]), "ritz_n5": _rolloff(f5), "full_order": _rolloff(fo["frequency"])}
    return {"decoupled_damping_corner": corner,
            "decoupled_hermitian_peak_frequency": float(f["omega"][int(np.argmax(h))]),
            "rolloff_frequency": r, "full_order_rolloff_frequency": r["full_order"],
            "full_order_rolls_off_last": bool(r["full_order"] > max(r["decoupled"], r["ritz_n5"]))}


def conventions(dec, t4, fo) -> dict:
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
    return {"J2_conventions_by_design": by,
            "convention_ratio_spread": {"J2": spread(r_j), "J2_squared": spread(r_sq), "mixed": spread(r_mix)},
            "convention_ratio_spread_without_decoupled": {"J2": spread(r_j[:5] + r_j[6:]),
                                                          "J2_squared": spread(r_sq[:5] + r_sq[6:])},
            "mixed_convention_contradicts_ordering": bool(dec["J2_printed"] ** 0.5 < fo["J2_printed"])}


def compute_tracking(options, data_dir, needs) -> Result:
    """Tracking summary (peak, RMS, final error, settling) of the three designs, nominal and
    link-2 payload x1.5 / x0.5; the MCAP logs stay with the design results."""
    names = {"twolink_decoupled": "decoupled", "table4": "ritz_n5", "twolink_full_order": "full_order"}
    values, units = {}, {}
    for res, tag in names.items():
        v = needs[res]
        for k, x in v.items():
            if k.startswith("tracking"):
                values[f"{tag}_{k}"] = x
    values["all_stable_all_payloads"] = bool(all(needs[r]["tracking_stable_all_payloads"] for r in names))
    for k in values:
        if k.endswith(("error", "elastic")):
            units[k] = "m"
        elif k.endswith("settling_time"):
            units[k] = "s (null: not inside the 1 mm band at the horizon)"
        elif k.endswith("peak_torque"):
            units[k] = "N m"
    return Result(values, units)
