import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numpy.testing import assert_allclose

from replicate.core.h2 import closed_loop, h2_norm, h2_optimal_controller
from replicate.core.passivity import certify_spr, default_grid, freqresp
from replicate.forbes2011.controllers import (DesignError, full_order, marquez_damaren, md_feasible, ritz,
                                              ritz_freq)


def test_ritz_realization_matches_eq6():
    a, h = 2.0, [1.0, 2.0, 3.0]
    c = ritz(a, h)
    w = np.array([0.1, 1.0, 7.0])
    s = 1j * w
    g = sum(hk * (s - a) ** k / (s + a) ** (k + 1) for k, hk in enumerate(h))
    assert_allclose(freqresp(c.Ac, c.Bc, c.Cc, None, w)[:, 0, 0], g, rtol=1e-12)
    assert_allclose(ritz_freq(a, h, w)[0], g, rtol=1e-12)


def test_ritz_freq_derivative():
    a, h = 3.0, np.array([1.0, -0.5, 0.7])
    w = np.logspace(-1, 2, 7)
    g, dg = ritz_freq(a, h, w)
    eps = 1e-7
    fd = (ritz_freq(a + eps, h, w)[0] - ritz_freq(a - eps, h, w)[0]) / (2 * eps)
    assert_allclose(dg[-1], fd, rtol=1e-6, atol=1e-9)


@pytest.mark.parametrize("args,match", [
    ((-1.0, [1.0]), "Hurwitz"),
    ((1.0, np.ones(11)), "1..10"),
    ((1.0, []), "1..10"),
])
def test_ritz_invalid(args, match):
    with pytest.raises(DesignError, match=match):
        ritz(*args)


def test_ritz_freq_empty_grid():
    with pytest.raises(DesignError, match="empty"):
        ritz_freq(1.0, [1.0], [])


@pytest.mark.parametrize("x,match", [
    ((1.0, 1.0, 2.0, 1.0, 0.0, 1.0), "Hurwitz"),
    ((3.0, 3.0, 1.0, 1.0, 0.0, -1.0), "k3"),
    ((3.0, 3.0, 1.0, 1.0, -3.0, 1.0), "k2"),
    ((3.0, 3.0, 1.0, -1.0, 0.0, 1.0), "k1"),
])
def test_md_invalid(x, match):
    with pytest.raises(DesignError, match=match):
        marquez_damaren(*x)


@settings(max_examples=25, deadline=None)
@given(st.floats(0.3, 5), st.floats(0.3, 5), st.floats(0.05, 1.0), st.floats(0, 3), st.floats(0.01, 1),
       st.floats(0.05, 3))
def test_md_constraints_give_spr(p1, p2, p3, k1, t, k3):
    # Marquez & Damaren: any Hurwitz cubic and feasible k1, k2, k3 give an SPR g(s)
    a, b, c = p1 + p2 + p3, p1 * p2 + p2 * p3 + p1 * p3, p1 * p2 * p3  # roots -p1, -p2, -p3
    k2 = -2 * np.sqrt(k1 * k3) * 0.99 + t
    assert md_feasible(a, b, c, k1, k2, k3) == ""
    ctrl = marquez_damaren(a, b, c, k1, k2, k3)
    f = certify_spr(ctrl.Ac, ctrl.Bc, ctrl.Cc, default_grid(1e-3, 1e4, 60))
    assert f.min_hermitian_part > -1e-12 * max(1.0, abs(ctrl.Cc).max())


def test_md_derivatives():
    x = np.array([3.0, 4.0, 2.0, 0.5, 0.2, 1.0])
    c = marquez_damaren(*x)
    for i in range(6):
        e = np.zeros(6)
        e[i] = 1e-6
        fd = (marquez_damaren(*(x + e)).Cc - marquez_damaren(*(x - e)).Cc) / 2e-6
        assert_allclose(c.dCc[i], fd, rtol=1e-6, atol=1e-9)


def test_full_order_is_spr_and_derivatives(M):
    G = M.plant(3.0)
    N = G.A.shape[0]
    q, r, qc = np.ones(N), 0.1, np.ones(N)
    c = full_order(G.A, G.B2, q, r, qc, M.dA_dKp)
    f = certify_spr(c.Ac, c.Bc, c.Cc, default_grid(1e-3, 1e5, 50))
    assert f.frequency_spr
    # derivative with respect to r and to qc_1 by central differences
    h = 1e-4  # the ARE/Lyapunov round-off (~1e-10) would swamp a smaller step
    fd_r = (full_order(G.A, G.B2, q, r + h, qc).Bc - full_order(G.A, G.B2, q, r - h, qc).Bc) / (2 * h)
    assert_allclose(c.dBc[N], fd_r, rtol=1e-4, atol=1e-7)
    e = np.zeros(N)
    e[0] = h
    fd_qc = (full_order(G.A, G.B2, q, r, qc + e).Bc - full_order(G.A, G.B2, q, r, qc - e).Bc) / (2 * h)
    assert_allclose(c.dBc[N + 1], fd_qc, rtol=1e-3, atol=1e-7)


def test_full_order_invalid(M):
    G = M.plant(3.0)
    with pytest.raises(DesignError, match="positive"):
        full_order(G.A, G.B2, -np.ones(6), 1.0, np.ones(6))


def test_lqg_beats_any_controller(M, P):
    G = M.plant(3.5)
    Ac, Bc, Cc = h2_optimal_controller(G)
    cl = closed_loop(G, Ac, Bc, Cc)
    J_opt = h2_norm(cl.A, cl.B, cl.C)
    r = P.table2[-1]
    c = ritz(r.a, r.h)
    cl2 = closed_loop(G, c.Ac, c.Bc, c.Cc)
    assert J_opt < h2_norm(cl2.A, cl2.B, cl2.C)
