"""One J2 optimizer framework: minimize the closed-loop H2 norm over controller design
variables (Forbes & Damaren 2011, Sec. 4: J2 of eq. (4), "minimized using sequential
quadratic programming"; here SciPy SLSQP or L-BFGS-B with adjoint gradients).

Every controller design of the project that minimizes J2 runs through this module: the
single-link designs (Sec. 5.1 third order, Sec. 5.2 Ritz, Sec. 5.3 full order and the search
over every full-order SPR controller: :mod:`replicate.forbes2011.optimize`,
:mod:`replicate.forbes2011.embedding`) and the two-link designs (Sec. 6: the callers of
:func:`minimize_j2` in :mod:`replicate.forbes2011.twolink`).

The pieces:

* :class:`Objective` -- ``J2(x)`` and ``dJ2/dx`` of a function ``fun_grad(x) -> (J2, grad)``,
  cached at the last point (SciPy asks for a value and a gradient at the same x), counted
  (``n_eval``), with a finite *failure value* at infeasible trial points (``fun_grad`` raises
  :class:`Infeasible`; SLSQP and L-BFGS-B then backtrack) and the best point it visited.
* :func:`infeasible_on` -- turns the errors (and warnings) that mark an infeasible trial point
  (an unstable loop, an ill-posed Riccati or Lyapunov equation) into :class:`Infeasible`.
* :func:`closed_loop_j2` -- ``fun_grad`` of a parameterization ``build(x) -> (GeneralizedPlant,
  Ac, Bc, Cc)``: the balanced H2 norm and its adjoint gradient with respect to the closed-loop
  matrices (:func:`replicate.core.h2.h2_balanced_and_gradient`), contracted with analytic
  partial derivatives or forward differences of the closed-loop matrices in x (no Lyapunov
  solve per component).
* :func:`minimize` -- the driver: SLSQP (constraints, bounds) or L-BFGS-B (bounds), optional
  scaling by the start's J2, one restart when SLSQP's QP subproblem breaks down, acceptance of
  a stationary point a line search could not leave, and the "keep the best point visited"
  rule (``keep_best``: the start against the end point, or every point evaluated); returns
  an :class:`OptResult` ``(x, J2, n_iter, n_eval, success, message)``.
* :func:`exchange` -- the exchange method for a constraint imposed at every frequency (SPR,
  Definition 1) but posed on a finite grid: solve, add the frequencies where a dense sweep
  finds it violated, solve again from the last point.
* :func:`minimize_j2` -- the two-link entry point: :func:`closed_loop_j2` + :func:`minimize`
  with the start's scaling, the restart and the stationarity rule.

Why in ``core``: nothing here belongs to one paper. It takes any J2 as a function of design
variables, or any closed-loop parameterization, and drives SciPy's optimizers; it sits beside
:mod:`replicate.core.h2`, whose norms and gradients it drives. What is paper-specific -- the
parameterizations, their SPR constraints and violation sweeps, the failure value each design
family was computed with -- stays in the paper packages and is passed in.
"""
from __future__ import annotations

import warnings as _warnings
from contextlib import contextmanager
from dataclasses import dataclass

import numpy as np

from replicate.core.h2 import UnstableError, closed_loop, h2_balanced_and_gradient
from replicate.errors import DesignError

__all__ = ["Infeasible", "InfeasibleStart", "infeasible_on", "evaluate", "cache_last", "Objective",
           "closed_loop_j2", "closed_loop_objective", "OptResult", "minimize", "exchange", "minimize_j2",
           "FAILURE", "FD_STEP", "TRIAL_ERRORS"]

#: default failure value: the J2 an infeasible trial point gets (finite, so SLSQP and L-BFGS-B
#: backtrack; far above the J2 of any stabilizing design of the two-link arm)
FAILURE = 1e8
#: relative forward-difference step of :func:`closed_loop_j2` (times max(1, |x_i|))
FD_STEP = 1e-7
#: what marks an infeasible trial point of :func:`closed_loop_j2`: an unstable loop, a singular
#: or ill-posed linear-algebra problem (SciPy's Riccati and Lyapunov solvers raise ValueError and
#: LinAlgError there, and warn first), an invalid design (:class:`replicate.errors.DesignError`,
#: which both papers' parameterizations raise)
TRIAL_ERRORS = (UnstableError, DesignError, np.linalg.LinAlgError, ValueError, RuntimeWarning)
#: gtol of the L-BFGS-B finish of :func:`minimize` (``restart`` without constraints)
_FINISH_GTOL = 1e-9


class Infeasible(Exception):
    """Raised by a ``fun_grad`` at a trial point where J2 is not defined (an unstable loop, a
    design outside its set); :class:`Objective` returns its failure value there."""


class InfeasibleStart(DesignError):
    """The starting design of :func:`minimize` (with ``scale_by_start``) has no finite J2."""


@contextmanager
def infeasible_on(*errors, warnings_as_errors=None):
    """Inside the block, ``errors`` mark an infeasible trial point: re-raised as
    :class:`Infeasible`. ``warnings_as_errors``: a warning category raised as an error inside
    the block (e.g. ``RuntimeWarning``: a Lyapunov equation with eigenvalue pairs summing to ~0
    warns before it returns garbage); list it in ``errors`` too to mark it infeasible."""
    try:
        if warnings_as_errors is None:
            yield
        else:
            with _warnings.catch_warnings():
                _warnings.simplefilter("error", warnings_as_errors)
                yield
    except errors as exc:
        raise Infeasible(str(exc)) from None


def evaluate(fun_grad, x, failure=FAILURE):
    """``fun_grad(x)``, or ``(failure, 0)`` where it raises :class:`Infeasible` (uncached)."""
    x = np.asarray(x, dtype=float)
    try:
        return fun_grad(x)
    except Infeasible:
        return failure, np.zeros_like(x)


def cache_last(f):
    """``f(x)`` remembered at the last point only (SLSQP asks for a constraint's value and its
    Jacobian at the same x)."""
    last = {}

    def g(x):
        if "x" not in last or not np.array_equal(x, last["x"]):
            last["v"] = f(x)
            last["x"] = np.array(x, dtype=float)
        return last["v"]
    return g


class Objective:
    """J2(x) and dJ2/dx of ``fun_grad(x) -> (J2, grad)`` for the optimizers.

    Parameters
    ----------
    fun_grad : callable
        ``x -> (J2, dJ2/dx)``; raises :class:`Infeasible` at a point without a finite J2.
    failure : float
        J2 returned at such a point (gradient 0).

    Attributes
    ----------
    n_eval : int
        Points evaluated (a repeated point is served from the cache).
    best_x, best_J : numpy.ndarray or None, float
        The lowest J2 below ``failure`` evaluated so far and its point.
    """

    def __init__(self, fun_grad, *, failure: float = FAILURE):
        self.fun_grad = fun_grad
        self.failure = failure
        self.n_eval = 0
        self.best_x, self.best_J = None, np.inf
        self._x = None
        self._val = None

    def value_and_grad(self, x):
        """``(J2, dJ2/dx)`` at ``x`` (cached at the last point)."""
        x = np.asarray(x, dtype=float)
        if self._x is not None and np.array_equal(x, self._x):
            return self._val
        self.n_eval += 1
        out = evaluate(self.fun_grad, x, self.failure)
        if out[0] < self.failure and out[0] < self.best_J:
            self.best_x, self.best_J = x.copy(), out[0]
        self._x, self._val = x.copy(), out
        return out

    def value(self, x):
        """J2 at ``x``."""
        return self.value_and_grad(x)[0]

    def grad(self, x):
        """dJ2/dx at ``x``."""
        return self.value_and_grad(x)[1]


def closed_loop_j2(build, *, partial_grad=None, fd_step: float = FD_STEP):
    """``fun_grad`` of a controller parameterization for :class:`Objective`.

    Parameters
    ----------
    build : callable
        ``x -> (GeneralizedPlant, Ac, Bc, Cc)``: the plant of eq. (4) and the controller, which
        acts as ``u = -G y`` (:func:`replicate.core.h2.closed_loop`).
    partial_grad : callable, optional
        ``(x, cl, gA, gB, gC) -> (indices, gradient)``: the components of dJ2/dx known
        analytically, from the closed loop ``cl`` and the adjoint gradients ``gA, gB, gC`` of
        J2 with respect to its matrices; the others by forward differences of the closed-loop
        matrices (step ``fd_step * max(1, |x_i|)``; backward where the forward point is invalid).

    Returns
    -------
    callable
        ``x -> (J2, dJ2/dx)``; J2 is the balanced H2 norm
        (:func:`replicate.core.h2.h2_balanced_and_gradient`). Raises :class:`Infeasible` where
        ``build`` or the norm fails (:data:`TRIAL_ERRORS`, every warning as an error) or J2 or
        its gradient is not finite and positive.
    """
    def cl_of(x):
        P, Ac, Bc, Cc = build(x)
        return closed_loop(P, Ac, Bc, Cc)

    def fun_grad(x):
        with infeasible_on(*TRIAL_ERRORS, warnings_as_errors=Warning):
            cl = cl_of(x)
            J, gA, gB, gC = h2_balanced_and_gradient(cl.A, cl.B, cl.C)
        if not (np.isfinite(J) and J > 0 and np.all(np.isfinite(gA))):
            raise Infeasible(f"J2 = {J} or its gradient is not finite and positive")
        g = np.zeros_like(x)
        fd = range(x.size)
        if partial_grad is not None:
            idx, gi = partial_grad(x, cl, gA, gB, gC)
            g[idx] = gi
            fd = sorted(set(range(x.size)) - set(np.atleast_1d(idx).tolist()))
        for i in fd:
            hstep = fd_step * max(1.0, abs(x[i]))
            xp = x.copy()
            xp[i] += hstep
            try:
                clp = cl_of(xp)
            except (DesignError, np.linalg.LinAlgError, ValueError):
                xp[i] = x[i] - hstep
                clp = cl_of(xp)
                hstep = -hstep
            g[i] = (np.sum(gA * (clp.A - cl.A)) + np.sum(gB * (clp.B - cl.B))
                    + np.sum(gC * (clp.C - cl.C))) / hstep
        return float(J), g
    return fun_grad


def closed_loop_objective(build, *, partial_grad=None, fd_step: float = FD_STEP,
                          failure: float = FAILURE) -> Objective:
    """:class:`Objective` of :func:`closed_loop_j2` (same arguments)."""
    return Objective(closed_loop_j2(build, partial_grad=partial_grad, fd_step=fd_step), failure=failure)


@dataclass(frozen=True)
class OptResult:
    """A minimization's outcome.

    Attributes
    ----------
    x : numpy.ndarray
        Design variables at the result (the parameterization's coordinates).
    J2 : float
        J2 at ``x`` [same unit as the objective; eq. (4) is dimensionless].
    n_iter : int
        Optimizer iterations, summed over its runs (restarts, exchange rounds).
    n_eval : int
        Objective evaluations, summed over its runs.
    success : bool
        The optimizer reported convergence (or the result was accepted: see the message) and
        J2 is below the failure value.
    message : str
        The optimizer's message and what the driver added.
    """

    x: np.ndarray
    J2: float
    n_iter: int
    n_eval: int
    success: bool
    message: str

    @property
    def nit(self) -> int:
        """``n_iter`` under SciPy's name."""
        return self.n_iter

    @property
    def nfev(self) -> int:
        """``n_eval`` under SciPy's name."""
        return self.n_eval


def minimize(objective: Objective, x0, *, method: str = "SLSQP", constraints=(), bounds=None, ftol: float = 1e-10,
             gtol: float | None = None, maxiter: int = 500, callback=None, scale_by_start: bool = False,
             restart: bool = False, stationary: float | None = None, keep_best: str | None = None) -> OptResult:
    """Minimize ``objective`` from ``x0`` with SciPy's ``method`` ("SLSQP" or "L-BFGS-B").

    Parameters
    ----------
    objective : Objective
        J2 and its gradient (its failure value marks infeasible points).
    x0 : array_like
        Start.
    constraints : sequence of dict
        SciPy constraint dicts (``type``, ``fun``, ``jac``), SLSQP only.
    bounds : sequence of (float or None, float or None), optional
        Bounds of each variable.
    ftol, gtol, maxiter, callback
        SciPy's options (``gtol``: L-BFGS-B only; omitted when None).
    scale_by_start : bool
        Minimize ``J2 / J2(x0)`` (the problem starts at 1 whatever the weights; SLSQP's ftol
        is absolute). :class:`InfeasibleStart` when ``J2(x0)`` is the failure value.
    restart : bool
        When the run fails at a feasible point (SLSQP's QP subproblem can break down on badly
        scaled problems: "rank-deficient ... HFTI"), run once more from there: SLSQP again
        with constraints, L-BFGS-B (``gtol`` 1e-9) without.
    stationary : float, optional
        Without constraints, accept a failed run whose ``max |dJ2/dx| <= stationary * J2`` (a
        line search stopped by evaluation noise at a stationary point).
    keep_best : {None, "start", "visited"}
        The "keep the best point visited" rule. ``"start"``: the points are the start and the
        end point, each with J2 evaluated at it; the start is returned unless J2 of the end
        point is at or below J2(x0) (a run can end above its start: SLSQP after a failed line
        search, a failure value, NaN). With constraints the start must be feasible. ``"visited"``: every point the objective evaluated, line-search
        trials included (not with ``constraints``: SLSQP's trials may violate them; bounds
        hold at every point L-BFGS-B evaluates).

    Notes
    -----
    The returned ``J2`` is always J2 of the returned ``x``. After an abnormal L-BFGS-B stop (a
    failed line search) SciPy's ``fun`` is the last trial's value while ``x`` is the last
    iterate; an earlier version compared and reported that value, off by up to 2e-7 relative on
    the project's searches, and kept the start of the single-link full-order search under the
    weights "torque + rate noise" although the iterate lay below it (2.2934327 < 2.2934802).

    Returns
    -------
    OptResult
        ``n_eval`` is ``objective.n_eval`` (every evaluation of this objective, the start's
        included).
    """
    from scipy.optimize import minimize as scipy_minimize

    if keep_best not in (None, "start", "visited"):
        raise ValueError(f"keep_best must be None, 'start' or 'visited', got {keep_best!r}")
    if keep_best == "visited" and constraints:
        raise ValueError("keep_best='visited' needs a problem without constraints (SLSQP visits infeasible points)")
    x0 = np.asarray(x0, dtype=float)
    scale = 1.0
    if scale_by_start or keep_best == "start":
        J0 = objective.value(x0)
    if scale_by_start:
        if not np.isfinite(J0) or J0 >= objective.failure:
            raise InfeasibleStart("the starting design does not stabilize the linearized plant")
        scale = 1.0 / J0

    def fun(x):
        return objective.value(x) * scale

    def jac(x):
        return objective.grad(x) * scale

    def run(meth, x, g):
        opts = {"ftol": ftol, "maxiter": maxiter} if g is None else {"ftol": ftol, "gtol": g, "maxiter": maxiter}
        return scipy_minimize(fun, x, jac=jac, method=meth, constraints=list(constraints), bounds=bounds,
                              options=opts, callback=callback)

    res = run(method, x0, gtol)
    nit, msg = int(res.nit), str(res.message)
    if restart and not res.success and objective.value(res.x) < objective.failure:
        if constraints:
            res = run(method, res.x, gtol)
            msg += f"; restarted: {res.message}"
        else:
            res = run("L-BFGS-B", res.x, _FINISH_GTOL)
            msg += f"; L-BFGS-B: {res.message}"
        nit += int(res.nit)
    x = np.asarray(res.x)
    J = objective.value(x)
    ok = bool(res.success)
    if not ok and stationary is not None and J < objective.failure and not constraints:
        gmax = float(np.max(np.abs(objective.grad(x))))
        if gmax <= stationary * J:
            ok = True
            msg += f"; accepted: stationary (max |dJ/dx| = {gmax:.2e} <= {_short(stationary)} J)"
    if keep_best == "start" and not J <= J0:  # J = J2(x), evaluated here: never the solver's report
        x, J = x0, J0
        msg += "; the start kept (the end point is above it)"
    elif keep_best == "visited" and objective.best_J < J:
        x, J = objective.best_x.copy(), objective.best_J
        msg += "; the best point visited kept (below the end point)"
    return OptResult(x=x, J2=float(J), n_iter=nit, n_eval=objective.n_eval, success=bool(ok and J < objective.failure),
                     message=msg)


def _short(v: float) -> str:
    """``1e-4`` for 0.0001 (the message's notation)."""
    m, e = f"{v:.0e}".split("e")
    return f"{m}e{int(e)}"


def exchange(solve, violations, x0, grid, *, rounds: int, neighbours=(0.99, 1.01)):
    """The exchange method for a constraint that must hold at every frequency but is posed on
    a finite grid (the SPR conditions of Definition 1, Sec. 5.2).

    Parameters
    ----------
    solve : callable
        ``(x, grid) -> OptResult``: the problem with the constraint on ``grid`` [rad/s], from x.
    violations : callable
        ``x -> frequencies [rad/s]`` where a dense sweep finds the constraint violated.
    x0 : array_like
        Start of the first round; each further round starts from the last result.
    grid : array_like
        Initial constraint grid [rad/s].
    rounds : int
        Most solves.
    neighbours : (float, float)
        Factors: each violating frequency is added with its neighbours ``w * neighbours``.

    Returns
    -------
    runs : list of OptResult
        One per round (the last is the answer).
    grid : numpy.ndarray
        The final grid (including the frequencies added after the last round, if any).
    bad : numpy.ndarray
        Violations left at the last result (empty: the exchange settled).
    """
    grid = np.sort(np.asarray(grid, dtype=float))
    x, runs, bad = x0, [], np.array([])
    lo, hi = neighbours
    for _ in range(rounds):
        r = solve(x, grid)
        runs.append(r)
        x = r.x
        bad = violations(x)
        if bad.size == 0:
            break
        grid = np.unique(np.concatenate([grid, bad, bad * lo, bad * hi]))
    return runs, grid, bad


def minimize_j2(build, x0, *, constraints=(), bounds=None, ftol: float = 1e-10, maxiter: int = 500,
                partial_grad=None) -> OptResult:
    """Minimize J2 of a parameterization ``build`` (:func:`closed_loop_j2`) from ``x0`` with
    SLSQP (the SQP of Sec. 4) and adjoint gradients: ``J2 / J2(x0)``, one restart (SLSQP with
    ``constraints``, else an L-BFGS-B finish), and a stalled unconstrained run accepted where
    ``max |dJ2/dx| <= 1e-4 J2``.

    ``constraints`` are SciPy dicts (``type: ineq``, ``fun``, ``jac``), e.g. the linear
    frequency-domain SPR constraints of Sec. 5.2. Raises :class:`InfeasibleStart` when ``x0``
    does not stabilize the plant.
    """
    obj = closed_loop_objective(build, partial_grad=partial_grad)
    return minimize(obj, x0, method="SLSQP", constraints=constraints, bounds=bounds, ftol=ftol, maxiter=maxiter,
                    scale_by_start=True, restart=True, stationary=1e-4)
