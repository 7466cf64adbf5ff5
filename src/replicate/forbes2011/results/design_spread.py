"""Result ``design_spread`` (issue 24, item 2): what J2 does not pin down.

The searched single-link optima of Forbes & Damaren 2011 (the re-optimized Ritz n = 5
design of Table 2, Sec. 5.2; the third-order design, Sec. 5.1; the full-order search,
Sec. 5.3) sit in flat valleys: two BLAS kernels end at the same J2 and at different
controllers (``benchmarks/bench_kernels.py``). So "the optimum" is a set, and whatever the
set's members do differently off-nominal is not a property of the optimum.

For each design of parameters.yaml ``design_spread.designs`` this result re-runs the
design's own search (same optimizer, settings, SPR grid and bounds as in ``calibration``)
from ``members`` starts: the reported optimum x with every coordinate multiplied by
exp(sigma z_k), z_k ~ N(0, I) from ``default_rng(SeedSequence(seed, spawn_key=(crc32(design),
k)))``. A search joins the set when it ends at a design of its family (:func:`in_family`) with
J2 within ``band`` (relative) of the reported J2; the reported design is member 0, carried over, never searched again. The
criterion was committed before any of these searches ran (git history of parameters.yaml).

Then, over the set: ``design_spread: [lo, hi]`` of J2 in every cell of the robustness map
(the map of :func:`replicate.forbes2011.evaluation.robustness_map`; null = unstable for some
member, for hi, or for every member, for lo), of the map's counts, and of the quantities J2
should determine if the valley were a gauge: Kp, the roll-off frequency and the controller
gain on a stated grid (``determined``: each one's relative spread). ``systems.json`` holds
every slot's controller: a slot whose search left the band or failed holds member 0 (the
set's [lo, hi] is unchanged by a repeat), so the Monte Carlo (``robustness/montecarlo``,
controllers with ``design_spread: true``) evaluates a fixed number of controllers per design.
"""
from __future__ import annotations

import zlib

import numpy as np

from replicate.runtime.result import ComputeError, Result, Values
from replicate.forbes2011 import controllers, embedding, evaluation, optimize
from replicate.forbes2011.model import Model
from replicate.forbes2011.params import load

__all__ = ["compute", "starts", "search", "controller_of", "reported", "GAIN_GRID", "spread"]

#: frequencies [rad/s] of the controller gain compared across the set (one per decade of
#: the roll-off figure's range, Figs. 2, 5, 7)
GAIN_GRID = np.logspace(-2, 6, 9)


def reported(fam: dict, design: str) -> tuple[np.ndarray, float]:
    """``(x, J2)`` of the reported design in the primary family's design set (``calibration``)."""
    if design == "table2_n5":
        return np.asarray(fam["ritz_x"][4], dtype=float), float(fam["ritz_J2"][4])
    if design == "third_order":
        return np.asarray(fam["third_order_x"], dtype=float), float(fam["third_order_J2"])
    if design == "full_order":
        return np.asarray(fam["full_order_x"], dtype=float), float(fam["full_order_J2"])
    raise ComputeError(f"design_spread: unknown design {design!r}")


def starts(design: str, x: np.ndarray, spec) -> list[np.ndarray]:
    """The ``spec.members`` perturbed starts ``x * exp(sigma z_k)`` (module docstring)."""
    out = []
    for k in range(1, spec.members + 1):
        rng = np.random.default_rng(np.random.SeedSequence(spec.seed, spawn_key=(zlib.crc32(design.encode()), k)))
        out.append(x * np.exp(spec.sigma * rng.standard_normal(x.size)))
    return out


def controller_of(design: str, x, N: int):
    """``(Ac, Bc, Cc, Kp)`` of design vector ``x``."""
    if design == "table2_n5":
        c = controllers.ritz(x[-2], x[:-2])
        return c.Ac, c.Bc, c.Cc, float(x[-1])
    if design == "third_order":
        c = controllers.marquez_damaren(*x[:6])
        return c.Ac, c.Bc, c.Cc, float(x[6])
    Ac, Bc, Cc, Kp = embedding.unpack(x, N)
    return Ac, Bc, Cc, float(Kp)


def search(P, M, design: str, x0) -> tuple[np.ndarray, float, bool, str]:
    """The design's own search from ``x0`` (as in :mod:`replicate.forbes2011.families`):
    ``(x, J2, success, message)``; J2 as the design set reports it (the third-order J2 on the
    embedded realization, :func:`replicate.forbes2011.embedding.embedded_J2`)."""
    from replicate.forbes2011.results import table2

    o = P.optimizer
    try:
        if design == "table2_n5":
            r = optimize.optimize_ritz(M, x0, table2.optimizer_grid(P), margin=o.spr_margin, ftol=o.ftol,
                                       maxiter=o.maxiter)
            return r.x, float(r.J2), bool(r.success), r.message
        if design == "third_order":
            r = optimize.optimize_md(M, x0, ftol=o.ftol, maxiter=5 * o.maxiter)
            return r.x, embedding.embedded_J2(M, r.x), bool(r.success), r.message
        x, J, r = embedding.optimize(M, x0, M.n_states, ftol=o.ftol, maxiter=o.maxiter * 5)
        return x, float(J), bool(r.success), r.message
    except controllers.DesignError as exc:
        return np.asarray(x0, dtype=float), float("inf"), False, f"start rejected: {exc}"


#: which designs' searches are unconstrained (the full-order embedding: SPR by construction);
#: the others stop on an SPR constraint (Table 2: the frequency grid; Sec. 5.1: k2 + 2 sqrt(k1 k3))
UNCONSTRAINED = ("full_order",)


def relative_gradient(M, design: str, x) -> float:
    """max_i |x_i dJ2/dx_i| / J2 at ``x``: the first-order change of J2 (relative) for a 1 (unit
    relative) step of any one coordinate. A member whose value is at most band / sigma cannot
    be improved beyond the band by a step of the starts' size in any one coordinate, so it is
    stationary to the set's own resolution (the stated tolerance, :func:`stationarity_tol`).
    For a design on an active SPR constraint it is the constraint's pull, not a residual."""
    if design == "table2_n5":
        J, g = optimize.ritz_objective(M, x)
    elif design == "third_order":
        J, g = optimize.md_objective(M, x)
    else:
        J, g = embedding.objective(M, x, M.n_states)
    return float(np.max(np.abs(np.asarray(x) * g)) / J)


def stationarity_tol(spec) -> float:
    """The gradient tolerance of a member of an unconstrained search: band / sigma."""
    return spec.band / spec.sigma


def in_family(design: str, x) -> bool:
    """Whether the search's end is a design of its family (an SPR controller of that
    parameterization): Table 2, (1 + w^2) Re g(jw) > 0 on the verification grid; Sec. 5.1, the
    constraints of :func:`replicate.forbes2011.controllers.md_feasible` and Kp > 0; the
    full-order embedding, always (SPR by construction). Membership of the set asks for this
    and for J2 within the band, not for the optimizer's own success flag: L-BFGS-B can stop
    'ABNORMAL' (a line search lost in round-off) at the bottom of a flat valley."""
    x = np.asarray(x, dtype=float)
    if design == "table2_n5":
        return bool(x[-2] > 0 and x[-1] > 0 and optimize.ritz_spr_slack(x, 0.0) > 0)
    if design == "third_order":
        return bool(not controllers.md_feasible(*x[:6]) and x[6] > 0)
    return True


def _task(ctx, item):
    P, M = ctx
    design, k, x0 = item
    return search(P, M, design, x0)


def spread(values) -> list:
    """``[lo, hi]`` of finite numbers (None entries: unstable, so hi is None; lo None if all are)."""
    v = [x for x in values if x is not None and np.isfinite(x)]
    if not v:
        return [None, None]
    return [float(min(v)), None if len(v) < len(values) else float(max(v))]


def _rel(lohi) -> float | None:
    lo, hi = lohi
    if lo is None or hi is None:
        return None
    return float((hi - lo) / max(abs(lo), abs(hi), 1e-300))


def _map_task(ctx, item):
    """``(tip-mass factors, EI factors, J2 grid)`` of one member's robustness map."""
    P, N = ctx
    design, x = item
    Ac, Bc, Cc, Kp = controller_of(design, x, N)
    fm, fe, J, _ = evaluation.robustness_map(P, Kp, Ac, Bc, Cc)
    return fm, fe, J


def compute(options, data_dir, needs):
    """The design spread of every design in parameters.yaml ``design_spread`` (module docstring).

    Parameters
    ----------
    options : dict
        ``workers`` (forked processes for the searches and maps; default min(2, cores)); the
        numbers do not depend on it.
    data_dir : Path
        ``data/forbes2011/``: ``parameters.yaml`` (``design_spread``, the optimizer settings,
        the robustness map grid).
    needs : dict
        ``{"calibration": values}``: the primary family's designs (the reported optima).

    Returns
    -------
    Result
        Per design: every slot's search (J2 [-], in band, message), the set's J2, Kp [N/m],
        roll-off [rad/s] and gain [dB] spreads, the robustness map's ``design_spread`` per
        cell; ``determined`` (relative spreads); ``systems.json`` with every slot's controller.
    """
    from replicate.runtime.parallel import default_workers, forked_map
    from replicate.core.lti import freqresp

    P = load(data_dir)
    spec = P.design_spread
    M = Model(P.link, P.disc, P.mu, P.weights)
    N = M.n_states
    fam = needs["calibration"]["families"][P.primary]["designs"]
    workers = default_workers(options)
    items, rep = [], {}
    for d in spec.designs:
        x, J = reported(fam, d)
        rep[d] = (x, J)
        items += [(d, k, x0) for k, x0 in enumerate(starts(d, x, spec), start=1)]
    runs = dict(zip([(d, k) for d, k, _ in items], forked_map(_task, items, workers, (P, M))))
    v = Values()
    v.add("designs", list(spec.designs), "designs with a set (parameters.yaml design_spread.designs)")
    v.add("band", spec.band, "relative J2 band of the set")
    v.add("claim_design", spec.claim_design, "which member the paper's robustness claim is tested on")
    v.add("members", spec.members, "searched slots per design (member 0, the reported design, besides)")
    v.add("stationarity_tol", stationarity_tol(spec),
          "relative gradient tolerance band / sigma (relative_gradient): what a member of an unconstrained search "
          "must meet")
    members, systems, determined = {}, {}, {}
    for d in spec.designs:
        x_r, J_r = rep[d]
        slots = [{"slot": 0, "start": "reported design (carried over)", "J2": J_r, "in_band": True,
                  "below_band": False, "converged": True, "message": "member 0", "x": x_r.tolist()}]
        xs = [x_r]
        for k in range(1, spec.members + 1):
            x, J, ok, msg = runs[(d, k)]
            rel = (J - J_r) / J_r if np.isfinite(J) else float("inf")
            valid = bool(np.isfinite(J) and in_family(d, x))  # a design of the family, with a J2
            inb = valid and abs(rel) <= spec.band
            slots.append({"slot": k, "start": f"perturbed, seed ({spec.seed}, crc32({d}), {k})",
                          "J2": float(J) if np.isfinite(J) else None, "in_band": inb,
                          "below_band": valid and rel < -spec.band,
                          "converged": ok, "message": msg,
                          "x": np.asarray(x, dtype=float).tolist()})
            xs.append(x if inb else x_r)  # out of band or failed: the slot repeats member 0
        members[d] = (slots, xs)
    # the robustness maps of every distinct member, in parallel
    map_items = [(d, x) for d in spec.designs for s, x in zip(members[d][0], members[d][1]) if s["in_band"]]
    maps = forked_map(_map_task, map_items, workers, (P, N))
    fm, fe = maps[0][0], maps[0][1]  # the grid of parameters.yaml robustness.map_* (every map's)
    it = iter(J for _, _, J in maps)
    for d in spec.designs:
        slots, xs = members[d]
        inset = [x for s, x in zip(slots, xs) if s["in_band"]]
        Js = [next(it) for _ in inset]
        ctrls = [controller_of(d, x, N) for x in inset]
        J2s = [s["J2"] for s in slots if s["in_band"]]
        grads = [relative_gradient(M, d, x) for x in inset]
        Kps = [c[3] for c in ctrls]
        roll = [evaluation.rolloff_frequency(*c[:3]) for c in ctrls]
        gains = np.array([20 * np.log10(np.abs(freqresp(*c[:3], None, GAIN_GRID)[:, 0, 0])) for c in ctrls])
        cells = [[spread([None if not np.isfinite(J[i, j]) else float(J[i, j]) for J in Js])
                  for j in range(fe.size)] for i in range(fm.size)]
        unstable = [int(np.sum(~np.isfinite(J))) for J in Js]
        worst = [float(np.nanmax(J)) if np.isfinite(J).any() else None for J in Js]
        entry = {
            "slots": slots, "n_in_band": len(inset), "n_below_band": sum(s["below_band"] for s in slots),
            "J2_spread": spread(J2s), "Kp_spread": spread(Kps), "rolloff_spread": spread(roll),
            "relative_gradient": grads, "constrained": d not in UNCONSTRAINED,
            "stationary": bool(max(grads) <= stationarity_tol(spec)),
            "gain_db_spread": {"omega": GAIN_GRID.tolist(), "lo": gains.min(axis=0).tolist(),
                               "hi": gains.max(axis=0).tolist()},
            "robustness_map": {"tip_mass_factor": fm.tolist(), "EI_factor": fe.tolist(), "design_spread": cells,
                               "unstable_cells_spread": spread(unstable), "J2_max_spread": spread(worst),
                               "unstable_cells_any": int(sum(c[1] is None for row in cells for c in row)),
                               "unstable_cells_worst_member": int(max(unstable))},
        }
        v.add(d, entry, "{slots: [{slot, start, J2 [-] (null: failed), in_band, below_band (J2 below the band: a "
                        "better optimum), converged (the optimizer's own flag), message, x (the search's end: the design's own coordinates, one member "
                        "of the valley)}], n_in_band, n_below_band, relative_gradient [-] (per "
                        "member in the set, max_i |x_i dJ2/dx_i| / J2), constrained (bool: the search stops on an SPR "
                        "constraint), stationary (bool: every member's relative_gradient <= stationarity_tol), "
                        "J2_spread [-], Kp_spread "
                        "[N/m], rolloff_spread [rad/s], gain_db_spread {omega [rad/s], lo, hi [dB]}, robustness_map "
                        "{tip_mass_factor, EI_factor, design_spread [[lo, hi] J2 [-] per cell; null = unstable for "
                        "some member (hi) or every member (lo)], unstable_cells_spread, J2_max_spread, "
                        "unstable_cells_any, unstable_cells_worst_member}}")
        gain_rel = float(np.max(np.abs(gains.max(axis=0) - gains.min(axis=0)))) if gains.size else None
        determined[d] = {"J2": _rel(entry["J2_spread"]), "Kp": _rel(entry["Kp_spread"]),
                         "rolloff_frequency": _rel(entry["rolloff_spread"]), "gain_db_max": gain_rel,
                         "robustness_map_J2_max": _rel(entry["robustness_map"]["J2_max_spread"]),
                         "robustness_map_worst_cell": max((r for row in cells for c in row
                                                           if (r := _rel(c)) is not None), default=None)}
        systems[d] = [evaluation.systems_object(M.plant(c[3]), c[3], *c[:3]) for c in
                      [controller_of(d, x, N) for x in xs]]
    v.add("determined", determined,
          "{design: relative spread over the set of J2, Kp, roll-off frequency, the largest map J2 and the worst "
          "map cell; gain_db_max: largest spread of the controller gain on GAIN_GRID [dB]}")
    v.add("J2_below_band_any", bool(any(members[d][0][k]["below_band"] for d in spec.designs
                                        for k in range(spec.members + 1))),
          "bool (a search from a perturbed start found J2 below the band: the reported optimum is not the best)")
    v.add("report_note", report_note(spec, {d: v[d] for d in spec.designs}, determined),
          "sentence (the report's note on this result)")
    return Result(v, systems=systems, provenance={"workers": workers, "gain_grid_rad_s": GAIN_GRID.tolist()})


def report_note(spec, entries: dict, determined: dict) -> str:
    """The report's one sentence on what J2 does not pin down, from the computed spreads."""
    sizes = ", ".join(f"{d} {e['n_in_band']}" for d, e in entries.items())
    cell = max((x["robustness_map_worst_cell"] for x in determined.values()
                if x["robustness_map_worst_cell"] is not None), default=0.0)
    unstable = sum(e["robustness_map"]["unstable_cells_any"] for e in entries.values())
    below = sum(e["n_below_band"] for e in entries.values())
    return (f"J2 pins each searched optimum down only to a set of near-optimal designs (J2 within {spec.band:g} "
            f"relative; members: {sizes}), and off-nominal they differ by up to {100 * cell:.2g} % of J2 in a cell "
            f"of the robustness map, {cell / spec.band:.0f} times the band, with {unstable} cell(s) unstable for "
            f"some member" + (f" and {below} re-search(es) below the band (a better optimum)" if below else "")
            + "; the map and the Monte Carlo show the set's worst member (design_spread.claim_design).")
