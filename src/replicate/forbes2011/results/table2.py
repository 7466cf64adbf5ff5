"""Result ``table2``: the variable-order (Ritz) SPR controllers of Sec. 5.2 / Table 2 of
Forbes & Damaren 2011 -- J2 of the printed controllers under the primary weight family,
and the re-optimized order evolution n = 1..5 (warm-started as the paper describes; run
for every family in ``calibration`` by :func:`optimized_evolution`), each certified SPR
independently of the optimizer's grid; ``J2_by_family`` gives the evolution under every
family. Also Figs. 5-6 (responses).

The Ritz stall (issue 12, a finding). With ``phi_k = (s - a)^(k-1) / (s + a)^k`` the basis
of eq. (6) obeys ``d phi_k / da = [-(k-1) phi_{k-1} - phi_k + k phi_{k+1}] / (2a)``, so
``dJ/da = (1/2a) sum_k h_k [-(k-1) dJ/dh_{k-1} - dJ/dh_k + k dJ/dh_{k+1}]``. At a stationary
point of order n (dJ/dh_k = 0 for k <= n and dJ/da = 0), padded with h_{n+1} = 0, this
reads ``dJ/da = n h_n/(2a) dJ/dh_{n+1}``: so dJ/dh_{n+1} = 0 and the paper's warm start is
exactly stationary for order n + 1. A gradient method started there stays at the order-n
optimum; the strict decreases of Table 2 at every n are not what the scheme produces, and
the printed designs are not KKT points of the fitted J2 (tests/forbes2011/test_ritz_stall.py
checks both identities). ``J2_optimized`` is the best over the printed-row start and the
warm start, hence non-increasing by construction (row table2_monotone).
"""
from __future__ import annotations

import numpy as np

from replicate.core.decide import J2_BAND, improves, nonincreasing
from replicate.core.passivity import default_grid
from replicate.runtime.result import ComputeError, Result, Values
from replicate.forbes2011.evaluation import EVALUATION_UNIT, ROBUSTNESS_MAP_UNIT
from replicate.forbes2011 import controllers
from replicate.forbes2011 import evaluation, optimize, time_response
from replicate.forbes2011.model import Model
from replicate.forbes2011.params import load

__all__ = ["compute", "optimizer_grid", "optimized_evolution", "escape_starts", "ESCAPE"]

#: escape starts from the padded order-n optimum: (h_{n+1} / h_n, a factor) (issue 12, item 3)
ESCAPE = ((0.3, 0.8), (0.3, 1.25), (-0.3, 0.8), (-0.3, 1.25))


def escape_starts(x_prev) -> list:
    """Order-(n+1) starts off the stationary padded point: h_{n+1} and a perturbed jointly."""
    h, a, Kp = x_prev[:-2], x_prev[-2], x_prev[-1]
    return [np.concatenate([h, [r * h[-1]], [a * f, Kp]]) for r, f in ESCAPE]


def escape(P, M, opt) -> list:
    """Best J2 of the :data:`ESCAPE` starts at each order n >= 2 (None for n = 1)."""
    om = optimizer_grid(P)
    kw = {"margin": P.optimizer.spr_margin, "ftol": P.optimizer.ftol, "maxiter": P.optimizer.maxiter}
    out = [None]
    for prev in opt[:-1]:
        runs = []
        for x0 in escape_starts(prev.x):
            try:
                d = optimize.optimize_ritz(M, x0, om, **kw)
            except controllers.DesignError:
                continue
            if d.success and d.J2 < optimize.PENALTY:
                runs.append(float(d.J2))
        out.append(min(runs) if runs else None)
    return out


def optimizer_grid(P) -> np.ndarray:
    """The SPR grid the optimizer sees: per_decade points per decade (Sec. 5.2)."""
    o = P.optimizer
    return default_grid(o.omega_lo, o.omega_hi, o.per_decade)


#: message suffix of an order whose search did not lower J2 beyond the band (core.decide)
NO_IMPROVEMENT = "no improvement at order n: the order-(n-1) design, h_n = 0"
#: label of the padded order-(n-1) candidate of :func:`optimized_evolution`
PADDED = "order n-1 design (h_n = 0)"
#: message of the printed row kept as the design (no search lowered J2 beyond the band)
PRINTED_KEPT = "the printed row n: no search lowered J2 beyond the band"


def optimized_evolution(P, M=None) -> list:
    """Re-optimized order evolution n = 1..5, each order chosen by
    :func:`replicate.core.decide.select` (band :data:`~replicate.core.decide.J2_BAND`) among,
    in this tie-break order:

    1. the order-(n-1) result padded with h_n = 0 (n >= 2): the same controller, its J2
       carried over, never evaluated again (a reference: the winner is never above it);
    2. SLSQP from the warm start h_n = 1e-14 (the paper's scheme, Sec. 5.2; n = 1: from
       the printed row);
    3. SLSQP from the printed Table 2 row n (n >= 2);
    4. the printed row n itself, when it satisfies the optimizer's SPR constraint (a
       reference: the result is never worse than the printed controller).

    So J2 is non-increasing in n and never above the printed row exactly, on any machine.
    Each result's message says which candidate won (:data:`NO_IMPROVEMENT`,
    :data:`PRINTED_KEPT`); ``starts`` (same order as the result) names the winners.
    """
    from replicate.core.decide import Candidate, select

    M = M or Model(P.link, P.disc, P.mu, P.weights)
    om = optimizer_grid(P)
    kw = {"margin": P.optimizer.spr_margin, "ftol": P.optimizer.ftol, "maxiter": P.optimizer.maxiter}
    out = Evolution()
    for row in P.table2:
        xp = np.array(list(row.h) + [row.a, row.Kp])
        cands, runs = [], []
        if out:
            prev = out[-1]
            x = np.concatenate([prev.x[:-2], [0.0], prev.x[-2:]])
            msg = NO_IMPROVEMENT if NO_IMPROVEMENT in prev.message else f"{prev.message}; {NO_IMPROVEMENT}"
            cands.append(Candidate(PADDED, prev.J2, optimize.OptResult(
                x=x, J2=prev.J2, n_iter=0, n_eval=0, success=prev.success, message=msg), reference=True))
            runs.append(("warm start n-1 (h_n = 1e-14)", np.concatenate([prev.x[:-2], [1e-14], prev.x[-2:]])))
        runs.append(("printed row n", xp))
        failed = []
        for label, x0 in runs:
            r = optimize.optimize_ritz(M, x0, om, **kw)
            (cands if r.success else failed).append(Candidate(label, r.J2, r))
        Jp = None
        if optimize.ritz_spr_slack(xp, P.optimizer.spr_margin) >= 0:
            Jp = float(optimize.j2(M, row.Kp, controllers.ritz(row.a, row.h)))
            cands.append(Candidate("printed row n (kept)", Jp, optimize.OptResult(
                x=xp, J2=Jp, n_iter=0, n_eval=0, success=True, message=PRINTED_KEPT), reference=True))
        if not cands:  # nothing feasible: report the failed search (the summary's status says so)
            cands = failed
        win = select(cands)
        out.append(win.payload)
        out.starts.append(win.label)
        out.printed_J2.append(Jp)
    return out


class Evolution(list):
    """The designs of :func:`optimized_evolution` (a list of OptResult, n = 1..5) with
    ``starts``: the label of the candidate that won at each order."""

    def __init__(self, *a):
        super().__init__(*a)
        self.starts = []
        self.printed_J2 = []

    @property
    def no_improvement(self) -> list:
        """Per order: the order-(n-1) design won (no search lowered J2 beyond the band)."""
        return [k > 0 and st == PADDED for k, st in enumerate(self.starts)]


def designs_from(fam: dict) -> list:
    """The Ritz designs of one family's ``calibration`` summary entry as :class:`optimize.OptResult`."""
    d = fam["designs"]
    out = Evolution(optimize.OptResult(x=np.asarray(x, dtype=float), J2=J, n_iter=it, n_eval=nf, success=ok, message=msg)
            for x, J, ok, msg, it, nf in zip(d["ritz_x"], d["ritz_J2"], d["ritz_converged"], d["ritz_messages"],
                                             d["ritz_iterations"], d["ritz_nfev"]))
    out.starts = list(d.get("ritz_starts") or [""] * len(out))
    out.printed_J2 = list(d.get("ritz_J2_printed_reference") or [None] * len(out))
    return out


def by_family(needs, key):
    """``{family: headline J2}`` of one design from the ``calibration`` summary."""
    return {name: f["J2"][key] for name, f in needs["calibration"]["families"].items()}


def compute(options, data_dir, needs) -> Result:
    """The Ritz controllers of Sec. 5.2 / Table 2: J2 at the printed rows and the
    re-optimized order evolution n = 1..5 under the primary family, each SPR-certified.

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
        J2 printed, at the printed parameters and re-optimized per n [-], gains, the SPR
        certificates, responses (overshoot, settling), roll-off frequencies and the robustness
        map of n = 5; logs ``responses_published``, ``responses_optimized``; ``systems.json``.
        ``failed`` when an optimization did not converge.

    Raises
    ------
    ComputeError
        ``calibration`` was computed for another primary family, or an optimized design
        does not stabilize the loop.
    """
    P = load(data_dir)
    M = Model(P.link, P.disc, P.mu, P.weights)
    cal = needs["calibration"]
    if cal["primary"] != P.primary:
        raise ComputeError(f"calibration was computed for primary {cal['primary']!r}, parameters.yaml names "
                           f"{P.primary!r}: rebuild calibration")
    pub_vals, pub_sys, pub_resp = [], [], {}
    for row in P.table2:
        c = controllers.ritz(row.a, row.h)
        v, series, sysobj = evaluation.evaluate(P, M, row.Kp, c.Ac, c.Bc, c.Cc)
        pub_vals.append(v)
        pub_sys.append(sysobj)
        for tag, (t, y) in series.items():
            pub_resp[f"n{row.n}_{tag}"] = (t, y)
    # optimized under every family in 'calibration' (families.design_set); evaluated here
    opt = designs_from(cal["families"][P.primary])
    opt_vals, opt_sys, opt_resp = [], [], {}
    for d in opt:
        c = controllers.ritz(d.x[-2], d.x[:-2])
        v, series, sysobj = evaluation.evaluate(P, M, d.x[-1], c.Ac, c.Bc, c.Cc)
        v.update({"a": float(d.x[-2]), "h": d.x[:-2].tolist(), "converged": d.success, "message": d.message,
                  "iterations": d.nit})
        opt_vals.append(v)
        opt_sys.append(sysobj)
        for tag, (t, y) in series.items():
            opt_resp[f"n{d.x.size - 2}_{tag}"] = (t, y)
    # robustness map of the n = 5 optimized design
    d5 = opt[-1]
    c5 = controllers.ritz(d5.x[-2], d5.x[:-2])
    fm, fe, Jmap, sa = evaluation.robustness_map(P, d5.x[-1], c5.Ac, c5.Bc, c5.Cc)
    # J2 of each reported design as its search (or the carried order-(n-1) / printed design)
    # returned it: never evaluated again, so the construction holds exactly (core.decide)
    J_opt = [float(d.J2) for d in opt]
    # how flat is J2 between the printed and the re-optimized parameters?
    flat = []
    for row, d, vp in zip(P.table2, opt, pub_vals):
        xp = np.array(list(row.h) + [row.a, row.Kp])
        seg = [optimize.ritz_objective(M, xp + s * (d.x - xp))[0] for s in np.linspace(0, 1, 11)]
        flat.append({"max_rel_parameter_change": float(np.max(np.abs(d.x - xp) / np.maximum(np.abs(xp), 1.0))),
                     "rel_J2_decrease": float(1 - d.J2 / vp["J2"]),
                     "max_J2_on_segment": float(np.max(seg))})
    converged = [bool(d.success) for d in opt]
    monotone = nonincreasing(J_opt)
    # the printed row is a reference candidate of optimized_evolution when it meets the SPR
    # constraint: J2_optimized <= its J2 exactly; an infeasible printed row is compared with
    # J2_at_published (evaluation.evaluate) as it is
    J_pub_ref = [vp["J2"] if j is None else j for j, vp in zip(opt.printed_J2, pub_vals)]
    at_least_as_good = bool(all(jo <= jp for jo, jp in zip(J_opt, J_pub_ref)))
    pub_over = [v["nominal"]["overshoot_pct"] for v in pub_vals]
    pub_ts = [v["nominal"]["settling_time"] for v in pub_vals]
    out = Values()
    out.add("n", [r.n for r in P.table2], "controller order n of each row")
    out.update({"J2_published": [r.J2 for r in P.table2], "J2_at_published": [v["J2"] for v in pub_vals],
              "J2_optimized": J_opt}, "")
    out.add("J2_by_family", by_family(needs, "table2"), "{weight family: [J2 per n] [-]}")
    out.add("family", P.primary, "weight family (parameters.yaml primary)")
    out.add("spr_certified", [v["spr_certified"] for v in opt_vals], "bool per n (optimized design SPR-certified)")
    out.add("spr_certified_published", [v["spr_certified"] for v in pub_vals],
          "bool per n (printed design SPR-certified)")
    out.add("converged", converged, "bool per n (optimizer converged)")
    out.add("all_converged", bool(all(converged)), "bool")
    out.add("J2_nonincreasing", monotone, "bool (optimized J2 non-increasing in n, exactly: the order-(n-1) design "
                                          "is a candidate at order n, its J2 carried over)")
    out.add("optimized_not_worse_than_published", at_least_as_good,
            "bool (optimized J2 <= J2 of the printed row for every n, exactly: the printed row is a candidate)")
    out.add("optimized_start", list(opt.starts), "per n: the candidate of optimized_evolution that won (core.decide)")
    out.add("no_improvement", opt.no_improvement,
            "bool per n (no search lowered J2 beyond core.decide.J2_BAND: the order-(n-1) design, h_n = 0)")
    out.add("Kp_optimized", [float(d.x[-1]) for d in opt], "N/m")
    out.add("a_optimized", [float(d.x[-2]) for d in opt], "1/s")
    out.add("h_optimized", [d.x[:-2].tolist() for d in opt], "[h_1 .. h_n] per n, N/m")
    out.update({"dc_gain_db_published": [v["dc_gain_db"] for v in pub_vals],
              "dc_gain_db_optimized": [v["dc_gain_db"] for v in opt_vals]}, "dB")
    out.add("flatness", flat, "per n: {max_rel_parameter_change [-], rel_J2_decrease [-], max_J2_on_segment [-] "
                            "(J2 on the segment from the printed to the optimized parameters)}")
    # Fig. 6 (printed controllers): less overshoot and shorter settling as n grows
    out.add("overshoot_published", pub_over, "% per n (nominal response)")
    out.add("settling_published", pub_ts, "s per n (nominal response, 2 % band; null: not settled)")
    out.add("overshoot_decreasing_published", bool(all(b < a for a, b in zip(pub_over, pub_over[1:]))),
          "bool (overshoot of the printed designs strictly decreasing in n)")
    out.add("settling_decreasing_published", bool(all(a is not None and b is not None and b < a
                                                    for a, b in zip(pub_ts, pub_ts[1:]))),
          "bool (settling time of the printed designs strictly decreasing in n)")
    # Sec. 5.2.1: "the n = 4 and n = 5 ... almost identical" (rows table2_n45_*): consecutive
    # printed orders' nominal responses, apart relative to the initial condition [rho(0), rho'(0)]
    nom = [pub_resp[f"n{r.n}_nominal"][1] for r in P.table2]
    out.add("tip_difference_published", time_response.consecutive_differences([y["rho"] for y in nom], abs(P.rho0)),
            "per n = 1..4: max over the run of |rho_n - rho_{n+1}| / |rho(0)| (printed designs, nominal) [-]")
    out.add("tip_rate_difference_published",
            time_response.consecutive_differences([y["rhodot"] for y in nom], abs(P.rhodot0)),
            "per n = 1..4: max over the run of |rho'_n - rho'_{n+1}| / |rho'(0)| (printed designs, nominal) [-]")
    out.add("settling_ratio_published", time_response.consecutive_ratios(pub_ts),
            "per n = 1..4: settling time of n + 1 over that of n (printed designs, nominal, 2 % band; null: one "
            "not settled) [-]")
    out.add("rolloff_frequency_optimized", [evaluation.rolloff_frequency(*(lambda c: (c.Ac, c.Bc, c.Cc))(
        controllers.ritz(d.x[-2], d.x[:-2]))) for d in opt], "rad/s")
    out.add("published", pub_vals, "per n: " + EVALUATION_UNIT)
    out.add("optimized", opt_vals, "per n: " + EVALUATION_UNIT + " and a [1/s], h [N/m], converged, message, "
                                 "iterations of the optimizer")
    out.add("robustness_map_n5", {"tip_mass_factor": fm.tolist(), "EI_factor": fe.tolist(), "J2": Jmap.tolist(),
                                "spectral_abscissa": sa.tolist()}, "n = 5 optimized design: " + ROBUSTNESS_MAP_UNIT)
    status, msg = "ok", ""
    if not all(converged):
        status, msg = "failed", "optimizer did not converge for n = " + ", ".join(
            str(k + 1) for k, c in enumerate(converged) if not c)
    series = (evaluation.to_series("responses_published", pub_resp), evaluation.to_series("responses_optimized", opt_resp))
    systems = {"designs": pub_sys, "designs_optimized": opt_sys}
    if any(v["J2"] is None for v in opt_vals):
        raise ComputeError("an optimized Ritz design does not stabilize the loop")
    return Result(out, status=status, message=msg, series=series, systems=systems,
                  provenance={"optimizer": "scipy SLSQP with adjoint J2 gradient", "grid_points": int(optimizer_grid(P).size),
                              "kyp_solver": evaluation.KYP_SOLVER,
                              "iterations": [d.nit for d in opt], "function_evaluations": [d.nfev for d in opt]})


def compute_escape(options, data_dir, needs) -> Result:
    """Result ``ritz_escape``: the Ritz stall (module docstring) -- do starts off the padded
    point escape it? For each order n >= 2 the best J2 of the :data:`ESCAPE` starts from the
    primary family's order-(n-1) optimum (``J2_escape``), reported apart from ``table2``
    ``J2_optimized`` (the best of the paper's starts, which stays non-increasing).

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
        ``J2_optimized``, ``J2_escape``, ``J2_best_with_escape`` per n [-] and whether the
        escape starts lower J2.
    """
    P = load(data_dir)
    M = Model(P.link, P.disc, P.mu, P.weights)
    opt = designs_from(needs["calibration"]["families"][P.primary])
    J_opt = [float(d.J2) for d in opt]
    J_esc = escape(P, M, opt)
    # decisions at the band of core.decide (J2_BAND): an escape counts only when it lowers
    # J2 beyond the searches' resolution; within it the table2 design is kept (tie-break)
    lowers = [None] + [improves(e, j) for j, e in zip(J_opt[1:], J_esc[1:])]
    best = [J_opt[0]] + [e if low else j for j, e, low in zip(J_opt[1:], J_esc[1:], lowers[1:])]
    v = Values()
    v.add("J2_optimized", J_opt, "")
    v.add("J2_escape", J_esc, "(best of the escape starts per n; null: n = 1 or none converged)")
    v.add("escape_lowers", lowers, f"bool per n (an escape start lowers J2 by more than core.decide.J2_BAND = "
                                   f"{J2_BAND:g} relative; null: n = 1)")
    v.add("J2_best_with_escape", best, "(J2_escape where it lowers J2 beyond the band, else J2_optimized)")
    v.add("strictly_decreasing_with_escape", bool(all(improves(b, a) for a, b in zip(best, best[1:]))),
          f"bool (J2_best_with_escape strictly decreasing in n, by more than J2_BAND = {J2_BAND:g} relative)")
    v.add("escape_starts", [list(map(float, e)) for e in ESCAPE], "(h_{n+1} / h_n, a factor)")
    v.add("family", P.primary, "weight family (parameters.yaml primary)")
    return Result(v)
