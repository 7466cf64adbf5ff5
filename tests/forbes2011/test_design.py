import numpy as np
import pytest
from numpy.testing import assert_allclose

from replicate.core.passivity import certify_spr, default_grid
from replicate.forbes2011 import controllers
from replicate.forbes2011 import optimize
from replicate.forbes2011.results import table2


def _fd(fun, x, rel=1e-4):
    # J2 carries ~1e-9 relative Lyapunov round-off: a 1e-6 step would amplify it to ~1e-3
    g = np.zeros_like(x)
    for i in range(x.size):
        h = rel * max(1.0, abs(x[i]))
        e = np.zeros_like(x)
        e[i] = h
        g[i] = (fun(x + e)[0] - fun(x - e)[0]) / (2 * h)
    return g


def test_ritz_gradient(M, P):
    r = P.table2[3]
    x = np.array(list(r.h) + [r.a, r.Kp])
    J, g = optimize.ritz_objective(M, x)
    assert_allclose(g, _fd(lambda y: optimize.ritz_objective(M, y), x), rtol=1e-3, atol=1e-7)


def test_md_gradient(M):
    x = np.array([150.0, 6000.0, 40000.0, 1000.0, 5.0e4, 3.0e5, 3.5])
    J, g = optimize.md_objective(M, x)
    assert np.isfinite(J) and J < optimize.PENALTY
    assert_allclose(g, _fd(lambda y: optimize.md_objective(M, y), x, 1e-2), rtol=1e-4, atol=1e-8)


def test_full_gradient(M, P):
    x = np.concatenate([np.full(6, -2.0), [-2.0], np.full(6, 2.0), [np.log(3.5)]])
    J, g = optimize.full_objective(M, x)
    assert_allclose(g, _fd(lambda y: optimize.full_objective(M, y), x), rtol=1e-3, atol=1e-5)


def test_reoptimized_n1_not_worse_and_spr(M, P):
    r = P.table2[0]
    om = table2.optimizer_grid(P)
    d = optimize.optimize_ritz(M, np.array([r.h[0], r.a, r.Kp]), om, margin=P.optimizer.spr_margin)
    J_pub = optimize.j2(M, r.Kp, controllers.ritz(r.a, r.h))
    assert d.success
    assert d.J2 <= J_pub
    c = controllers.ritz(d.x[-2], d.x[:-2])
    assert certify_spr(c.Ac, c.Bc, c.Cc, default_grid(1e-4, 1e7, 200)).frequency_spr


def test_exchange_step_certifies_n3(M, P):
    r = P.table2[2]
    om = table2.optimizer_grid(P)
    d = optimize.optimize_ritz(M, np.array(list(r.h) + [r.a, r.Kp]), om, margin=P.optimizer.spr_margin)
    c = controllers.ritz(d.x[-2], d.x[:-2])
    assert d.success
    assert certify_spr(c.Ac, c.Bc, c.Cc, default_grid(1e-4, 1e7, 200)).frequency_spr


def test_single_and_two_link_call_paths_agree(M, P):
    """Ritz n = 1 (Sec. 5.2) by the single-link path (optimize.optimize_ritz: exact adjoint gradient,
    exchange method) and by the two-link path (j2opt.minimize_j2: balanced norm, forward
    differences of the closed-loop matrices, J2 scaled by the start's) under the same SPR
    constraint on the same grid: one optimum."""
    from replicate.core import j2opt

    r = P.table2[0]
    om, margin = table2.optimizer_grid(P), P.optimizer.spr_margin
    x0 = np.array([r.h[0], r.a, r.Kp])
    single = optimize.optimize_ritz(M, x0, om, margin=margin)

    def build(x):
        c = controllers.ritz(x[-2], x[:-2])
        return M.plant(x[-1]), c.Ac, c.Bc, c.Cc

    spr = j2opt.cache_last(lambda x: optimize._ritz_constraints(x, om, margin))
    two = j2opt.minimize_j2(build, x0, constraints=[{"type": "ineq", "fun": lambda x: spr(x)[0],
                                                     "jac": lambda x: spr(x)[1]}],
                            bounds=[(None, None), (1e-3, 1e4), (1e-4, 1e4)])
    assert single.success and two.success
    assert single.J2 < 0.999 * optimize.j2(M, r.Kp, controllers.ritz(r.a, r.h))  # both moved off the start
    assert two.J2 == pytest.approx(single.J2, rel=1e-6)
    assert_allclose(two.x, single.x, rtol=1e-3)
    assert single.n_iter > 0 and single.n_eval >= single.n_iter  # the counts of the framework's result


def test_invalid_inputs(M):
    with pytest.raises(controllers.DesignError, match="empty"):
        optimize.optimize_ritz(M, np.array([1.0, 1.0, 1.0]), np.array([]))
    with pytest.raises(controllers.DesignError, match="1..10"):
        optimize.optimize_ritz(M, np.ones(13), np.logspace(0, 1, 3))
    with pytest.raises(controllers.DesignError, match="k3"):
        optimize.optimize_md(M, np.array([3.0, 3.0, 1.0, 1.0, 0.0, -1.0, 1.0]))
    with pytest.raises(controllers.DesignError, match="Hurwitz"):
        optimize.optimize_md(M, np.array([1.0, 1.0, 2.0, 1.0, 0.0, 1.0, 1.0]))
