"""The J2 optimizer framework (replicate.core.j2opt) on a small problem: a mass-spring-damper
with a collocated rate sensor and a first-order SPR controller g(s) = k / (s + a)."""
import numpy as np
import pytest

from replicate.core import j2opt
from replicate.core.h2 import GeneralizedPlant, UnstableError, closed_loop, h2_norm_and_gradient

#: plant x = [q, q'], q'' = -4 q - 0.2 q' + w1 + u; z = [q, q', 0.3 u]; y = q' + 0.1 w2
PLANT = GeneralizedPlant(A=np.array([[0.0, 1.0], [-4.0, -0.2]]), B1=np.array([[0.0, 0.0], [1.0, 0.0]]),
                         B2=np.array([[0.0], [1.0]]), C1=np.array([[1.0, 0.0], [0.0, 1.0], [0.0, 0.0]]),
                         C2=np.array([[0.0, 1.0]]), D12=np.array([[0.0], [0.0], [0.3]]), D21=np.array([[0.0, 0.1]]))
#: start x = [log a, log k] (a = 1 1/s, k = 1)
X0 = np.zeros(2)


def controller(a, k):
    """``(Ac, Bc, Cc)`` of g(s) = k / (s + a)."""
    return np.array([[-a]]), np.array([[k]]), np.array([[1.0]])


def build(x):
    """The two-link call path's parameterization: ``x = [log a, log k] -> (plant, Ac, Bc, Cc)``."""
    return (PLANT,) + controller(*np.exp(x))


def j2_ak(a, k):
    """J2 (unbalanced norm) and its exact gradient in (log a, log k), chained by hand through
    dAc/d(log a) = -a and dBc/d(log k) = k; Infeasible for an unstable loop."""
    cl = closed_loop(PLANT, *controller(a, k))
    with j2opt.infeasible_on(UnstableError):
        J, gA, gB, _ = h2_norm_and_gradient(cl.A, cl.B, cl.C)
    return J, np.array([-a * gA[2, 2], k * (np.sum(gA[2:, :2] * PLANT.C2) + np.sum(gB[2:] * PLANT.D21))])


def fun_grad(x):
    """The single-link call path's ``fun_grad`` of ``x = [log a, log k]``."""
    return j2_ak(*np.exp(x))


def test_both_call_paths_agree():
    single = j2opt.minimize(j2opt.Objective(fun_grad), X0, ftol=1e-12, maxiter=200)
    double = j2opt.minimize_j2(build, X0, ftol=1e-12, maxiter=200)
    J0 = fun_grad(X0)[0]
    assert single.success and double.success
    assert single.J2 < 0.9 * J0  # the start is far from the optimum
    assert single.J2 == pytest.approx(double.J2, rel=1e-7)
    np.testing.assert_allclose(single.x, double.x, rtol=0, atol=1e-3)
    # the two gradients (exact adjoint; adjoint + forward differences of the matrices) agree
    np.testing.assert_allclose(j2opt.closed_loop_objective(build).grad(X0), fun_grad(X0)[1], rtol=1e-5)


def test_failure_value_at_an_unstable_point():
    def unstable(x):  # a = -1: the controller's pole in the right half-plane
        return (PLANT,) + controller(-1.0, np.exp(x[1]))

    for obj in (j2opt.closed_loop_objective(unstable, failure=123.0),
                j2opt.Objective(lambda x: j2_ak(-1.0, np.exp(x[1])), failure=123.0)):
        J, g = obj.value_and_grad(X0)
        assert J == 123.0 and g.shape == X0.shape and np.all(g == 0)
        assert obj.best_x is None  # a failure is never the best point
    assert j2opt.evaluate(lambda x: j2_ak(-1.0, 1.0), X0)[0] == j2opt.FAILURE
    with pytest.raises(UnstableError):  # outside infeasible_on an unstable loop is an error
        h2_norm_and_gradient(*(lambda cl: (cl.A, cl.B, cl.C))(closed_loop(*unstable(X0))))
    with pytest.raises(j2opt.InfeasibleStart, match="does not stabilize"):
        j2opt.minimize_j2(unstable, X0)


def test_objective_caches_the_last_point():
    calls = []
    obj = j2opt.Objective(lambda x: calls.append(x.copy()) or fun_grad(x))
    obj.value(X0)
    obj.grad(X0)
    obj.value(X0 + 1)
    assert obj.n_eval == len(calls) == 2
    assert obj.best_J == min(fun_grad(X0)[0], fun_grad(X0 + 1)[0])


def test_keep_best_visited_returns_the_best_point_evaluated():
    """A J2 whose gradient misleads the line search: L-BFGS-B's first trial x = 1 has J = 0 but
    a steep slope, so the search extrapolates and accepts x > 1 (J = 0.5, slope 0), where it
    stops. The best point visited is x = 1; the start (J = 1) is above the end point."""
    def fg(x):
        return (1.0 - x[0], np.array([-1.0])) if x[0] <= 1 else (0.5, np.array([0.0]))

    plain = j2opt.minimize(j2opt.Objective(fg), [0.0], method="L-BFGS-B")
    start = j2opt.minimize(j2opt.Objective(fg), [0.0], method="L-BFGS-B", keep_best="start")
    kept = j2opt.minimize(j2opt.Objective(fg), [0.0], method="L-BFGS-B", keep_best="visited")
    assert plain.J2 == start.J2 == 0.5 and plain.x[0] > 1 and start.x[0] == plain.x[0]  # the end point
    assert kept.J2 == 0.0 and kept.x[0] == 1.0
    assert "best point visited" in kept.message
    with pytest.raises(ValueError, match="constraints"):
        j2opt.minimize(j2opt.Objective(fg), [0.0], constraints=[{"type": "ineq", "fun": lambda x: x}],
                       keep_best="visited")


def test_keep_best_start_never_ends_above_the_start():
    """SLSQP can end above its start: here J = 0.1 at x = 0 only (its gradient misleads), and
    0.5 + x^2 elsewhere; SLSQP ends near 0 at J = 0.5."""
    def fg(x):
        return (0.1, np.array([1.0])) if x[0] == 0 else (0.5 + x[0] ** 2, 2 * x)

    plain = j2opt.minimize(j2opt.Objective(fg), [0.0])
    kept = j2opt.minimize(j2opt.Objective(fg), [0.0], keep_best="start")
    assert plain.J2 >= 0.5
    assert kept.J2 == 0.1 and kept.x[0] == 0.0 and "start kept" in kept.message


def test_exchange_adds_violations_until_none_is_left():
    # minimize (x - 3)^2 subject to x <= w for every w in [1, 2] posed on a grid
    def solve(x, grid):
        obj = j2opt.Objective(lambda y: ((y[0] - 3.0) ** 2, np.array([2 * (y[0] - 3.0)])))
        cons = [{"type": "ineq", "fun": lambda y: grid - y[0], "jac": lambda y: -np.ones((grid.size, 1))}]
        return j2opt.minimize(obj, x, constraints=cons, ftol=1e-12)

    def violations(x):
        return np.array([1.0]) if x[0] > 1.0 + 1e-9 else np.array([])

    runs, grid, bad = j2opt.exchange(solve, violations, [0.0], [2.0], rounds=4, neighbours=(0.98, 1.02))
    assert len(runs) == 2 and bad.size == 0
    assert runs[-1].x[0] == pytest.approx(0.98)  # the neighbour below the violation binds
    np.testing.assert_array_equal(grid, [0.98, 1.0, 1.02, 2.0])


def test_reported_j2_is_j2_of_the_returned_point():
    """J2 is evaluated at the returned x under every rule, never taken from the solver's report
    (after an abnormal L-BFGS-B stop SciPy's fun is the last trial's value, not J2(x))."""
    def fg(x):
        return (1.0 - x[0], np.array([-1.0])) if x[0] <= 1 else (0.5, np.array([0.0]))

    for rule in (None, "start", "visited"):
        obj = j2opt.Objective(fg)
        res = j2opt.minimize(obj, [0.0], method="L-BFGS-B", keep_best=rule)
        assert res.J2 == fg(res.x)[0], rule
