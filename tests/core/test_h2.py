import numpy as np
import pytest
from numpy.testing import assert_allclose

from replicate.core.h2 import UnstableError, closed_loop, h2_norm, h2_norm_and_gradient, h2_optimal_controller


def _random_stable(rng, n=5, m=2, p=3):
    A = rng.standard_normal((n, n))
    A -= (np.max(np.linalg.eigvals(A).real) + 1.0) * np.eye(n)
    return A, rng.standard_normal((n, m)), rng.standard_normal((p, n))


def test_h2_matches_python_control():
    import control

    A, B, C = _random_stable(np.random.default_rng(1))
    ref = control.system_norm(control.ss(A, B, C, np.zeros((3, 2))), p=2, method="scipy")
    assert_allclose(h2_norm(A, B, C), ref, rtol=1e-10)


def test_h2_matches_frequency_integral():
    A, B, C = _random_stable(np.random.default_rng(2))
    from scipy.integrate import quad

    def f(w):
        G = C @ np.linalg.solve(1j * w * np.eye(A.shape[0]) - A, B)
        return np.sum(np.abs(G) ** 2)

    val = 2 * quad(f, 0, np.inf, limit=400)[0] / (2 * np.pi)
    assert_allclose(h2_norm(A, B, C), np.sqrt(val), rtol=1e-6)


def test_gradient_matches_finite_differences():
    A, B, C = _random_stable(np.random.default_rng(3))
    J, gA, gB, gC = h2_norm_and_gradient(A, B, C)
    rng = np.random.default_rng(4)
    for X, g, which in ((A, gA, 0), (B, gB, 1), (C, gC, 2)):
        D = rng.standard_normal(X.shape)
        h = 1e-6
        args_p = [A, B, C]
        args_m = [A, B, C]
        args_p[which] = X + h * D
        args_m[which] = X - h * D
        fd = (h2_norm(*args_p) - h2_norm(*args_m)) / (2 * h)
        assert_allclose(np.sum(g * D), fd, rtol=1e-6)


def test_unstable_raises():
    with pytest.raises(UnstableError, match="not Hurwitz"):
        h2_norm(np.array([[0.1]]), np.ones((1, 1)), np.ones((1, 1)))
