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


# ------------------------------------------------------------- D, discrete time, input (issue 25)
import math  # noqa: E402

from replicate.core.lti import lyap  # noqa: E402


def _random_schur(rng, n=4, m=2, p=3):
    A = rng.standard_normal((n, n))
    A *= 0.9 / np.max(np.abs(np.linalg.eigvals(A)))
    return A, rng.standard_normal((n, m)), rng.standard_normal((p, n)), rng.standard_normal((p, m))


def test_h2_without_d_is_the_paper_computation_bit_for_bit():
    # the path every paper result takes: the same operands and operations as before D existed
    A, B, C = _random_stable(np.random.default_rng(6))
    P = lyap(A.T, -C.T @ C)
    old = float(np.sqrt(max(np.trace(B.T @ P @ B), 0.0)))
    assert h2_norm(A, B, C) == old
    assert h2_norm(A, B, C, np.zeros((3, 2))) == old and h2_norm(A, B, C, 0.0) == old and h2_norm(A, B, C, dt=0) == old


def test_h2_feedthrough_is_infinite_in_continuous_time():
    import control

    A, B, C = _random_stable(np.random.default_rng(7))
    D = np.zeros((3, 2))
    D[1, 0] = 1e-12
    assert h2_norm(A, B, C, D) == math.inf
    with pytest.warns(UserWarning, match="direct feedthrough"):  # python-control: inf, with a warning
        assert control.system_norm(control.ss(A, B, C, D), p=2, method="scipy") == math.inf


def test_h2_discrete_matches_python_control_and_the_unit_circle_integral():
    import control

    A, B, C, D = _random_schur(np.random.default_rng(8))
    ref = control.system_norm(control.ss(A, B, C, D, 0.1), p=2, method="scipy")
    for dt in (0.1, True):
        assert_allclose(h2_norm(A, B, C, D, dt=dt), ref, rtol=1e-12)
    # ||G||_2^2 = (1/2 pi) int_{-pi}^{pi} ||G(e^jt)||_F^2 dt: the trapezoid rule on a periodic
    # analytic integrand converges geometrically (spectral radius 0.9: 2000 points suffice)
    t = np.linspace(-np.pi, np.pi, 2000, endpoint=False)
    F = [np.sum(np.abs(C @ np.linalg.solve(np.exp(1j * x) * np.eye(4) - A, B) + D) ** 2) for x in t]
    assert_allclose(h2_norm(A, B, C, D, dt=True), np.sqrt(np.mean(F)), rtol=1e-10)
    # without D: the strictly proper part only
    assert_allclose(h2_norm(A, B, C, dt=True) ** 2 + np.sum(D ** 2), h2_norm(A, B, C, D, dt=True) ** 2, rtol=1e-12)


def test_h2_unstable_raises_or_is_infinite():
    with pytest.raises(UnstableError, match="not Schur stable"):
        h2_norm([[1.0]], [[1.0]], [[1.0]], dt=0.1)
    with pytest.raises(UnstableError, match="not Hurwitz"):
        h2_norm([[0.0, 1.0], [-1.0, 0.0]], [[0.0], [1.0]], [[1.0, 0.0]])  # poles at +-j
    assert h2_norm([[0.1]], [[1.0]], [[1.0]], unstable="inf") == math.inf
    assert h2_norm([[-1.0]], [[1.0]], [[1.0]], dt=True, unstable="inf") == math.inf  # |z| = 1
    assert h2_norm([[-1.0]], [[1.0]], [[1.0]], unstable="inf") == pytest.approx(np.sqrt(0.5), rel=1e-14)
    with pytest.raises(ValueError, match="unstable must be"):
        h2_norm([[-1.0]], [[1.0]], [[1.0]], unstable="nan")


def test_h2_input_coercion_and_errors():
    ref = h2_norm(np.array([[-1.0, 0.0], [1.0, -2.0]]), np.array([[1.0], [0.0]]), np.array([[0.0, 1.0]]))
    assert h2_norm([[-1, 0], [1, -2]], [1, 0], [0, 1]) == ref  # nested lists, 1-D B and C, ints
    assert h2_norm([[-1.0]], 1.0, 2.0) == pytest.approx(2.0 * np.sqrt(0.5), rel=1e-14)
    for args, kw, match in [(([[-1.0, 0.0]], [1.0], [1.0]), {}, "A must be square"),
                            (([[-1.0]], [[1.0], [1.0]], [[1.0]]), {}, "B must have 1 rows"),
                            (([[-1.0]], [[1.0]], [[1.0, 2.0]]), {}, "C must have 1 columns"),
                            (([[-1.0]], [[1.0]], [[1.0]], [[1.0, 0.0]]), {}, "D must have shape"),
                            (([[-1.0]], [[1.0]], [[1.0]]), {"dt": -1.0}, "dt must be"),
                            ((np.ones((2, 2, 2)), [[1.0]], [[1.0]]), {}, "A must be 2-dimensional")]:
        with pytest.raises(ValueError, match=match):
            h2_norm(*args, **kw)
