"""J2 of eq. (4) with exact (adjoint) gradients for the three SISO parameterizations of
Forbes & Damaren 2011, Sec. 5, and the SQP optimizers of Secs. 5.1-5.3.

The objective is ``J2 = sqrt(tr B_zw^T P B_zw)``, ``P A_zw + A_zw^T P = -C_zw^T C_zw``
(Sec. 4). Its gradient comes from one extra (controllability) Lyapunov equation
(:func:`replicate.core.h2.h2_norm_and_gradient`) chained through the controller
derivatives of :mod:`replicate.forbes2011.controllers`; the paper used finite
differences.

Public functions (stable; :mod:`replicate.forbes2011.twolink` may import them):
:func:`j2`, :func:`j2_and_gradient`, :func:`ritz_objective`, :func:`md_objective`,
:func:`full_objective`, :func:`optimize_ritz`, :func:`optimize_md`, :func:`optimize_full`,
:func:`order_evolution`, :class:`Design`.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from replicate.core.h2 import UnstableError, closed_loop, h2_norm, h2_norm_and_gradient, h2_optimal_controller
from replicate.forbes2011.controllers import (Controller, DesignError, full_order, marquez_damaren, md_feasible,
                                              ritz, ritz_freq)

__all__ = ["lqg_J2", "ritz_spr_slack", "md_spr_slack", "Design", "j2", "j2_and_gradient", "ritz_objective", "md_objective", "full_objective",
           "optimize_ritz", "optimize_md", "optimize_full", "order_evolution", "PENALTY"]

#: J2 returned for an unstable trial point (SLSQP then backtracks)
PENALTY = 1e6


@dataclass(frozen=True)
class Design:
    """An optimized design: kind ('ritz' | 'md' | 'full'), parameter vector x (the
    design variables as printed: h..., a, Kp / a, b, c, k1, k2, k3, Kp / log q, log r,
    log qc, log Kp), J2, and the optimizer's report."""

    kind: str
    x: np.ndarray
    J2: float
    success: bool
    message: str
    nit: int = 0
    nfev: int = 0
    njev: int = 0
    extra: dict = field(default_factory=dict)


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

def ritz_objective(model, x):
    """J2 and gradient for ``x = [h_1..h_n, a, Kp]`` (Sec. 5.2 design variables)."""
    x = np.asarray(x, dtype=float)
    h, a, Kp = x[:-2], x[-2], x[-1]
    if a <= 0 or Kp <= 0:
        return PENALTY, np.zeros_like(x)
    try:
        return j2_and_gradient(model, Kp, ritz(a, h))
    except UnstableError:
        return PENALTY, np.zeros_like(x)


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


def _slsqp(fun_grad, x0, cons, bounds, ftol, maxiter, callback=None):
    from scipy.optimize import minimize

    cache = {}

    def f(x):
        k = x.tobytes()
        if k not in cache:
            cache.clear()
            cache[k] = fun_grad(x)
        return cache[k]

    res = minimize(lambda x: f(x)[0], x0, jac=lambda x: f(x)[1], method="SLSQP", constraints=cons,
                   bounds=bounds, options={"ftol": ftol, "maxiter": maxiter}, callback=callback)
    return res


def _ritz_violations(x, verify):
    """Frequencies of the local minima of Re g on the verification grid where Re g <= 0."""
    g, _ = ritz_freq(x[-2], x[:-2], verify)
    re = g.real
    idx = [k for k in range(1, re.size - 1) if re[k] <= re[k - 1] and re[k] <= re[k + 1] and re[k] <= 0]
    return verify[idx]


def optimize_ritz(model, x0, omega, *, margin=1e-6, ftol=1e-10, maxiter=400, verify=None, rounds=6,
                  callback=None) -> Design:
    """Minimize J2 over ``x = [h_1..h_n, a, Kp]`` subject to ``(1 + w_k^2) Re g(j w_k) >= margin`` on the
    grid ``omega`` (Sec. 5.2), a > 0 and Kp > 0, by SLSQP with the adjoint gradient.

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
    grid = np.sort(omega)
    nit = nfev = njev = 0
    x = x0
    for rnd in range(rounds):
        g_ = grid.copy()
        ccache = {}

        def cval(x, g_=g_, ccache=ccache):
            k = x.tobytes()
            if k not in ccache:
                ccache.clear()
                ccache[k] = _ritz_constraints(x, g_, margin)
            return ccache[k]

        cons = [{"type": "ineq", "fun": lambda x: cval(x)[0], "jac": lambda x: cval(x)[1]}]
        res = _slsqp(lambda x: ritz_objective(model, x), x, cons, bounds, ftol, maxiter, callback)
        nit, nfev, njev = nit + int(res.nit), nfev + int(res.nfev), njev + int(res.njev)
        x = res.x
        bad = _ritz_violations(x, verify)
        if bad.size == 0:
            break
        # exchange step: add the violating frequencies (and neighbours) to the grid, resolve
        grid = np.unique(np.concatenate([grid, bad, bad * 0.98, bad * 1.02]))
    J = j2(model, x[-1], ritz(x[-2], x[:-2]))
    ok = bool(res.success) and np.isfinite(J) and J < PENALTY and bad.size == 0
    msg = str(res.message) + (f" (exchange rounds: {rnd + 1}, grid {grid.size} points)")
    if bad.size:
        msg += f"; Re g <= 0 remains near {bad[0]:.4g} rad/s"
    return Design("ritz", x, float(J), ok, msg, nit, nfev, njev, {"grid": grid.size})


def order_evolution(model, start, omega, n_max=5, **kw) -> list[Design]:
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

def md_objective(model, x):
    """J2 and gradient for ``x = [a, b, c, k1, k2, k3, Kp]`` (Sec. 5.1 design variables)."""
    import warnings

    x = np.asarray(x, dtype=float)
    if md_feasible(*x[:6]) or x[6] <= 0:
        return PENALTY, np.zeros_like(x)
    try:
        with warnings.catch_warnings():
            # a Lyapunov equation with eigenvalue pairs summing to ~0 (a nearly unstable
            # trial loop) is an infeasible trial point, not a result
            warnings.simplefilter("error", RuntimeWarning)
            return j2_and_gradient(model, x[6], marquez_damaren(*x[:6]))
    except (UnstableError, RuntimeWarning):
        return PENALTY, np.zeros_like(x)


def optimize_md(model, x0, *, margin=1e-6, rel_margin=1e-2, ftol=1e-10, maxiter=400, callback=None) -> Design:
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
        J, g = md_objective(model, y * sc)
        return J, g * sc

    cy = [{"type": "ineq", "fun": lambda y: cfun(y * sc), "jac": lambda y: cjac(y * sc) * sc[None, :]}]
    by = [(None if lo is None else lo / s_, None if hi is None else hi / s_) for (lo, hi), s_ in zip(bounds, sc)]
    res = _slsqp(fy, x0 / sc, cy, by, ftol, maxiter, callback)
    x = res.x * sc
    J = md_objective(model, x)[0]
    J = float("inf") if J >= PENALTY else J
    ok = bool(res.success) and np.isfinite(J) and J < PENALTY
    return Design("md", x, float(J), ok, str(res.message), int(res.nit), int(res.nfev), int(res.njev))


# ---------------------------------------------------------------- full order (Sec. 5.3)

def full_controller(model, x):
    """Controller of eq. (7) for ``x = [log q (N), log r, log qc (N), log Kp]``."""
    N = model.n_states
    v = np.exp(np.asarray(x, dtype=float))
    Kp = v[-1]
    P = model.plant(Kp)
    return Kp, full_order(P.A, P.B2, v[:N], v[N], v[N + 1:2 * N + 1], model.dA_dKp)


def full_objective(model, x):
    """J2 and gradient with respect to ``x = [log q, log r, log qc, log Kp]`` (Sec. 5.3
    design variables diag(Q), r, diag(Qc), Kp; positivity by the log map)."""
    import warnings

    x = np.asarray(x, dtype=float)
    try:
        with warnings.catch_warnings():
            # an ill-posed Riccati equation (Hamiltonian eigenvalues near the jw axis) is
            # an infeasible trial point, not a result
            warnings.simplefilter("error", RuntimeWarning)
            Kp, ctrl = full_controller(model, x)
            J, g = j2_and_gradient(model, Kp, ctrl, dKp_ctrl=True)
    except (UnstableError, np.linalg.LinAlgError, ValueError, RuntimeWarning):
        return PENALTY, np.zeros_like(x)
    return J, g * np.exp(x)


def optimize_full(model, x0, *, ftol=1e-10, maxiter=400, bound=12.0, callback=None) -> Design:
    """Minimize J2 over the full-order parameterization (Sec. 5.3). The constraints of the
    paper (positive diagonals, r > 0, Kp > 0) hold by the log map; BFGS-B with the
    adjoint gradient, log variables bounded to +-``bound``."""
    from scipy.optimize import minimize

    x0 = np.asarray(x0, dtype=float)
    N = model.n_states
    if x0.size != 2 * N + 2:
        raise DesignError(f"full-order design needs {2 * N + 2} variables, got {x0.size}")
    res = minimize(lambda x: full_objective(model, x), x0, jac=True, method="L-BFGS-B",
                   bounds=[(-bound, bound)] * x0.size, options={"ftol": ftol, "gtol": 1e-9, "maxiter": maxiter},
                   callback=callback)
    x = res.x
    Kp, ctrl = full_controller(model, x)
    J = j2(model, Kp, ctrl)
    ok = bool(res.success) and np.isfinite(J)
    return Design("full", x, float(J), ok, str(res.message), int(res.nit), int(res.nfev), int(res.nfev))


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
