"""SQP minimization of the closed-loop H2 norm over a controller parameterization
(Forbes & Damaren 2011, Sec. 4: SQP; here SciPy SLSQP with adjoint gradients).

A parameterization is a function ``build(x) -> (GeneralizedPlant, Ac, Bc, Cc)``. The
gradient of J2 is the adjoint (Gramian) gradient with respect to the closed-loop matrices
(:func:`replicate.core.h2.h2_norm_and_gradient`) contracted with forward differences of the
closed-loop matrices in x (cheap: no Lyapunov solve per component).
"""
from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np

# h2_balanced(_and_gradient) live in core.h2 (every paper's loops); importable from here too
from replicate.core.h2 import UnstableError, closed_loop, h2_balanced, h2_balanced_and_gradient
from replicate.forbes2011.twolink.designs import DesignError

__all__ = ["Objective", "OptResult", "minimize_j2", "h2_balanced", "h2_balanced_and_gradient"]


#: J2 returned where the loop is unstable or the design invalid (finite so SLSQP backtracks)
BIG = 1e8


class Objective:
    """J2(x) and dJ2/dx for a parameterization ``build``; caches the last point."""

    def __init__(self, build, fd_step: float = 1e-7, partial_grad=None):
        self.build = build
        #: optional ``partial_grad(x, cl, gA, gB, gC) -> (indices, gradient)``: analytic
        #: components; the remaining ones by forward differences of the closed-loop matrices
        self.partial_grad = partial_grad
        self.fd_step = fd_step
        self.n_eval = 0
        self._x = None
        self._val = None

    def _cl(self, x):
        P, Ac, Bc, Cc = self.build(x)
        return closed_loop(P, Ac, Bc, Cc)

    def value_and_grad(self, x):
        x = np.asarray(x, dtype=float)
        if self._x is not None and np.array_equal(x, self._x):
            return self._val
        self.n_eval += 1
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("error")
                cl = self._cl(x)
                J, gA, gB, gC = h2_balanced_and_gradient(cl.A, cl.B, cl.C)
            ok = np.isfinite(J) and J > 0 and np.all(np.isfinite(gA))
        except (UnstableError, DesignError, np.linalg.LinAlgError, ValueError, RuntimeWarning):
            ok = False
        if not ok:
            out = (BIG, np.zeros_like(x))
        else:
            g = np.zeros_like(x)
            fd = range(x.size)
            if self.partial_grad is not None:
                idx, gi = self.partial_grad(x, cl, gA, gB, gC)
                g[idx] = gi
                fd = sorted(set(range(x.size)) - set(np.atleast_1d(idx).tolist()))
            for i in fd:
                hstep = self.fd_step * max(1.0, abs(x[i]))
                xp = x.copy()
                xp[i] += hstep
                try:
                    clp = self._cl(xp)
                except (DesignError, np.linalg.LinAlgError, ValueError):
                    xp[i] = x[i] - hstep
                    clp = self._cl(xp)
                    hstep = -hstep
                g[i] = (np.sum(gA * (clp.A - cl.A)) + np.sum(gB * (clp.B - cl.B))
                        + np.sum(gC * (clp.C - cl.C))) / hstep
            out = (float(J), g)
        self._x, self._val = x.copy(), out
        return out

    def value(self, x):
        return self.value_and_grad(x)[0]

    def grad(self, x):
        return self.value_and_grad(x)[1]


@dataclass(frozen=True)
class OptResult:
    x: np.ndarray
    J2: float
    success: bool
    message: str
    nit: int
    nfev: int


def minimize_j2(build, x0, *, constraints=(), bounds=None, ftol=1e-10, maxiter=500, partial_grad=None) -> OptResult:
    """Minimize J2 over ``x`` with SLSQP (SQP, as in Sec. 4), adjoint gradients.

    ``constraints`` are SciPy dicts (``type: ineq``, ``fun``, ``jac``), e.g. the linear
    frequency-domain SPR constraints of Sec. 5.2.
    """
    from scipy.optimize import minimize

    obj = Objective(build, partial_grad=partial_grad)
    J0 = obj.value(x0)
    if not np.isfinite(J0) or J0 >= BIG:
        raise DesignError("the starting design does not stabilize the linearized plant")
    scale = 1.0 / J0
    fun = lambda x: obj.value(x) * scale  # noqa: E731
    jac = lambda x: obj.grad(x) * scale  # noqa: E731
    res = minimize(fun, np.asarray(x0, dtype=float), jac=jac, method="SLSQP", constraints=list(constraints),
                   bounds=bounds, options={"ftol": ftol, "maxiter": maxiter})
    nit, msg = int(res.nit), str(res.message)
    if not res.success and obj.value(res.x) < BIG:
        # SLSQP's QP subproblem can break down (e.g. "rank-deficient ... HFTI") on these badly
        # scaled problems: restart once from where it stopped; without constraints, finish with
        # L-BFGS-B (same objective and gradient)
        if constraints:
            res = minimize(fun, res.x, jac=jac, method="SLSQP", constraints=list(constraints), bounds=bounds,
                           options={"ftol": ftol, "maxiter": maxiter})
            msg += f"; restarted: {res.message}"
        else:
            res = minimize(fun, res.x, jac=jac, method="L-BFGS-B", bounds=bounds,
                           options={"ftol": ftol, "gtol": 1e-9, "maxiter": maxiter})
            msg += f"; L-BFGS-B: {res.message}"
        nit += int(res.nit)
    J = obj.value(res.x)
    ok = bool(res.success)
    if not ok and J < BIG and not constraints:
        # a line search stopped by evaluation noise at a stationary point: accept when the
        # gradient is below 1e-4 J per unit of each (log-scaled) coordinate
        gmax = float(np.max(np.abs(obj.grad(res.x))))
        if gmax <= 1e-4 * J:
            ok = True
            msg += f"; accepted: stationary (max |dJ/dx| = {gmax:.2e} <= 1e-4 J)"
    return OptResult(x=np.asarray(res.x), J2=float(J), success=ok and J < BIG,
                     message=msg, nit=nit, nfev=obj.n_eval)
