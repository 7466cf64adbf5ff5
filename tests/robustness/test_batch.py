"""The stacked linear algebra of the batched sweep (replicate.robustness.batch)."""
import numpy as np
import pytest
import scipy.linalg

from replicate.runtime.result import ComputeError
from replicate.robustness import batch


def _stable(rng, n, m, p, N):
    A = rng.standard_normal((N, n, n))
    A -= (np.abs(np.linalg.eigvals(A)).max(axis=-1) + 0.5)[:, None, None] * np.eye(n)
    return A, rng.standard_normal((N, n, m)), rng.standard_normal((N, p, n))


def test_h2_norm_matches_scipy_and_is_similarity_invariant():
    from replicate.core.h2 import h2_norm as core_h2

    rng = np.random.default_rng(3)
    A, B, C = _stable(rng, 8, 2, 3, 20)
    alpha, J = batch.h2_norm(A, B, C)
    np.testing.assert_allclose(alpha, batch.abscissa(A), rtol=1e-12)
    ref = np.array([core_h2(a, b, c) for a, b, c in zip(A, B, C)])
    np.testing.assert_allclose(J, ref, rtol=1e-11)
    # the badly scaled realization T^-1 A T (coordinates from 1e-4 to 1e4) has the same norm
    t = 10.0 ** np.linspace(-4, 4, 8)
    _, Js = batch.h2_norm(A * (t[None, :] / t[:, None]), B / t[:, None], C * t[None, :])
    np.testing.assert_allclose(Js, ref, rtol=1e-9)


def _exact(X):
    """``(M, K)`` with ``X = M / 2**K`` exactly: a float array as integers (Python ints, object array)."""
    r = [float(x).as_integer_ratio() for x in np.ravel(X)]
    K = max(d.bit_length() - 1 for _, d in r)
    return np.array([n << (K - d.bit_length() + 1) for n, d in r], dtype=object).reshape(np.shape(X)), K


def _add(*terms):
    """The exact sum of ``(M, K)`` terms."""
    K = max(k for _, k in terms)
    return sum(M * (1 << (K - k)) for M, k in terms), K


def _rounded(M, K):
    """The float array nearest to ``M / 2**K`` (int / int is correctly rounded)."""
    return np.array([m / (1 << K) for m in M.ravel()], dtype=float).reshape(M.shape)


def _h2_exact_residual(A, B, C, corrections=3):
    """``(J2, bound)``: the H2 norm from the observability Gramian ``P`` refined against its residual
    ``R = A^T P + P A + C^T C`` formed EXACTLY (integers; ``P`` kept as an exact sum of float corrections),
    on the diagonally balanced realization (powers of two: exact), and a first-order bound on its relative
    error, ``|tr(W R)| / (2 J2^2)`` <= ``sum |W| |R| / (2 J2^2)`` (``W`` the controllability Gramian; the
    error of ``tr(B^T P B)`` is ``tr(W R)`` to first order). Each correction gains the ~6 digits the float
    solve resolves (relative error u kappa_L ~ 1e-6 here); the bound says when it has converged."""
    from replicate.core.lti import diagonal_balance, lyap

    A, B, C = (np.asarray(x, dtype=float) for x in (A, B, C))
    t = diagonal_balance(A)
    A, B, C = A * (t[None, :] / t[:, None]), B / t[:, None], C * t[None, :]
    (Ai, ka), (Bi, kb), (Ci, kc) = _exact(A), _exact(B), _exact(C)
    Q = (Ci.T.dot(Ci), 2 * kc)
    pieces = [lyap(A.T, -(C.T @ C))]
    for k in range(corrections + 1):
        Pi, kp = _add(*(_exact(p) for p in pieces))
        R = _rounded(*_add((Ai.T.dot(Pi) + Pi.dot(Ai), ka + kp), Q))
        if k < corrections:
            pieces.append(lyap(A.T, -R))
    T = Bi.T.dot(Pi).dot(Bi)
    J2sq = float(sum(T[i, i] for i in range(T.shape[0])) / (1 << (kp + 2 * kb)))
    W = lyap(A, -(B @ B.T))
    return np.sqrt(J2sq), float(np.sum(np.abs(W) * np.abs(R))) / (2 * J2sq)


def test_h2_norm_against_the_refined_gramian_on_the_two_link_loops(tree, root):
    """Every nominal two-link loop of the fixture tree (12 plant + controller states, mixed
    scales): the modal norm within the bound its own round-off allows of a reference whose error is
    checked to be below 1e-15 (relative; about 1e-30 before its final rounding to float).

    Why not :func:`batch.h2_refined` as the reference: it forms its residual in ``numpy.longdouble``
    (u_L = 5.4e-20 on x86), and these loops' Lyapunov operator has the relative condition
    ``kappa_L = 2 ||A|| ||H|| = 0.8-1.4e10`` (``A^T H + H A = -I``; Hewer & Kenney 1988), so its
    refinement stalls at ``u_L kappa_L`` ~ 1e-9: its value wanders by 1e-9 from one correction to the
    next, and by up to 1.1e-9 from the exact one (the modal norm is within 8e-12 of it on either kernel).
    The reference here forms the residual exactly instead, so only the float corrections' rounding is
    left, and the test checks that it has converged."""
    from replicate.core.lti import diagonal_balance, lyap
    from replicate.robustness.adapters import forbes2011_twolink as ad

    u = np.finfo(float).eps / 2
    for design, extra in (("twolink_decoupled", {}), ("twolink_full_order", {}), ("table4", {"n": 5})):
        ctx = ad.setup(root / "data", dict(design=design, **extra), tree / "results")
        A, B, C = ad.loop_matrices(ctx, ad.nominal(ctx))
        ref, ref_err = _h2_exact_residual(A, B, C)
        assert ref_err < 1e-15, (design, ref_err)
        # The modal norm's error bound (first order): numpy's eig (LAPACK dgeev, balanced, backward stable:
        # ||dA|| <= n u ||A||) moves J2 by at most n u kappa_J, kappa_J = ||A|| ||W P||_* / J2^2 (dJ2^2 = 2 tr(W P
        # dA)), 1.1-1.7e6 here; the solve with the eigenvectors V, cond(V) ~ 1e5, adds n u cond(V). The bound
        # is 3-5e-9; measured 4e-13-8e-12
        t = diagonal_balance(A)
        Ab, Bb, Cb = A * (t[None, :] / t[:, None]), B / t[:, None], C * t[None, :]
        W, P = lyap(Ab, -(Bb @ Bb.T)), lyap(Ab.T, -(Cb.T @ Cb))
        kappa_J = np.linalg.norm(Ab, 2) * np.linalg.norm(W @ P, "nuc") / ref ** 2
        V = np.linalg.eig(A)[1]
        n = A.shape[0]
        bound = n * u * (kappa_J + np.linalg.cond(V)) + ref_err
        np.testing.assert_allclose(batch.h2_norm(A[None], B[None], C[None])[1][0], ref, rtol=bound)


def test_unstable_loops_have_no_h2_norm():
    A = np.array([[[-1.0, 0.0], [0.0, 1e-9]], [[-1.0, 0.0], [0.0, -2.0]]])
    B, C = np.ones((2, 2, 1)), np.ones((2, 1, 2))
    alpha, J = batch.h2_norm(A, B, C)
    assert np.isnan(J[0]) and np.isfinite(J[1]) and alpha[0] == pytest.approx(1e-9)
    assert batch.h2_norm_one(A[0], B[0], C[0], float(alpha[0])) is None


def test_generalized_eigh_is_scipys():
    rng = np.random.default_rng(4)
    X = rng.standard_normal((5, 6, 6))
    M = X @ np.swapaxes(X, -1, -2) + 6 * np.eye(6)
    Y = rng.standard_normal((5, 6, 6))
    K = Y + np.swapaxes(Y, -1, -2)
    w2, V = batch.generalized_eigh(K, M)
    for i in range(5):
        w, v = scipy.linalg.eigh(K[i], M[i])
        np.testing.assert_array_equal(w2[i], w)
        np.testing.assert_array_equal(V[i], v)
    with pytest.raises(ComputeError, match="dsygvd"):
        batch.generalized_eigh(K[:1], -M[:1])


def test_affine_fit_and_its_check():
    def model(p):
        return {"M": np.array([[p["a"] + 2 * p["b"], p["b"]], [p["b"], 3.0]])}

    fit = batch.affine(model, {"a": 1.0, "b": 0.5}, ("a", "b"), "toy")
    got = fit({"a": np.array([1.0, 2.0]), "b": np.array([0.5, -1.0])})["M"]
    np.testing.assert_allclose(got[1], model({"a": 2.0, "b": -1.0})["M"], rtol=1e-15)
    np.testing.assert_array_equal(got[0], model({"a": 1.0, "b": 0.5})["M"])  # the nominal exactly

    def curved(p):
        return {"M": np.array([[1.0 / p["a"]]])}

    with pytest.raises(ComputeError, match="toy: M is not affine in a"):
        batch.affine(curved, {"a": 1.0}, ("a",), "toy")


def test_lift_unlift_round_trip():
    rng = np.random.default_rng(5)
    M = np.eye(2) * 2.0 + 0.1
    A = rng.standard_normal((4, 4))
    B1 = rng.standard_normal((4, 3))
    X = batch.lift(M, {"A": A, "B1": B1, "B2": B1[:, :1]})
    back = batch.unlift({k: np.asarray(v)[None] for k, v in X.items()})
    np.testing.assert_allclose(back["A"][0], A, rtol=1e-13, atol=1e-14)
    np.testing.assert_allclose(back["B1"][0], B1, rtol=1e-13, atol=1e-14)
