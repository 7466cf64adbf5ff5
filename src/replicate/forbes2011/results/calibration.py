"""Result ``calibration``: the unstated weights B1, C1, D12, D21 of eq. (4) (Forbes &
Damaren 2011, Sec. 4: "a particular set of weights") fitted to the printed Table 2, for
every weight family of ``data/forbes2011/parameters.yaml`` ('families') side by side, and
every single-link design under each family (:func:`replicate.forbes2011.families.design_set`).

Channels: w = [hub-torque disturbance sigma_1 (= 1, fixes the scale), rate noise sigma_2,
position noise sigma_3 in the Kp loop, force at the tip sigma_4], z = [c_p rho_{mu=1},
c_v rho_{mu=1}', r u]; a family is a subset of the w channels. Every channel pair
(z_i, w_j) is a separate SISO H2 norm, so ``J2^2 = sum_ij z_i^2 w_j^2 H_ij`` with
``H_ij`` computed once per printed controller (with its adjoint gradient ``dH_ij``): the
fit is algebra.

Fit: least squares over the log weights of a family (some weights fixed to zero) in
[-7, 3] of (i) the relative error of J2 at the five printed controllers and (ii),
weighted by ``lam``, the stationarity conditions d ln J2 / d ln theta = 0 of the printed
optima in every design variable (h_n, a, Kp of each row; the printed controllers have
Re g(jw) > 0 everywhere with margin, so no SPR constraint is active at them). Every family
is also fitted in the other assumed-mode basis (``families_by_basis``), and the primary
pair (basis, family) is the one the criterion of parameters.yaml ('families.criterion',
committed on its own in afc3d7d, issue 29) picks by its hard points
(:mod:`replicate.forbes2011.bases`; 'criterion_choice'). The fitted numbers are a
calibration, not a prediction.

Cost: the designs dominate. Each pair's designs are two independent tasks
(:func:`families.main_part`, :func:`families.eq7_part`); the fits (~0.1 s each) and the H2
bounds run first, serially, and decide which pairs of the other basis need designs (those the
criterion could still choose or tabulate; option ``redesign: all`` for every pair); the design
tasks then run longest first in two forked workers (:func:`_parallel`).
"""
from __future__ import annotations

import os
from dataclasses import replace

import numpy as np

from replicate.runtime.result import ComputeError, Result, Values
from replicate.forbes2011 import controllers
from replicate.forbes2011 import optimize as design
from replicate.forbes2011.model import Model
from replicate.forbes2011.params import load

__all__ = ["compute", "channel_norms", "fit_weights", "residuals", "residuals_jac", "LAMBDA", "NAMES",
           "FAMILY", "FAMILIES", "cheap_part", "pair_entry", "design_flags"]

LAMBDA = 0.1
#: log weights fitted, in this order
NAMES = ("c_p", "c_v", "r", "sigma_2", "sigma_3", "sigma_4")
BOUNDS = (-7.0, 3.0)
#: log value standing for "channel absent" (exp(-60)^2 ~ 1e-52)
OFF = -60.0
#: index in NAMES of the intensity of each optional channel
_CHANNEL_INDEX = {"position_noise": 4, "tip_force": 5}
#: relative J2 error at the printed controllers the primary must meet (criterion point 2)
J2_TOL = 0.03


def fixed_of(channels) -> tuple:
    """Indices of :data:`NAMES` held at :data:`OFF` for a family with these channels."""
    return tuple(i for c, i in _CHANNEL_INDEX.items() if c not in channels)


#: the families searched before issue 12 (weights_sensitivity); kept for the default argument
FAMILIES = {"torque + rate noise": (4, 5), "torque + rate noise + position noise": (5,),
            "torque + rate noise + tip force": (4,)}
#: the primary family (parameters.yaml families.primary; issue 29's criterion)
FAMILY = "torque + rate noise + tip force"
_NW = 4  # w channels: torque, rate noise, position noise, tip force


class _Channel:
    """The plant of ``model`` restricted to one (z_i, w_j) pair (unit weights)."""

    def __init__(self, model: Model, i: int, j: int):
        self.model = model
        self.z = np.zeros(3)
        self.z[i] = 1.0
        self.w = np.zeros(_NW)
        self.w[j] = 1.0
        self.dA_dKp = model.dA_dKp
        self.dC1_dKp = model.dC1_dKp * self.z[:, None]
        self.dB1_dKp = model.dB1_dKp * self.w[None, :]

    def plant(self, Kp):
        G = self.model.plant(Kp)
        return replace(G, B1=G.B1 * self.w[None, :], D21=G.D21 * self.w[None, :], C1=G.C1 * self.z[:, None],
                       D12=G.D12 * self.z[:, None])


def channel_norms(P, rows=None):
    """``H[k, 4 i + j] = ||T_{z_i w_j}||_2^2`` of printed controller k with unit weights and
    ``dH[k]`` (n_k + 2, 12) its derivatives with respect to ln of ``[h.., a, Kp]``."""
    unit = replace(P.weights, sigma_1=1.0, sigma_2=1.0, sigma_3=1.0, sigma_4=1.0, c_p=1.0, c_v=1.0, r=1.0)
    M = Model(P.link, P.disc, P.mu, unit, "rate")
    rows = P.table2 if rows is None else rows
    H, dH = [], []
    for d in rows:
        x = np.array(list(d.h) + [d.a, d.Kp])
        Hr, dHr = np.zeros(3 * _NW), []
        for i in range(3):
            for j in range(_NW):
                J, g = design.j2_and_gradient(_Channel(M, i, j), d.Kp, controllers.ritz(d.a, d.h))
                Hr[_NW * i + j] = J ** 2
                dHr.append(2 * J * g * x)
        H.append(Hr)
        dH.append(np.array(dHr).T)
    return np.array(H), dH


def _p(lp):
    cp, cv, r, s2, s3, s4 = np.exp(lp)
    return np.outer(np.array([cp, cv, r]) ** 2, np.array([1.0, s2, s3, s4]) ** 2).ravel()


def weight_vector(W) -> np.ndarray:
    """``p`` (12) of :func:`_p` for a :class:`~replicate.forbes2011.params.Weights`."""
    return np.outer(np.array([W.c_p, W.c_v, W.r]) ** 2,
                    np.array([W.sigma_1, W.sigma_2, W.sigma_3, W.sigma_4]) ** 2).ravel()


def _stationarity_rows(dH):
    """All design variables of every printed row, and the row each belongs to."""
    S = np.vstack(dH)
    k = np.concatenate([[i] * d.shape[0] for i, d in enumerate(dH)])
    return S, k


def residuals(lp, H, dH, J_pub, lam=LAMBDA):
    """Relative J2 errors (5) followed by ``lam`` times the stationarity conditions
    ``d ln J2 / d ln theta`` (25)."""
    p = _p(lp)
    J2sq = H @ p
    S, k = dH if isinstance(dH, tuple) else _stationarity_rows(dH)
    return np.concatenate([np.sqrt(J2sq) / J_pub - 1.0, lam * (S @ p) / (2 * J2sq[k])])


#: dp / d(log weight) = 2 p * _MASK: (c_p, c_v, r) scale rows, sigma_2..4 columns
_MASK = np.zeros((3 * _NW, 6))
for _i in range(3):
    _MASK[_NW * _i:_NW * _i + _NW, _i] = 1.0
    for _j in range(1, _NW):
        _MASK[_NW * _i + _j, 2 + _j] = 1.0


def residuals_jac(lp, H, dH, J_pub, lam=LAMBDA):
    """Jacobian of :func:`residuals` with respect to the log weights (exact)."""
    p = _p(lp)
    Jp = 2 * p[:, None] * _MASK
    J2sq = H @ p
    dJ2 = H @ Jp
    S, k = dH if isinstance(dH, tuple) else _stationarity_rows(dH)
    r1 = (0.5 / (np.sqrt(J2sq) * J_pub))[:, None] * dJ2
    Sp = S @ p
    r2 = lam * ((S @ Jp) / (2 * J2sq[k])[:, None] - (Sp / (2 * J2sq[k] ** 2))[:, None] * dJ2[k])
    return np.vstack([r1, r2])


def fit_weights(H, dH, J_pub, starts=20, seed=0, lam=LAMBDA, fixed=(5,)):
    """Multistart bounded least squares over the free log weights (``fixed`` indices of
    :data:`NAMES` held at :data:`OFF`); returns (log weights, residual vector, all costs)."""
    from scipy.optimize import least_squares

    rng = np.random.default_rng(seed)
    best, costs = None, []
    free = [i for i in range(6) if i not in fixed]
    dH = dH if isinstance(dH, tuple) else _stationarity_rows(dH)

    def full(z):
        lp = np.full(6, OFF)
        lp[free] = z
        return lp

    for _ in range(starts):
        r = least_squares(lambda z: residuals(full(z), H, dH, J_pub, lam), rng.uniform(-6, 2, len(free)),
                          jac=lambda z: residuals_jac(full(z), H, dH, J_pub, lam)[:, free], bounds=BOUNDS,
                          x_scale="jac", max_nfev=400)
        costs.append(float(r.cost))
        if best is None or r.cost < best.cost:
            best = r
    return full(best.x), best.fun, costs


def _weights_dict(lp):
    w = dict(zip(NAMES, np.exp(lp).tolist()))
    return {k: (0.0 if lp[i] <= OFF else v) for i, (k, v) in enumerate(w.items())}


#: thresholds [N/m, 1/s] of hard point (4) ("finite gains") for its sensitivity (issue 12: the
#: threshold 1e3 was set after exploratory fits, so the choice is shown not to depend on it)
GAIN_THRESHOLDS = (1e2, 3e2, 1e3, 3e3, 1e4, float("inf"))


def max_gain(designs: dict) -> float:
    """Largest optimized Kp [N/m] or a [1/s] of a family's designs (hard point 4)."""
    g = designs["gains"]
    return float(max(list(g["ritz_Kp"]) + list(g["ritz_a"]) + [g["third_order_Kp"], g["full_order_Kp"], g["h2_Kp"]]))


def choice_by_gain_threshold(table: dict, J_pub, thresholds=GAIN_THRESHOLDS) -> dict:
    """:func:`replicate.forbes2011.bases.choose` with hard point (4) read at each threshold
    (``"inf"``: point dropped, every gain counts as finite); pairs without designs keep theirs."""
    from replicate.forbes2011 import bases

    out = {}
    for t in thresholds:
        alt = {}
        for b, fams in table.items():
            alt[b] = {}
            for k, e in fams.items():
                e2 = dict(e)
                if e.get("max_gain") is not None:
                    e2["finite_gains"] = bool(e["max_gain"] < t)
                e2["hard_points"] = bases.hard_points(e2, J_pub)
                alt[b][k] = e2
        c = bases.choose(alt)
        out[f"{t:g}"] = f"{c['basis']}: {c['family']}"
    return out


def _task(ctx, task):
    """One independent piece of the calibration: a pair's :func:`families.main_part`
    ('main'), its :func:`families.eq7_part` ('eq7') or, in the model's basis, a family's
    weight fit ('fit'); ``task = (kind, basis, family)``, ``ctx = (P, fit_inputs, weights)``
    with ``weights[(basis, family)]`` the weights a pair's designs use."""
    from replicate.forbes2011 import bases, families as fam_mod

    P, (H, S, J_pub), weights = ctx
    kind, basis, name = task
    f = P.family(name)
    Pb = bases.for_basis(P, basis)
    if kind == "main":
        return fam_mod.main_part(Pb, weights[(basis, name)])
    if kind == "eq7":
        return fam_mod.eq7_part(Pb, weights[(basis, name)])
    return fit_weights(H, S, J_pub, P.calibration_starts, P.calibration_seed, LAMBDA, fixed_of(f.channels))


#: order the tasks are handed to the workers (longest first, as measured on the default
#: data: a family's 'main' 4-8 s, 'eq7' 2-5 s, 'fit' ~0.1 s); the numbers do not depend on it
_ORDER = ("main", "eq7", "fit")


def _parallel(P, fit_inputs, workers: int, redesign=(), weights=None) -> dict:
    """Every :func:`_task` (the model basis' families, and the ``redesign`` pairs ``(basis,
    family)`` of other bases), in ``workers`` forked processes (option 'workers', default 2;
    :func:`replicate.runtime.parallel.forked_map`) or serially; ``{(kind, basis, family):
    result}``. Each task is a pure function of its inputs, so the numbers do not depend on
    ``workers`` or on the order (tested). Clarabel (the tasks' KYP LMIs,
    :func:`replicate.core.passivity.kyp_lmi`) is imported here, before the fork: every worker
    inherits it instead of importing it on its first certificate."""
    import clarabel  # noqa: F401  (preloaded for the forked workers: see above)

    from replicate.runtime.parallel import forked_map

    b0 = P.disc.basis
    pairs = [(b0, f.name) for f in reversed(P.families)] + list(redesign)
    weights = dict(weights or {})
    weights.update({(b0, f.name): f.weights for f in P.families})
    tasks = [(kind, b, n) for kind in ("main", "eq7") for b, n in pairs] + [("fit", b0, n) for _, n in pairs[:len(P.families)]]
    return dict(zip(tasks, forked_map(_task, tasks, workers, (P, fit_inputs, weights))))


def _design_sets(P, workers: int, fit_inputs=None, redesign=(), weights=None):
    """:func:`families.design_set` of every family in the model's basis (via
    :func:`_parallel`); with ``fit_inputs`` also ``{family: fit_weights(...)}`` and the
    designs of the ``redesign`` pairs of other bases ``{(basis, family): design set}``."""
    from replicate.forbes2011 import bases, families as fam_mod

    b0 = P.disc.basis
    given = fit_inputs is not None
    if not given:
        H, dH = channel_norms(P)
        fit_inputs = (H, _stationarity_rows(dH), np.array([d.J2 for d in P.table2]))
    out = _parallel(P, fit_inputs, workers, redesign, weights)
    sets = {f.name: fam_mod.assemble(P, f.weights, out[("main", b0, f.name)], out[("eq7", b0, f.name)])
            for f in P.families}
    if not given:
        return sets
    other = {(b, n): fam_mod.assemble(bases.for_basis(P, b), weights[(b, n)], out[("main", b, n)], out[("eq7", b, n)])
             for b, n in redesign}
    return sets, {f.name: out[("fit", b0, f.name)] for f in P.families}, other


def design_flags(designs: dict) -> dict:
    """The claim-deciding flags of one design set (the same tests as result 'ordering',
    which reads the primary's design results). Under weights whose gains run to the
    optimizers' bound (finite_gains false: no Kp penalty, Kp -> 1e4 N/m) the optima are the
    bound's and path-dependent (the Ritz n = 1 search from the printed row ends at J2 2.2935,
    2.309 or 2.395 on three round-off paths of tests/reliability/test_roundoff.py), while the
    orderings differ by ~1e-5: not determined there (None)."""
    from replicate.forbes2011.results.ordering import STRICT

    J = {"table2": designs["ritz_J2"], "third_order": designs["third_order_J2"],
         "full_order": designs["full_order_J2"], "full_order_eq7": designs["full_order_eq7_J2"]}
    fin = bool(designs["finite_gains"])

    def determined(flag):
        return bool(flag) if fin else None

    eq7 = J["full_order_eq7"]
    return {"h2_optimum_spr": bool(designs["h2_is_spr"]), "spr_active": bool(designs["spr_active"]),
            "finite_gains": fin,
            "full_order_le_third_order": bool(J["full_order"] <= J["third_order"]),
            "full_below_third": determined(J["full_order"] < J["third_order"]),
            "eq7_below_third": None if eq7 is None else determined(eq7 < J["third_order"]),
            "ritz_strictly_decreasing": bool(all(b < a * (1 - STRICT) for a, b in zip(J["table2"], J["table2"][1:]))),
            "ritz45_below_third": determined(max(J["table2"][3:5]) < J["third_order"]),
            "near_2_8": bool(all(abs(j - 2.8) < 0.15 for j in J["table2"] + [J["third_order"], J["full_order"]]))}


def cheap_part(P, W) -> dict:
    """What a pair costs without its designs: the H2 bound under the pair's weights ``W``."""
    from replicate.forbes2011.families import h2_bound

    Jh, Kh, spr, mre = h2_bound(P, W)
    return {"h2_J2": Jh, "h2_Kp": Kh, "h2_is_spr": spr, "h2_min_re_g": mre}


def pair_entry(family, W, fit, H, J_pub, bound: dict, designs: dict | None, by_design: dict | None = None) -> dict:
    """One pair's row of ``families_by_basis``: its weights ``W`` (the fit's, or in the model's
    basis the parameters.yaml values, equal to the fit within 1e-3), J2 at the printed
    controllers under them, the H2 bound, the hard points, and (``designs``) the claim-deciding
    flags ``by_design``. The bound of point (3) is read on the fit itself (``fit``)."""
    from replicate.core.decide import improves
    from replicate.forbes2011.bases import BOUND_TOL, PRINTED_ROUNDING, hard_points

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


def _other_bases(P, J_pub):
    """Fits and H2 bounds of every family in the bases other than the model's
    (:func:`cheap_part`): ``{basis: (H, {family: (fit, bound)})}``."""
    from replicate.forbes2011 import bases
    from replicate.forbes2011.params import BASES

    out = {}
    for b in BASES:
        if b == P.disc.basis:
            continue
        Pb = bases.for_basis(P, b)
        H, dH = channel_norms(Pb)
        S = _stationarity_rows(dH)
        per = {}
        for f in P.families:
            fit = fit_weights(H, S, J_pub, P.calibration_starts, P.calibration_seed, LAMBDA, fixed_of(f.channels))
            per[f.name] = (fit, cheap_part(Pb, _fitted_weights(f, fit[0])))
        out[b] = (H, per)
    return out


def _fitted_weights(family, lp):
    return replace(family.weights, **{n: (0.0 if lp[i] <= OFF else float(np.exp(lp[i]))) for i, n in enumerate(NAMES)})


def compute(options, data_dir) -> Result:
    """Fit the unstated weights of eq. (4) to the printed Table 2 for every weight
    family, and optimize every single-link design under each family (module docstring).

    Parameters
    ----------
    options : dict
        ``workers`` (default ``min(2, cpu count)``): forked worker processes of the designs
        and fits (the numbers do not depend on it).
    data_dir : Path
        ``data/forbes2011/``: ``parameters.yaml`` (link, discretization, weight families,
        Table 2, optimizer settings).

    Returns
    -------
    Result
        ``families`` (per family: weights, fit residuals, the criterion's five points, the
        designs), the primary family and the criterion's choice, the primary's fit
        (J2 at the printed controllers, residuals, sensitivities) and the per-family flags
        the published rows read.
    """

    from replicate.forbes2011 import bases

    P = load(data_dir)
    b0 = P.disc.basis
    J_pub = np.array([d.J2 for d in P.table2])
    H, dH = channel_norms(P)
    S = _stationarity_rows(dH)
    Sm, k = S
    # every pair's fit and H2 bound first (cheap: ~0.1 s a pair), then the designs the
    # criterion needs: every family of the model's basis, and each pair of another basis that
    # could still be chosen or tabulated (its point (4) read as met), or every pair
    # (option redesign: all)
    fits = {f.name: fit_weights(H, S, J_pub, P.calibration_starts, P.calibration_seed, LAMBDA, fixed_of(f.channels))
            for f in P.families}
    cheap = {b0: (H, {f.name: (fits[f.name], cheap_part(P, f.weights)) for f in P.families})}
    cheap.update(_other_bases(P, J_pub))
    W = {(b, f.name): (f.weights if b == b0 else _fitted_weights(f, cheap[b][1][f.name][0][0]))
         for b in cheap for f in P.families}
    prelim = {b: {f.name: pair_entry(f, W[(b, f.name)], cheap[b][1][f.name][0], cheap[b][0], J_pub,
                                      cheap[b][1][f.name][1], None) for f in P.families} for b in cheap}
    if options.get("redesign", "needed") == "all":
        redesign = [(b, f.name) for b in cheap if b != b0 for f in P.families]
    else:
        fewest = min(bases.given_up(e, True) for fams_ in prelim.values() for e in fams_.values())
        redesign = [(b, n) for b in prelim if b != b0 for n, e in prelim[b].items() if bases.given_up(e, True) == fewest]
    designs, _, other_designs = _design_sets(P, int(options.get("workers", min(2, os.cpu_count() or 1))),
                                             (H, S, J_pub), redesign, W)
    table = {}
    for b in cheap:
        table[b] = {}
        for f in P.families:
            d = designs[f.name] if b == b0 else other_designs.get((b, f.name))
            table[b][f.name] = pair_entry(f, W[(b, f.name)], cheap[b][1][f.name][0], cheap[b][0], J_pub,
                                           cheap[b][1][f.name][1], d, None if d is None else design_flags(d))
    fams, costs_all = {}, {}
    for f in P.families:
        lp, res, costs = fits[f.name]
        fitted = _weights_dict(lp)
        used = {k_: getattr(f.weights, k_) for k_ in NAMES}
        p_used = weight_vector(f.weights)
        J_used = np.sqrt(H @ p_used)
        rel = J_used / J_pub - 1.0
        stat = (Sm @ p_used) / (2 * (H @ p_used)[k])
        d = designs[f.name]
        e = table[b0][f.name]
        entry = {"channels": list(f.channels), "weights": used, "weights_fitted": fitted,
                 "weights_match_fit": bool(all(abs(used[n] - fitted[n]) <= 1e-3 * max(abs(fitted[n]), 1e-12)
                                               for n in NAMES)),
                 "J2_at_published": J_used.tolist(), "relative_residual": rel.tolist(),
                 "max_rel_err": float(np.max(np.abs(rel))), "trend_preserved": bool(np.all(np.diff(J_used) < 0)),
                 "h2_optimum_spr": d["h2_is_spr"], "spr_active": d["spr_active"],
                 "stationarity_residual_max": float(np.max(np.abs(stat))),
                 "stationarity_residual": [stat[k == i].tolist() for i in range(len(J_pub))],
                 "finite_gains": d["finite_gains"], "fit_cost": float(0.5 * np.sum(res ** 2)),
                 "designs": d, "hard_points": e["hard_points"],
                 "J2": {"table2": d["ritz_J2"], "third_order": d["third_order_J2"], "full_order": d["full_order_J2"],
                        "h2_optimal": d["h2_J2"]}}
        fams[f.name] = entry
        costs_all[f.name] = sorted(costs)[:5]
    prim = fams[P.primary]
    choice = bases.choose(table)
    if choice["family"] == P.primary and choice["basis"] == b0 and prim["max_rel_err"] > J2_TOL:
        raise ComputeError(f"primary family {P.primary!r} misses a printed J2 by {100 * prim['max_rel_err']:.2f} % "
                           f"(> 3 %)")
    # sensitivity d ln J2 / d ln weight at each printed controller (primary) = share of J2^2
    p_used = weight_vector(P.weights)
    sens = {}
    for name, zi, wj in (("c_p", 0, None), ("c_v", 1, None), ("r", 2, None), ("sigma_2", None, 1),
                         ("sigma_3", None, 2), ("sigma_4", None, 3)):
        mask = np.zeros((3, _NW))
        if zi is not None:
            mask[zi, :] = 1
        else:
            mask[:, wj] = 1
        sens[name] = ((H * mask.ravel()) @ p_used / (H @ p_used)).tolist()
    names = list(fams)
    fam_unit = "weight family (parameters.yaml primary)"
    v = Values()
    v.add("families", fams, "{family: {channels, weights, weights_fitted, fit residuals [-] and flags, "
                            "hard_points (the criterion's, model basis), J2 {design: J2 [-]}, designs}}; designs: Ritz "
                            "x = [h N/m, a 1/s, Kp N/m], third order x = [a, b, c, k1, k2, k3, Kp], full order "
                            "x = embedding.unpack; gains Kp N/m, a 1/s")
    v.add("families_by_basis", table,
          "{basis: {family: {channels, weights_fitted, log_weights_fitted, weights_at_bound, J2_at_published [-], "
          "relative_residual [-], max_rel_err [-], printed_J2_steps_decrease, h2_bound [-], h2_Kp [N/m], "
          "h2_optimum_spr, printed_n5_above_h2_bound, printed_minus_h2_bound [-], redesigned, max_gain "
          "[N/m or 1/s], finite_gains, hard_points, and where redesigned J2 {design: J2 [-]} and the "
          "claim-deciding flags (design_flags)}}; bases: eigenfunctions scaled phi_i(L) = 1 (choices.normalization)")
    v.add("basis_scaling", {b: P.disc.normalization for b in table},
          "{basis: eigenfunction scaling (tip_unit: phi_i(L) = 1; J2 does not depend on it)}")
    v.add("redesigned_pairs", [[b, n] for b, fams_ in table.items() for n, e in fams_.items() if e["redesigned"]],
          "[[basis, family]] whose designs ran (every pair of the model's basis; others as option redesign says)")
    v.add("primary", P.primary, fam_unit)
    v.add("basis", b0, "assumed-mode basis (parameters.yaml choices.basis)")
    v.add("criterion_choice", choice, "{basis, family, determined, admissible, given_up: [hard points], "
                                      "if_unevaluated_met} (parameters.yaml families.criterion)")
    v.add("primary_is_criterion_choice", bool(choice["family"] == P.primary and choice["basis"] == b0), "bool")
    v.add("admissible_pairs", bases.admissible_pairs(table),
          "[[basis, family]] over which the claims are tabulated (admissible, or tied for fewest points given up)")
    v.add("max_gain_by_family", {n: max_gain(f["designs"]) for n, f in fams.items()},
          "{family: largest optimized Kp [N/m] or a [1/s]}")
    v.add("criterion_choice_by_gain_threshold", choice_by_gain_threshold(table, J_pub),
          "{threshold of hard point (4) [N/m, 1/s] (inf: point dropped): 'basis: family' chosen}")
    v.add("primary_meets_criterion", bool(all(prim["hard_points"].values())), "bool (every hard point)")
    v.add("primary_hard_points", prim["hard_points"], "{hard point: bool} of the primary (families.criterion)")
    v.add("family", P.primary, fam_unit)
    v.update({"weights_used": prim["weights"], "weights_fitted": prim["weights_fitted"]}, "")
    v.add("weights_used_match_fit", prim["weights_match_fit"],
          "bool (the primary's parameters.yaml weights equal its fit within 1e-3 relative)")
    v.add("every_family_matches_fit", bool(all(f["weights_match_fit"] for f in fams.values())),
          "bool (the same for every family)")
    v.update({"J2_published": J_pub.tolist(), "J2_at_published": prim["J2_at_published"],
              "relative_residual": prim["relative_residual"]}, "")
    v.add("max_abs_relative_residual", prim["max_rel_err"], "(max |J2 / J2 printed - 1| over Table 2, primary)")
    v.add("trend_preserved", prim["trend_preserved"],
          "bool (J2 at the printed controllers strictly decreasing in n, primary)")
    v.add("stationarity_residual", prim["stationarity_residual"],
          "d ln J2 / d ln theta per printed row, theta = [h_1..h_n, a, Kp]")
    v.add("sensitivity_dlnJ2_dlnweight", sens, "d ln J2 / d ln weight")
    v.add("lambda", LAMBDA, "(weight of the stationarity residuals in the fit)")
    v.add("channel_H2_squared", H.tolist(), "rows: Table 2 n; columns 4 i + j: z_i (tip pos, tip rate, u) x w_j "
                                            "(torque, rate noise, position noise, tip force)")
    # flat per-family keys (published rows index lists, not mappings): order of 'family_names'
    v.add("family_names", names, "weight families, in the order of the *_by_family lists")
    v.add("max_rel_err_by_family", [fams[n]["max_rel_err"] for n in names],
          "per family: max |J2 / J2 printed - 1| over Table 2")
    flags = {n: table[b0][n] for n in names}
    for key, unit in (("h2_optimum_spr", "bool per family (the unconstrained H2 optimum is SPR)"),
                      ("spr_active", "bool per family (the SPR margin binds at a Table 2 or third-order optimum, "
                                     "families.ACTIVE)"),
                      ("finite_gains", "bool per family (every gain below families.FINITE)"),
                      ("full_order_le_third_order", "bool per family (J2 full order <= third order)"),
                      ("full_below_third", "bool per family (J2 full order < third order; null: gains not finite, "
                                           "not determined)"),
                      ("ritz_strictly_decreasing", "bool per family (Ritz J2 strictly decreasing in n, ordering.STRICT)"),
                      ("ritz45_below_third", "bool per family (J2 Ritz n = 4 and 5 < third order; null: gains not "
                                             "finite, not determined)"),
                      ("near_2_8", "bool per family (every SPR design's J2 within 0.15 of 2.8)")):
        v.add(f"{key}_by_family", [flags[n][key] for n in names], unit)
    return Result(v, provenance={"starts": P.calibration_starts, "seed": P.calibration_seed,
                                             "costs_sorted": costs_all, "solver": "scipy least_squares (trf)"})
