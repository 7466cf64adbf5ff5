"""Result ``calibration``: the unstated weights B1, C1, D12, D21 of eq. (4) (Forbes &
Damaren 2011, Sec. 4: "a particular set of weights") fitted to the printed Table 2.

Family (see ``data/forbes2011/parameters.yaml``, 'weights'): w = [torque disturbance
sigma_1 (= 1, fixes the scale), rate noise sigma_2, position noise sigma_3 in the Kp loop],
z = [c_p rho_{mu=1}, c_v rho_{mu=1}', r u]. Every channel pair (z_i, w_j) is a separate
SISO H2 norm, so ``J2^2 = sum_ij z_i^2 w_j^2 H_ij`` with ``H_ij`` computed once per
printed controller (and its adjoint gradient ``dH_ij``): the fit is algebra.

Fit: least squares over log(c_p, c_v, r, sigma_2, sigma_3) in [-7, 3] of
(i) the relative error of J2 at the five printed controllers, and (ii), weighted by
``lam``, the stationarity conditions the printed optima must satisfy whatever the
active SPR constraints: dJ2/dln(theta) = 0 for all three n = 1 variables (g = h1/(s+a) is
SPR for every h1, a > 0, so no constraint is active) and dJ2/dln(Kp) = 0 for every n
(Kp enters no SPR constraint). This is a calibration, not a prediction.
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from replicate.core.result import ComputeError, Result
from replicate.forbes2011 import controllers, design
from replicate.forbes2011.model import Model
from replicate.forbes2011.params import load

__all__ = ["compute", "channel_norms", "fit_weights", "residuals", "residuals_jac", "LAMBDA", "NAMES"]

LAMBDA = 0.1
NAMES = ("c_p", "c_v", "r", "sigma_2", "sigma_3")
BOUNDS = (-7.0, 3.0)


class _Channel:
    """The plant of ``model`` restricted to one (z_i, w_j) pair (unit weights)."""

    def __init__(self, model: Model, i: int, j: int):
        self.model = model
        self.z = np.zeros(3)
        self.z[i] = 1.0
        self.w = np.zeros(3)
        self.w[j] = 1.0
        self.dA_dKp = model.dA_dKp
        self.dC1_dKp = model.dC1_dKp * self.z[:, None]
        self.dB1_dKp = model.dB1_dKp * self.w[None, :]

    def plant(self, Kp):
        G = self.model.plant(Kp)
        return replace(G, B1=G.B1 * self.w[None, :], D21=G.D21 * self.w[None, :], C1=G.C1 * self.z[:, None],
                       D12=G.D12 * self.z[:, None])


def channel_norms(P, rows=None):
    """``H[k, 3 i + j] = ||T_{z_i w_j}||_2^2`` of printed controller k with unit weights and
    ``dH[k]`` (n_k + 2, 9) its derivatives with respect to ln of ``[h.., a, Kp]``."""
    unit = replace(P.weights, sigma_1=1.0, sigma_2=1.0, sigma_3=1.0, c_p=1.0, c_v=1.0, r=1.0)
    M = Model(P.link, P.disc, P.mu, unit, "rate")
    rows = P.table2 if rows is None else rows
    H, dH = [], []
    for d in rows:
        x = np.array(list(d.h) + [d.a, d.Kp])
        Hr, dHr = np.zeros(9), []
        for i in range(3):
            for j in range(3):
                J, g = design.j2_and_gradient(_Channel(M, i, j), d.Kp, controllers.ritz(d.a, d.h))
                Hr[3 * i + j] = J ** 2
                dHr.append(2 * J * g * x)
        H.append(Hr)
        dH.append(np.array(dHr).T)
    return np.array(H), dH


def _p(lp):
    cp, cv, r, s2, s3 = np.exp(lp)
    return np.outer(np.array([cp, cv, r]) ** 2, np.array([1.0, s2, s3]) ** 2).ravel()


def _stationarity_rows(dH):
    """Rows of the stationarity conditions: all of row 1 (n = 1), the Kp row of the others."""
    S = np.vstack([dH[0]] + [d[-1:] for d in dH[1:]])
    k = np.array([0] * dH[0].shape[0] + list(range(1, len(dH))))
    return S, k


def residuals(lp, H, dH, J_pub, lam=LAMBDA):
    """Relative J2 errors (5) followed by ``lam`` times the stationarity conditions
    ``d ln J2 / d ln theta`` (7)."""
    p = _p(lp)
    J2sq = H @ p
    S, k = dH if isinstance(dH, tuple) else _stationarity_rows(dH)
    return np.concatenate([np.sqrt(J2sq) / J_pub - 1.0, lam * (S @ p) / (2 * J2sq[k])])


#: dp / d(log weight) = 2 p * _MASK: weights (c_p, c_v, r) scale rows, (sigma_2, sigma_3) columns
_MASK = np.zeros((9, 5))
for _i in range(3):
    _MASK[3 * _i:3 * _i + 3, _i] = 1.0
    _MASK[3 * _i + 1, 3] = 1.0
    _MASK[3 * _i + 2, 4] = 1.0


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


def fit_weights(H, dH, J_pub, starts=60, seed=0, lam=LAMBDA, fixed=None):
    """Multistart bounded least squares; returns (log weights, residual vector, all costs).

    ``fixed``: ``{index: log value}`` of weights held fixed (e.g. sigma_3 -> -inf family)."""
    from scipy.optimize import least_squares

    rng = np.random.default_rng(seed)
    best, costs = None, []
    free = [i for i in range(5) if not fixed or i not in fixed]
    dH = dH if isinstance(dH, tuple) else _stationarity_rows(dH)

    def full(z):
        lp = np.empty(5)
        lp[free] = z
        for i, v in (fixed or {}).items():
            lp[i] = v
        return lp

    for _ in range(starts):
        r = least_squares(lambda z: residuals(full(z), H, dH, J_pub, lam), rng.uniform(-6, 2, len(free)),
                          jac=lambda z: residuals_jac(full(z), H, dH, J_pub, lam)[:, free], bounds=BOUNDS)
        costs.append(float(r.cost))
        if best is None or r.cost < best.cost:
            best = r
    return full(best.x), best.fun, costs


def compute(options, data_dir) -> Result:
    P = load(data_dir)
    J_pub = np.array([d.J2 for d in P.table2])
    H, dH = channel_norms(P)
    lp, res, costs = fit_weights(H, dH, J_pub, P.calibration_starts, P.calibration_seed)
    fitted = dict(zip(NAMES, np.exp(lp).tolist()))
    used = {k: getattr(P.weights, k) for k in NAMES}
    # J2 at the printed controllers with the weights as written in parameters.yaml
    p_used = np.outer(np.array([used["c_p"], used["c_v"], used["r"]]) ** 2,
                      np.array([P.weights.sigma_1, used["sigma_2"], used["sigma_3"]]) ** 2).ravel()
    J_used = np.sqrt(H @ p_used)
    rel = J_used / J_pub - 1.0
    # sensitivity d ln J2 / d ln weight at each printed controller (weights used)
    sens = {}
    for wi, (name, zi, wj) in enumerate((("c_p", 0, None), ("c_v", 1, None), ("r", 2, None),
                                          ("sigma_2", None, 1), ("sigma_3", None, 2))):
        mask = np.zeros((3, 3))
        if zi is not None:
            mask[zi, :] = 1
        else:
            mask[:, wj] = 1
        sens[name] = ((H * mask.ravel()) @ p_used / (H @ p_used)).tolist()  # d ln J / d ln w = share of J^2
    stat = residuals(np.log([used[k] for k in NAMES]), H, dH, J_pub, lam=1.0)[5:]
    # the search: the same fit for other stationarity weights lam, and the family without
    # position noise (sigma_3 = 0) fitted to the J2 values alone
    search = []
    for lam in (0.0, 0.03, 0.1, 0.3, 1.0):
        lpl, resl, _ = fit_weights(H, dH, J_pub, max(4, P.calibration_starts // 3), P.calibration_seed, lam)
        full = residuals(lpl, H, dH, J_pub, lam=1.0)
        search.append({"family": "w1, w2, w3 (position noise)", "lambda": lam,
                       "weights": dict(zip(NAMES, np.exp(lpl).tolist())),
                       "max_abs_J2_residual": float(np.max(np.abs(full[:5]))),
                       "max_abs_stationarity": float(np.max(np.abs(full[5:])))})
    lp0, _, _ = fit_weights(H, dH, J_pub, max(4, P.calibration_starts // 3), P.calibration_seed, 0.0, fixed={4: -60.0})
    full0 = residuals(lp0, H, dH, J_pub, lam=1.0)
    w0 = dict(zip(NAMES, np.exp(lp0).tolist()))
    w0["sigma_3"] = 0.0
    # what an SPR design does under those weights: the n = 1 optimum runs to the Kp bound
    from replicate.forbes2011 import table2 as _t2

    W0 = replace(P.weights, **{k: max(v, 1e-12) if k != "sigma_3" else 0.0 for k, v in w0.items()})
    r1 = P.table2[0]
    d0 = design.optimize_ritz(Model(P.link, P.disc, P.mu, W0), np.array([r1.h[0], r1.a, r1.Kp]),
                              _t2.optimizer_grid(P), margin=P.optimizer.spr_margin, ftol=P.optimizer.ftol,
                              maxiter=P.optimizer.maxiter)
    search.append({"family": "w1, w2 only (no position noise)", "lambda": 0.0, "weights": w0,
                   "max_abs_J2_residual": float(np.max(np.abs(full0[:5]))),
                   "max_abs_stationarity": float(np.max(np.abs(full0[5:]))),
                   "n1_reoptimized_Kp": float(d0.x[-1]), "n1_reoptimized_J2": float(d0.J2)})
    if np.max(np.abs(rel)) > 0.03:
        raise ComputeError(f"calibrated weights miss a printed J2 by {100 * np.max(np.abs(rel)):.2f} % (> 3 %)")
    values = {
        "weights_fitted": fitted,
        "weights_used": used,
        "J2_published": J_pub.tolist(),
        "J2_at_published": J_used.tolist(),
        "relative_residual": rel.tolist(),
        "max_abs_relative_residual": float(np.max(np.abs(rel))),
        "trend_preserved": bool(np.all(np.diff(J_used) < 0)),
        "stationarity_residual": stat.tolist(),
        "sensitivity_dlnJ2_dlnweight": sens,
        "fit_cost": float(0.5 * np.sum(res ** 2)),
        "lambda": LAMBDA,
        "search": search,
        "channel_H2_squared": H.tolist(),
    }
    units = {"J2_published": "", "J2_at_published": "", "weights_fitted": "", "weights_used": "",
             "relative_residual": "", "sensitivity_dlnJ2_dlnweight": "d ln J2 / d ln weight",
             "stationarity_residual": "d ln J2 / d ln theta (n=1: h1, a, Kp; n=2..5: Kp)"}
    return Result(values, units, provenance={"starts": P.calibration_starts, "seed": P.calibration_seed,
                                             "costs_sorted": sorted(costs)[:5], "solver": "scipy least_squares (trf)"})
