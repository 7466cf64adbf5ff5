"""The stacked linear algebra of the batched sweep (replicate.robustness.batch)."""
import numpy as np
import pytest
import scipy.linalg

from replicate.core.result import ComputeError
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


def test_h2_norm_against_the_refined_gramian_on_the_two_link_loops(tree, root):
    """Every nominal two-link loop of the fixture tree (12 plant + controller states, mixed
    scales): the modal norm within 1e-9 of the extended-precision reference."""
    from replicate.robustness.adapters import forbes2011_twolink as ad

    for design, extra in (("twolink_decoupled", {}), ("twolink_full_order", {}), ("table4", {"n": 5})):
        ctx = ad.setup(root / "data", dict(design=design, **extra), tree / "results")
        A, B, C = ad.loop_matrices(ctx, ad.nominal(ctx))
        ref = batch.h2_refined(A, B, C)
        np.testing.assert_allclose(batch.h2_norm(A[None], B[None], C[None])[1][0], ref, rtol=1e-9)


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
