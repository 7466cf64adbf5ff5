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

__all__ = ["compute", "channel_norms", "fit_weights", "LAMBDA", "NAMES"]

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


def residuals(lp, H, dH, J_pub, lam=LAMBDA):
    """Relative J2 errors (5) followed by ``lam`` times the stationarity conditions (7)."""
    p = _p(lp)
    J2sq = H @ p
    res = list(np.sqrt(J2sq) / J_pub - 1.0)
    for k in range(len(J_pub)):
        gk = dH[k] @ p / (2 * J2sq[k])
        res += list(lam * gk) if k == 0 else [lam * gk[-1]]
    return np.array(res)


def fit_weights(H, dH, J_pub, starts=60, seed=0, lam=LAMBDA):
    """Multistart bounded least squares; returns (log weights, residual vector, all costs)."""
    from scipy.optimize import least_squares

    rng = np.random.default_rng(seed)
    best, costs = None, []
    for _ in range(starts):
        r = least_squares(residuals, rng.uniform(-6, 2, 5), args=(H, dH, J_pub, lam), bounds=BOUNDS)
        costs.append(float(r.cost))
        if best is None or r.cost < best.cost:
            best = r
    return best.x, best.fun, costs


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
        "channel_H2_squared": H.tolist(),
    }
    units = {"J2_published": "", "J2_at_published": "", "weights_fitted": "", "weights_used": "",
             "relative_residual": "", "sensitivity_dlnJ2_dlnweight": "d ln J2 / d ln weight",
             "stationarity_residual": "d ln J2 / d ln theta (n=1: h1, a, Kp; n=2..5: Kp)"}
    return Result(values, units, provenance={"starts": P.calibration_starts, "seed": P.calibration_seed,
                                             "costs_sorted": sorted(costs)[:5], "solver": "scipy least_squares (trf)"})
