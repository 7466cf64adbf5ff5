import numpy as np
import pytest
from numpy.testing import assert_allclose

from replicate.core import hybrid as hy


def _sys():
    # 1 / (s^2 + 3 s + 2) + 0.2 / (s + 3): positive real at low frequency only, finite gain
    A = np.array([[0.0, 1.0, 0.0], [-2.0, -3.0, 0.0], [0.0, 0.0, -3.0]])
    B = np.array([[0.0], [1.0], [1.0]])
    C = np.array([[1.0, 0.0, 0.2]])
    return A, B, C, np.zeros((1, 1))


def _resp(A, B, C, w):
    s = 1j * np.asarray(w)
    return 1.0 / (s**2 + 3 * s + 2) + 0.2 / (s + 3)


def test_real_part_crossings_match_dense_grid():
    A, B, C, D = _sys()
    w = np.linspace(1e-3, 50, 200001)
    re = _resp(A, B, C, w).real
    for level in (0.0, 0.1, 0.3):
        grid = w[np.nonzero(np.diff(np.sign(re - level)))[0]]
        exact = hy.real_part_crossings(A, B, C, D, level)
        assert_allclose(np.sort(exact), np.sort(grid), atol=1e-3)


def test_gain_crossings_match_dense_grid():
    A, B, C, D = _sys()
    w = np.linspace(1e-3, 50, 200001)
    m = np.abs(_resp(A, B, C, w))
    for level in (0.05, 0.2, 0.4):
        grid = w[np.nonzero(np.diff(np.sign(m - level)))[0]]
        assert_allclose(np.sort(hy.gain_crossings(A, B, C, D, level)), np.sort(grid), atol=1e-3)


def test_certificates_detect_violations():
    A, B, C, D = _sys()
    wc = hy.passivity_loss_frequency(A, B, C, D, np.logspace(-3, 2, 5001))
    assert hy.certify_real_part_above(A, B, C, D, 0.0, (0.0, 0.99 * wc))
    assert not hy.certify_real_part_above(A, B, C, D, 0.0, (0.0, 1.01 * wc))
    gmax = np.abs(_resp(A, B, C, np.linspace(2.5, 100, 20001))).max()
    assert hy.certify_gain_below(A, B, C, D, 1.01 * gmax, (2.5, np.inf))
    assert not hy.certify_gain_below(A, B, C, D, 0.99 * gmax, (2.5, np.inf))


def test_hybrid_parameters_reject_bad_omega_c():
    with pytest.raises(ValueError, match="omega_c"):
        hy.hybrid_parameters(*_sys(), 0.0, np.logspace(-2, 2, 10))
