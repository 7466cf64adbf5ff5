"""J2 of eq. (4) with exact (adjoint) gradients for the three SISO parameterizations of
Forbes & Damaren 2011, Sec. 5, and their optimizers (Secs. 5.1-5.3) on the project's one J2
optimizer framework, :mod:`replicate.core.j2opt` (objective with cache and failure value,
SLSQP / L-BFGS-B driver, exchange method, :class:`~replicate.core.j2opt.OptResult`).

The objective is ``J2 = sqrt(tr B_zw^T P B_zw)``, ``P A_zw + A_zw^T P = -C_zw^T C_zw``
(Sec. 4). Its gradient comes from one extra (controllability) Lyapunov equation
(:func:`replicate.core.h2.h2_norm_and_gradient`) chained through the controller
derivatives of :mod:`replicate.forbes2011.controllers`; the paper used finite
differences.

Public functions (stable; :mod:`replicate.forbes2011.twolink` may import them):
:func:`j2`, :func:`j2_and_gradient`, :func:`ritz_objective`, :func:`md_objective`,
:func:`full_objective`, :func:`optimize_ritz`, :func:`optimize_md`, :func:`optimize_full`,
:func:`order_evolution`; their results are :class:`~replicate.core.j2opt.OptResult`
``(x, J2, n_iter, n_eval, success, message)``, ``x`` the design variables as printed
(h..., a, Kp / a, b, c, k1, k2, k3, Kp / log q, log r, log qc, log Kp).
"""
from __future__ import annotations

from dataclasses import replace
from functools import partial

import numpy as np

from replicate.core import j2opt
from replicate.core.h2 import UnstableError, closed_loop, h2_norm, h2_norm_and_gradient, h2_optimal_controller
from replicate.core.j2opt import Infeasible, OptResult, infeasible_on
from replicate.forbes2011.controllers import (Controller, DesignError, full_order, marquez_damaren, md_feasible,
                                              ritz, ritz_freq)

__all__ = ["lqg_J2", "lqg_optimum", "ritz_spr_slack", "md_spr_slack", "OptResult", "j2", "j2_and_gradient", "ritz_objective",
           "md_objective", "full_objective", "optimize_ritz", "optimize_md", "optimize_full", "order_evolution",
           "PENALTY"]

#: failure value of the single-link objectives: J2 at an infeasible trial point (SLSQP then
#: backtracks; the value every single-link optimum was computed with)
PENALTY = 1e6


def j2(model, Kp: float, ctrl: Controller) -> float:
    """J2 of the prewrapped plant ``model.plant(Kp)`` with ``ctrl`` (inf if unstable)."""
    cl = closed_loop(model.plant(Kp), ctrl.Ac, ctrl.Bc, ctrl.Cc)
    try:
        return h2_norm(cl.A, cl.B, cl.C)
    except UnstableError:
        return float("inf")


def j2_and_gradient(model, Kp: float, ctrl: Controller, dKp_ctrl: bool = False):
    """J2 and its gradient ``[dJ/d(controller params)..., dJ/dKp]``.

    ``dKp_ctrl``: the controller's last derivative is already with respect to Kp (the
    full-order controller depends on Kp through A); its plant part is added here.
    Raises :class:`~replicate.core.h2.UnstableError` for an unstable loop.
    """
    P = model.plant(Kp)
    cl = closed_loop(P, ctrl.Ac, ctrl.Bc, ctrl.Cc)
    J, gA, gB, gC = h2_norm_and_gradient(cl.A, cl.B, cl.C)
    N = P.A.shape[0]
    p = ctrl.dAc.shape[0]
    g = np.zeros(p + (0 if dKp_ctrl else 1))
    gA11, gA12, gA21, gA22 = gA[:N, :N], gA[:N, N:], gA[N:, :N], gA[N:, N:]
    gB2 = gB[N:]
    gC2 = gC[:, N:]
    for i in range(p):
        dAc, dBc, dCc = ctrl.dAc[i], ctrl.dBc[i], ctrl.dCc[i]
        g[i] = (np.sum(gA12 * (-P.B2 @ dCc)) + np.sum(gA21 * (dBc @ P.C2)) + np.sum(gA22 * dAc)
                + np.sum(gB2 * (dBc @ P.D21)) + np.sum(gC2 * (-P.D12 @ dCc)))
    gKp = np.sum(gA11 * model.dA_dKp)
    dC1 = getattr(model, "dC1_dKp", None)
    if dC1 is not None:
        gKp += np.sum(gC[:, :N] * dC1)
    dB1 = getattr(model, "dB1_dKp", None)
    if dB1 is not None:
        gKp += np.sum(gB[:N] * dB1)
    if dKp_ctrl:
        g[-1] += gKp
    else:
        g[-1] = gKp
    return J, g


# ---------------------------------------------------------------- Ritz (Sec. 5.2)

def _ritz_j2(model, x):
    """:func:`ritz_objective`'s ``fun_grad`` (:class:`~replicate.core.j2opt.Infeasible` unless a, Kp > 0 and the
    loop is stable)."""
    h, a, Kp = x[:-2], x[-2], x[-1]
    if a <= 0 or Kp <= 0:
        raise Infeasible("a and Kp must be positive")
    with infeasible_on(UnstableError):
        return j2_and_gradient(model, Kp, ritz(a, h))


def ritz_objective(model, x):
    """J2 and gradient for ``x = [h_1..h_n, a, Kp]`` (Sec. 5.2 design variables; PENALTY, 0
    at an infeasible point)."""
    return j2opt.evaluate(partial(_ritz_j2, model), x, PENALTY)


def _ritz_constraints(x, omega, margin):
    """``(1 + w^2) Re g(j w) >= margin`` on the grid [1/s]: condition 2 of Definition 1,
    scaled so the high-frequency end tends to condition 3 (``w^2 Re g > 0``) instead of
    to zero (an absolute margin would pin the design at the top of the grid)."""
    h, a = x[:-2], x[-2]
    g, dg = ritz_freq(max(a, 1e-12), h, omega)
    s = 1.0 + omega ** 2
    val = s * g.real - margin
    jac = np.zeros((omega.size, x.size))
    jac[:, :-1] = (s[:, None] * dg.real.T)
    return val, jac


def _ritz_violations(x, verify):
    """Frequencies of the local minima of Re g on the verification grid where Re g <= 0."""
    g, _ = ritz_freq(x[-2], x[:-2], verify)
    re = g.real
    idx = [k for k in range(1, re.size - 1) if re[k] <= re[k - 1] and re[k] <= re[k + 1] and re[k] <= 0]
    return verify[idx]


def optimize_ritz(model, x0, omega, *, margin=1e-6, ftol=1e-10, maxiter=400, verify=None, rounds=6,
                  callback=None) -> OptResult:
    """Minimize J2 over ``x = [h_1..h_n, a, Kp]`` subject to ``(1 + w_k^2) Re g(j w_k) >= margin`` on the
    grid ``omega`` (Sec. 5.2), a > 0 and Kp > 0, by SLSQP with the adjoint gradient; the
    exchange method (:func:`~replicate.core.j2opt.exchange`, at most ``rounds`` solves) adds
    the frequencies where ``Re g <= 0`` on the ``verify`` grid. J2 of the result: :func:`j2`.

    The start must be SPR on the grid (the paper's warm start: the order-(n-1) optimum
    with h_n = 1e-14 is).
    """
    omega = np.asarray(omega, dtype=float)
    if omega.size == 0:
        raise DesignError("frequency grid is empty")
    x0 = np.asarray(x0, dtype=float)
    n = x0.size - 2
    ritz(x0[-2], x0[:-2])  # validates order and a
    verify = np.logspace(-4, 7, 2201) if verify is None else np.asarray(verify, dtype=float)
    bounds = [(None, None)] * n + [(1e-3, 1e4), (1e-4, 1e4)]

    def solve(x, grid):
        c = j2opt.cache_last(lambda x: _ritz_constraints(x, grid, margin))
        cons = [{"type": "ineq", "fun": lambda x: c(x)[0], "jac": lambda x: c(x)[1]}]
        return j2opt.minimize(j2opt.Objective(partial(_ritz_j2, model), failure=PENALTY), x, constraints=cons,
                              bounds=bounds, ftol=ftol, maxiter=maxiter, callback=callback)

    runs, grid, bad = j2opt.exchange(solve, lambda x: _ritz_violations(x, verify), x0, omega, rounds=rounds,
                                     neighbours=(0.98, 1.02))
    last = runs[-1]
    x = last.x
    J = j2(model, x[-1], ritz(x[-2], x[:-2]))
    ok = last.success and np.isfinite(J) and J < PENALTY and bad.size == 0
    msg = last.message + f" (exchange rounds: {len(runs)}, grid {grid.size} points)"
    if bad.size:
        msg += f"; Re g <= 0 remains near {bad[0]:.4g} rad/s"
    return OptResult(x=x, J2=float(J), n_iter=sum(r.n_iter for r in runs), n_eval=sum(r.n_eval for r in runs),
                     success=bool(ok), message=msg)


def order_evolution(model, start, omega, n_max=5, **kw) -> list[OptResult]:
    """Sec. 5.2: optimize n = 1, then warm-start order n + 1 from the order-n optimum with
    h_(n+1) = 1e-14. ``start`` = [h_1, a, Kp] for n = 1."""
    out = []
    x = np.asarray(start, dtype=float)
    for n in range(1, n_max + 1):
        if n > 1:
            x = np.concatenate([out[-1].x[:-2], [1e-14], out[-1].x[-2:]])
        out.append(optimize_ritz(model, x, omega, **kw))
    return out


# ---------------------------------------------------------------- third order (Sec. 5.1)

def _md_j2(model, x):
    """:func:`md_objective`'s ``fun_grad``."""
    if md_feasible(*x[:6]) or x[6] <= 0:
        raise Infeasible("outside the Sec. 5.1 SPR set")
    # a Lyapunov equation with eigenvalue pairs summing to ~0 (a nearly unstable trial loop)
    # is an infeasible trial point, not a result
    with infeasible_on(UnstableError, RuntimeWarning, warnings_as_errors=RuntimeWarning):
        return j2_and_gradient(model, x[6], marquez_damaren(*x[:6]))


def md_objective(model, x):
    """J2 and gradient for ``x = [a, b, c, k1, k2, k3, Kp]`` (Sec. 5.1 design variables;
    PENALTY, 0 at an infeasible point)."""
    return j2opt.evaluate(partial(_md_j2, model), x, PENALTY)


def optimize_md(model, x0, *, margin=1e-6, rel_margin=1e-2, ftol=1e-10, maxiter=400, callback=None) -> OptResult:
    """Minimize J2 subject to the Sec. 5.1 constraints (Hurwitz cubic: a, c > 0, ab - c > 0;
    k1 >= 0, k2 + 2 sqrt(k1 k3) > 0, k3 > 0, Kp > 0) by SLSQP with the adjoint gradient.
    The strict inequalities get the relative margin ``rel_margin`` (a design on the
    boundary is only weakly SPR and has no KYP certificate)."""
    x0 = np.asarray(x0, dtype=float)
    if x0.size != 7:
        raise DesignError(f"third-order design needs 7 variables [a, b, c, k1, k2, k3, Kp], got {x0.size}")
    msg = md_feasible(*x0[:6])
    if msg:
        raise DesignError(msg)

    # relative margins (the variables span many decades): ab - c >= delta ab and
    # k2 + 2 (1 - delta) sqrt(k1 k3) >= 0, so the optimum stays strictly inside the SPR set
    delta = rel_margin

    def cfun(x):
        a, b, c, k1, k2, k3, Kp = x
        return np.array([(1 - delta) * a * b - c, k2 + 2 * (1 - delta) * np.sqrt(max(k1 * k3, 0.0))])

    def cjac(x):
        a, b, c, k1, k2, k3, Kp = x
        s = np.sqrt(max(k1 * k3, 1e-300))
        q = 1 - delta
        return np.array([[q * b, q * a, -1, 0, 0, 0, 0], [0, 0, 0, q * k3 / s, 1, q * k1 / s, 0]])

    bounds = [(margin, None), (margin, None), (margin, None), (0.0, None), (None, None), (margin, None),
              (1e-4, 1e4)]
    # the variables span ~12 decades (k3 ~ a^3 h): optimize y = x / s with s = |x0|
    sc = np.where(np.abs(x0) > 0, np.abs(x0), 1.0)

    def fy(y):
        J, g = _md_j2(model, y * sc)
        return J, g * sc

    cy = [{"type": "ineq", "fun": lambda y: cfun(y * sc), "jac": lambda y: cjac(y * sc) * sc[None, :]}]
    by = [(None if lo is None else lo / s_, None if hi is None else hi / s_) for (lo, hi), s_ in zip(bounds, sc)]
    r = j2opt.minimize(j2opt.Objective(fy, failure=PENALTY), x0 / sc, constraints=cy, bounds=by, ftol=ftol,
                       maxiter=maxiter, callback=callback)
    return replace(r, x=r.x * sc, J2=float("inf") if r.J2 >= PENALTY else r.J2)


# ---------------------------------------------------------------- full order (Sec. 5.3)

def full_controller(model, x):
    """Controller of eq. (7) for ``x = [log q (N), log r, log qc (N), log Kp]``."""
    N = model.n_states
    v = np.exp(np.asarray(x, dtype=float))
    Kp = v[-1]
    P = model.plant(Kp)
    return Kp, full_order(P.A, P.B2, v[:N], v[N], v[N + 1:2 * N + 1], model.dA_dKp)


def _full_j2(model, x):
    """:func:`full_objective`'s ``fun_grad``."""
    # an ill-posed Riccati equation (Hamiltonian eigenvalues near the jw axis) is an
    # infeasible trial point, not a result
    with infeasible_on(UnstableError, np.linalg.LinAlgError, ValueError, RuntimeWarning,
                       warnings_as_errors=RuntimeWarning):
        Kp, ctrl = full_controller(model, x)
        J, g = j2_and_gradient(model, Kp, ctrl, dKp_ctrl=True)
    return J, g * np.exp(x)


def full_objective(model, x):
    """J2 and gradient with respect to ``x = [log q, log r, log qc, log Kp]`` (Sec. 5.3
    design variables diag(Q), r, diag(Qc), Kp; positivity by the log map; PENALTY, 0 at an
    infeasible point)."""
    return j2opt.evaluate(partial(_full_j2, model), x, PENALTY)


def optimize_full(model, x0, *, ftol=1e-10, maxiter=400, bound=12.0, callback=None) -> OptResult:
    """Minimize J2 over the full-order parameterization (Sec. 5.3). The constraints of the
    paper (positive diagonals, r > 0, Kp > 0) hold by the log map; L-BFGS-B with the
    adjoint gradient, log variables bounded to +-``bound``. J2 of the result: :func:`j2`."""
    x0 = np.asarray(x0, dtype=float)
    N = model.n_states
    if x0.size != 2 * N + 2:
        raise DesignError(f"full-order design needs {2 * N + 2} variables, got {x0.size}")
    r = j2opt.minimize(j2opt.Objective(partial(_full_j2, model), failure=PENALTY), x0, method="L-BFGS-B",
                       bounds=[(-bound, bound)] * x0.size, ftol=ftol, gtol=1e-9, maxiter=maxiter, callback=callback)
    Kp, ctrl = full_controller(model, r.x)
    J = j2(model, Kp, ctrl)
    return replace(r, J2=float(J), success=bool(r.success and np.isfinite(J)))


def lqg_J2(M, Kp):
    """J2 and ``(Ac, Bc, Cc)`` of the unconstrained H2-optimal (LQG) controller of the plant
    with the Kp loop closed (Sec. 4; result ``h2_optimal``)."""
    G = M.plant(Kp)
    Ac, Bc, Cc = h2_optimal_controller(G)
    cl = closed_loop(G, Ac, Bc, Cc)
    return h2_norm(cl.A, cl.B, cl.C), (Ac, Bc, Cc)


def ritz_spr_slack(x, margin, omega=None) -> float:
    """min over the verification grid of ``(1 + w^2) Re g(jw) - margin`` (negative between
    the optimizer's grid points counts as binding)."""
    omega = np.logspace(-4, 7, 2201) if omega is None else omega
    val, _ = _ritz_constraints(np.asarray(x, dtype=float), omega, margin)
    return float(np.min(val))


def md_spr_slack(x, rel_margin=1e-2) -> float:
    """Smallest relative slack of the Sec. 5.1 SPR constraints at ``x = [a, b, c, k1, k2, k3, Kp]``:
    ``((1 - d) a b - c) / (a b)`` and ``(k2 + 2 (1 - d) sqrt(k1 k3)) / (|k2| + 2 sqrt(k1 k3))``."""
    a, b, c, k1, k2, k3, _ = x
    q = 1 - rel_margin
    s = 2 * np.sqrt(max(k1 * k3, 0.0))
    return float(min((q * a * b - c) / (a * b), (k2 + q * s) / max(abs(k2) + s, 1e-300)))


#: the bounds [N/m] of the Kp search of the unconstrained H2 optimum
LQG_KP_BOUNDS = (1e-2, 1e3)


def lqg_optimum(M):
    """The unconstrained H2 optimum with Kp searched too (Sec. 4; the lower bound of every SPR
    design under ``M``'s weights): bounded scalar search of :func:`lqg_J2` over log Kp in
    :data:`LQG_KP_BOUNDS`; ``(J2, Kp, (Ac, Bc, Cc), scipy result)``."""
    from scipy.optimize import minimize_scalar

    res = minimize_scalar(lambda lk: lqg_J2(M, np.exp(lk))[0], bounds=tuple(np.log(LQG_KP_BOUNDS)),
                          method="bounded", options={"xatol": 1e-8})
    Kp = float(np.exp(res.x))
    J, ctrl = lqg_J2(M, Kp)
    return float(J), Kp, ctrl, res

