import numpy as np
import pytest
from numpy.testing import assert_allclose

from replicate.forbes2011.twolink import controllers as dz
from replicate.forbes2011.twolink.gradients import full_order_partial_grad, ritz_partial_grad
from replicate.forbes2011.twolink.plant import Weights
from replicate.core.j2opt import closed_loop_objective


def _freq(A, B, C, w):
    return np.array([C @ np.linalg.solve(1j * x * np.eye(A.shape[0]) - A, B) for x in w])


def test_ritz_realization_matches_eq6():
    a, h = 105.4056, [122.2541, 49.1886, 72.1574, 60.6160, 31.1785]
    A, B, C = dz.ritz_siso(a, h)
    w = np.logspace(-2, 5, 50)
    s = 1j * w
    g = sum(hn * (s - a) ** k / (s + a) ** (k + 1) for k, hn in enumerate(h))
    assert_allclose(_freq(A, B, C, w)[:, 0, 0], g, rtol=1e-10)
    assert_allclose(dz.ritz_re(a, h, w), g.real, rtol=1e-10, atol=1e-14)


def test_ritz_mimo_is_g_times_Z():
    a, h, Z = 100.0, [50.0, -5.0], np.array([[2.0, 0.5], [0.5, 1.0]])
    A, B, C = dz.ritz_mimo(a, h, Z)
    Ag, Bg, Cg = dz.ritz_siso(a, h)
    w = np.array([0.3, 30.0, 3000.0])
    assert_allclose(_freq(A, B, C, w), _freq(Ag, Bg, Cg, w) * Z[None], rtol=1e-12)


def test_third_order_numerator_identity():
    """Re{N(jw) D(-jw)} = k1 w^4 + k2 w^2 + k3 (Sec. 5.1): the SPR guarantee."""
    a, b, c, k1, k2, k3 = 30.0, 300.0, 1000.0, 2.0, -3.0, 5e4
    n2, n1, n0 = dz.third_order_numerator(a, b, c, k1, k2, k3)
    w = np.logspace(-2, 4, 40)
    s = 1j * w
    re = ((n2 * s**2 + n1 * s + n0) * np.conj(s**3 + a * s**2 + b * s + c)).real
    assert_allclose(re, k1 * w**4 + k2 * w**2 + k3, rtol=1e-9)


def test_decoupled_numerator_typo():
    """Sec. 6.1 prints c^2 k_{1,ii} (no index): with the other channel's c the identity fails."""
    a, b, c, k1, k2, k3 = 30.0, 300.0, 1000.0, 2.0, -3.0, 5e4
    c_other = 4000.0
    n2, _, n0 = dz.third_order_numerator(a, b, c, k1, k2, k3)
    n1_printed = (c_other**2 * k1 + a * c * k2 + a**2 * k3) / (a * b * c - c**2)
    w = np.logspace(-2, 4, 40)
    s = 1j * w
    re = ((n2 * s**2 + n1_printed * s + n0) * np.conj(s**3 + a * s**2 + b * s + c)).real
    assert np.max(np.abs(re - (k1 * w**4 + k2 * w**2 + k3)) / (k1 * w**4 + k3)) > 0.1
    assert re.min() < 0  # and the SPR guarantee is lost


@pytest.mark.parametrize("call, words", [
    (lambda: dz.third_order_numerator(1.0, 1.0, 2.0, 1.0, 0.0, 1.0), "not Hurwitz"),
    (lambda: dz.third_order_numerator(3.0, 3.0, 1.0, -1.0, 0.0, 1.0), "violate"),
    (lambda: dz.ritz_siso(10.0, np.ones(11)), "1..10"),
    (lambda: dz.ritz_siso(-1.0, [1.0]), "positive"),
    (lambda: dz.ritz_mimo(1.0, [1.0], np.array([[1.0, 2.0], [2.0, 1.0]])), "positive definite"),
    (lambda: dz.chol2_inverse(np.array([[1.0, 0.0], [0.0, -1.0]])), "positive definite"),
    (lambda: dz.sym_from_entries(1.0, 2.0, 1.0), "not positive definite"),
    (lambda: dz.ritz_spr_constraint(2, []), "empty"),
    (lambda: Weights(1.0, 1.0, 1.0, 1.0, -1.0), "'r' must be positive"),
])
def test_invalid_designs_one_line(call, words):
    with pytest.raises(dz.DesignError) as exc:
        call()
    assert words in str(exc.value) and "\n" not in str(exc.value)


def test_full_order_without_stabilizing_riccati_solution_is_a_design_error():
    # core.h2.lqr (ordered Schur) finds no stabilizing solution for two unreachable integrators
    # (every Hamiltonian eigenvalue at 0): a DesignError (the optimizers treat it as an
    # infeasible point), not core.h2's RiccatiError
    with pytest.raises(dz.DesignError, match="no stabilizing solution"):
        dz.full_order_ss(np.zeros((2, 2)), np.zeros((2, 1)), np.ones(2), np.ones(1), np.ones(2))


def test_full_order_is_kyp_by_construction(setup2):
    P = setup2.plant(np.diag([80.0, 120.0]))
    nx = P.A.shape[0]
    qc = np.linspace(1, 2, nx)
    Ac, Bc, Cc = dz.full_order_ss(P.A, P.B2, np.ones(nx), np.ones(2), qc)
    from scipy.linalg import solve_continuous_lyapunov

    Pc = solve_continuous_lyapunov(Ac.T, -np.diag(qc))
    assert_allclose(Pc @ Bc, Cc.T, rtol=1e-8, atol=1e-10 * np.abs(Cc).max())
    assert np.linalg.eigvalsh(0.5 * (Pc + Pc.T)).min() > 0


def test_generalized_plant_assumptions(setup2):
    P = setup2.plant(np.eye(2))
    assert_allclose(P.D12.T @ P.C1, 0, atol=0)
    assert_allclose(P.D21 @ P.B1.T, 0, atol=0)
    assert np.linalg.eigvalsh(P.D12.T @ P.D12).min() > 0 and np.linalg.eigvalsh(P.D21 @ P.D21.T).min() > 0


def _central(obj, x, h=1e-4):
    g = np.zeros_like(x)
    for i in range(x.size):
        e = np.zeros_like(x)
        e[i] = h
        g[i] = (obj.value(x + e) - obj.value(x - e)) / (2 * h)
    return g


def test_ritz_analytic_gradient(setup2):
    S, n = setup2, 3
    x = np.concatenate([[np.log(300.0)], [0.5, 0.2, 0.1], [0.1, 0.2], dz.chol2_inverse(np.array([[300.0, 20], [20, 500]]))])
    obj = closed_loop_objective(dz.ritz_build(S.lin, S.W, n), partial_grad=ritz_partial_grad(S.lin, S.W, n))
    g = obj.grad(x)
    # central differences of J (h = 1e-4) carry ~1e-4 relative truncation/rounding error
    assert_allclose(g, _central(closed_loop_objective(dz.ritz_build(S.lin, S.W, n)), x), rtol=0,
                    atol=1e-3 * np.abs(g).max())
    # and the analytic gradient equals the adjoint + forward-difference-of-matrices one
    assert_allclose(g, closed_loop_objective(dz.ritz_build(S.lin, S.W, n)).grad(x), rtol=0,
                    atol=1e-5 * np.abs(g).max())


def test_full_order_analytic_gradient(setup2):
    S = setup2
    nx = S.lin["A"].shape[0]
    x = np.concatenate([np.zeros(2 * nx + 2), dz.chol2_inverse(np.diag([80.0, 120.0]))])
    build = dz.full_order_build(S.lin, S.W)
    g = closed_loop_objective(build, partial_grad=full_order_partial_grad(S.lin, S.W)).grad(x)
    gfd = _central(closed_loop_objective(build), x, h=1e-3)
    # J is evaluated through two Riccati/Lyapunov solves of a lightly damped loop: central
    # differences are good to ~1e-3 of the largest component
    assert_allclose(g, gfd, rtol=0, atol=2e-3 * np.abs(gfd).max())
