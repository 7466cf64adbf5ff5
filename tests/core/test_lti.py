"""core.lti (frequency response, spectral abscissa, diagonal balancing) and the Riccati /
balanced-H2 functions of core.h2, against python-control and SciPy."""
import numpy as np
import pytest
from numpy.testing import assert_allclose

from replicate.core import h2, lti


def _random_ss(seed, n=9, p=2, m=3, shift=0.5):
    rng = np.random.default_rng(seed)
    A = rng.standard_normal((n, n))
    A -= (np.max(np.linalg.eigvals(A).real) + shift) * np.eye(n)  # Hurwitz, spectral abscissa -shift
    return A, rng.standard_normal((n, m)), rng.standard_normal((p, n)), rng.standard_normal((p, m))


@pytest.mark.parametrize("method", ["auto", "eig", "solve"])
def test_freqresp_matches_python_control_mimo(method):
    control = pytest.importorskip("control")
    A, B, C, D = _random_ss(1)
    w = np.logspace(-2, 3, 301)
    G = lti.freqresp(A, B, C, D, w, method=method)
    assert G.shape == (w.size, 2, 3)
    ref = np.moveaxis(np.asarray(control.frequency_response(control.ss(A, B, C, D), w).complex), -1, 0)
    assert_allclose(G, ref, rtol=1e-10, atol=0)


def test_freqresp_matches_scipy_siso():
    from scipy.signal import StateSpace, freqresp

    A, B, C, D = _random_ss(2, n=7, p=1, m=1)
    w = np.logspace(-2, 3, 201)
    _, ref = freqresp(StateSpace(A, B, C, D), w)
    assert_allclose(lti.freqresp(A, B, C, D, w)[:, 0, 0], ref, rtol=1e-10, atol=0)
    # 1-D B and C are a column and a row; a scalar omega is one frequency
    g = lti.freqresp(A, B.ravel(), C.ravel(), float(D[0, 0]), w[17])
    assert g.shape == (1, 1, 1)
    assert_allclose(g[0, 0, 0], ref[17], rtol=1e-10, atol=0)


def test_freqresp_defective_a_falls_back_to_solves():
    # double integrator: A is a Jordan block (V singular), G(s) = 1/s^2
    A = np.array([[0.0, 1.0], [0.0, 0.0]])
    B, C = np.array([[0.0], [1.0]]), np.array([[1.0, 0.0]])
    w = np.array([0.1, 1.0, 10.0])
    for method in ("auto", "solve"):
        assert_allclose(lti.freqresp(A, B, C, None, w, method=method)[:, 0, 0], -1.0 / w**2, rtol=1e-12, atol=0)


def test_freqresp_rejects_bad_input():
    A, B, C, D = _random_ss(3, n=3, p=1, m=1)
    with pytest.raises(ValueError, match="empty"):
        lti.freqresp(A, B, C, D, [])
    with pytest.raises(ValueError, match="method"):
        lti.freqresp(A, B, C, D, [1.0], method="hessenberg")
    with pytest.raises(ValueError, match="shapes"):
        lti.freqresp(A, B, C[:, :2], D, [1.0])


def test_spectral_abscissa():
    rng = np.random.default_rng(4)
    Lam = np.zeros((5, 5))
    Lam[:2, :2] = [[-0.3, 2.0], [-2.0, -0.3]]  # -0.3 +- 2j
    Lam[2:, 2:] = np.diag([-1.0, -0.7, -4.0])
    T = rng.standard_normal((5, 5))
    A = T @ Lam @ np.linalg.inv(T)
    assert lti.spectral_abscissa(A) == pytest.approx(-0.3, abs=1e-10)
    assert lti.spectral_abscissa(A + 0.5 * np.eye(5)) == pytest.approx(0.2, abs=1e-10)
    assert h2.spectral_abscissa is lti.spectral_abscissa


def test_diagonal_balance_is_an_exact_similarity():
    A = np.array([[-1.0, 1e6, 0.0], [1e-6, -2.0, 1e3], [0.0, 1e-3, -3.0]])
    t = lti.diagonal_balance(A)
    assert np.all(np.log2(t) == np.round(np.log2(t)))  # powers of two
    Ab = A * (t[None, :] / t[:, None])
    assert_allclose(Ab * (t[:, None] / t[None, :]), A, rtol=0, atol=0)
    assert np.linalg.norm(Ab, 1) < 1e-3 * np.linalg.norm(A, 1)


@pytest.mark.parametrize("method", h2.CARE_METHODS)
def test_care_matches_scipy(method):
    from scipy.linalg import solve_continuous_are

    rng = np.random.default_rng(5)
    n, m = 6, 2
    A = rng.standard_normal((n, n))
    B = rng.standard_normal((n, m))
    Cq = rng.standard_normal((n, n))
    Q, R = Cq.T @ Cq, np.diag([0.5, 2.0])
    X = h2.care(A, B, Q, R, method=method)
    ref = solve_continuous_are(A, B, Q, R)
    assert_allclose(X, ref, rtol=1e-9, atol=1e-12 * np.abs(ref).max())
    K, X2 = h2.lqr(A, B, Q, R, method=method)
    assert_allclose(X2, X, rtol=0, atol=0)
    assert lti.spectral_abscissa(A - B @ K) < 0  # stabilizing
    residual = A.T @ X + X @ A - X @ B @ np.linalg.solve(R, B.T @ X) + Q
    assert np.abs(residual).max() < 1e-9 * np.abs(Q).max()


@pytest.mark.parametrize("method", ["schur", "eig"])
def test_care_without_stabilizing_solution_raises(method):
    # an uncontrollable, unobservable oscillator: Hamiltonian eigenvalues +-j on the axis
    A = np.array([[0.0, 1.0], [-1.0, 0.0]])
    with pytest.raises(h2.RiccatiError):
        h2.care(A, np.zeros((2, 1)), np.zeros((2, 2)), np.eye(1), method=method)


def test_h2_riccati_methods_agree_and_give_the_lqg_controller():
    rng = np.random.default_rng(6)
    n = 5
    A = rng.standard_normal((n, n))
    B2, C2 = rng.standard_normal((n, 1)), rng.standard_normal((1, n))
    P = h2.GeneralizedPlant(A, np.hstack([B2, np.zeros((n, 1))]), B2, np.vstack([np.eye(n)[:2], np.zeros((1, n))]),
                            C2, np.array([[0.0], [0.0], [0.3]]), np.array([[0.0, 0.1]]))
    Xs, Zs = h2.h2_riccati(P)
    for method in ("schur", "eig"):
        X, Z = h2.h2_riccati(P, method=method)
        assert_allclose(X, Xs, rtol=1e-8, atol=1e-10 * np.abs(Xs).max())
        assert_allclose(Z, Zs, rtol=1e-8, atol=1e-10 * np.abs(Zs).max())
    Ac, Bc, Cc = h2.h2_optimal_controller(P)
    cl = h2.closed_loop(P, Ac, Bc, Cc)
    assert lti.spectral_abscissa(cl.A) < 0
    # the H2 optimum: no other stabilizing gain on the same observer does better
    J = h2.h2_norm(cl.A, cl.B, cl.C)
    for scale in (0.9, 1.1):
        cl2 = h2.closed_loop(P, Ac + (1 - scale) * B2 @ Cc, Bc, scale * Cc)
        assert h2.h2_norm(cl2.A, cl2.B, cl2.C) > J


def test_h2_balanced_agrees_with_h2_norm_and_its_gradient():
    A, B, C, _ = _random_ss(7, n=6, p=2, m=2)
    assert h2.h2_balanced(A, B, C) == pytest.approx(h2.h2_norm(A, B, C), rel=1e-10)
    J, gA, gB, gC = h2.h2_balanced_and_gradient(A, B, C)
    J0, gA0, gB0, gC0 = h2.h2_norm_and_gradient(A, B, C)
    assert J == pytest.approx(J0, rel=1e-10)
    for g, g0 in ((gA, gA0), (gB, gB0), (gC, gC0)):
        assert_allclose(g, g0, rtol=1e-8, atol=1e-10 * np.abs(g0).max())
    # badly scaled: a state in micrometres beside one in metres (same system, exact similarity)
    t = np.array([1e-6, 1.0, 1.0, 1e3, 1.0, 1.0])
    As, Bs, Cs = A * (t[None, :] / t[:, None]), B / t[:, None], C * t[None, :]
    assert h2.h2_balanced(As, Bs, Cs) == pytest.approx(J0, rel=1e-9)


def test_old_names_still_importable():
    from replicate.core import passivity

    assert passivity.freqresp is lti.freqresp


@pytest.mark.parametrize("method", ["auto", "eig", "solve"])
def test_frequency_response_object_is_freqresp_prepared_once(method):
    A, B, C, D = _random_ss(8, n=6, p=2, m=2)
    w = np.logspace(-2, 3, 51)
    G = lti.FrequencyResponse(A, B, C, D, method=method)
    assert G.method == ("solve" if method == "solve" else "eig")
    # the same arithmetic as one freqresp call, on the grid and point by point
    assert_allclose(G(w), lti.freqresp(A, B, C, D, w, method=method), rtol=0, atol=0)
    assert_allclose(np.concatenate([G(x) for x in w[::10]]), G(w[::10]), rtol=0, atol=0)
    with pytest.raises(ValueError, match="empty"):
        G([])
    with pytest.raises(ValueError, match="method"):
        lti.FrequencyResponse(A, B, C, D, method="qz")


def test_evalfr_off_the_axis():
    # g(s) = 1 / (s + 2): G(s) at any complex point, and at s = j w the solve path of freqresp
    A, B, C = np.array([[-2.0]]), np.array([[1.0]]), np.array([[1.0]])
    s = np.array([1.0 + 1.0j, -1.0 + 3.0j, 0.5])
    assert_allclose(lti.evalfr(A, B, C, None, s)[:, 0, 0], 1.0 / (s + 2.0), rtol=1e-14, atol=0)
    A, B, C, D = _random_ss(9, n=5, p=2, m=3)
    w = np.array([0.3, 2.0, 40.0])
    assert_allclose(lti.evalfr(A, B, C, D, 1j * w), lti.freqresp(A, B, C, D, w, method="solve"), rtol=0, atol=0)


def test_balanced_realization_equal_diagonal_gramians_and_truncation():
    from scipy.linalg import solve_continuous_lyapunov

    A, B, C, _ = _random_ss(10, n=6, p=2, m=2)
    Ab, Bb, Cb = lti.balanced_realization(A, B, C)
    assert Ab.shape == (6, 6)
    Wc = solve_continuous_lyapunov(Ab, -Bb @ Bb.T)
    Wo = solve_continuous_lyapunov(Ab.T, -Cb.T @ Cb)
    assert_allclose(Wc, Wo, rtol=0, atol=1e-9 * np.abs(Wc).max())
    assert_allclose(Wc, np.diag(np.diag(Wc)), rtol=0, atol=1e-9 * np.abs(Wc).max())
    w = np.logspace(-2, 2, 41)
    assert_allclose(lti.freqresp(Ab, Bb, Cb, None, w), lti.freqresp(A, B, C, None, w), rtol=1e-9, atol=0)
    # an uncontrollable state (a decoupled mode the input does not reach) is dropped
    A2 = np.block([[A, np.zeros((6, 1))], [np.zeros((1, 6)), -np.ones((1, 1))]])
    B2, C2 = np.vstack([B, np.zeros((1, 2))]), np.hstack([C, np.ones((2, 1))])
    Ak, Bk, Ck = lti.balanced_realization(A2, B2, C2)
    assert Ak.shape == (6, 6)
    assert_allclose(lti.freqresp(Ak, Bk, Ck, None, w), lti.freqresp(A2, B2, C2, None, w), rtol=1e-8, atol=0)


def test_lyap_is_scipys_solver_bit_for_bit():
    # core.lti.lyap makes SciPy's LAPACK calls without its per-call overhead: the result must
    # be SciPy's to the last bit (the designs' J2 gradients rest on it), for C- and
    # F-ordered, transposed (non-contiguous) and ill-conditioned A
    from scipy.linalg import solve_continuous_lyapunov

    from replicate.core.lti import lyap

    rng = np.random.default_rng(7)
    for n in (1, 2, 5, 9, 16, 31):
        for k in range(6):
            A = rng.standard_normal((n, n)) - (1 + 3 * rng.random()) * np.eye(n)
            if k == 1:
                A = np.asfortranarray(A)
            if k == 2:
                A = A * np.logspace(-6, 6, n)[None, :]
            Q = rng.standard_normal((n, n))
            Q = -(Q @ Q.T)
            for a in (A, A.T):
                assert np.array_equal(lyap(a, Q), solve_continuous_lyapunov(a, Q))


def test_lyap_bad_input_as_scipy():
    from replicate.core.lti import lyap

    with pytest.raises(ValueError):
        lyap(np.array([[np.nan]]), np.array([[1.0]]))
    with pytest.raises(ValueError):
        lyap(np.eye(2), np.eye(3))
    # integer and complex input go to SciPy itself
    assert np.allclose(lyap(-np.eye(2, dtype=int), -2 * np.eye(2, dtype=int)), np.eye(2))
    assert np.allclose(lyap(-np.eye(2) + 0j, -2 * np.eye(2) + 0j), np.eye(2))
