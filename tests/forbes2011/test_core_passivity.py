import numpy as np
import pytest

from replicate.core.passivity import default_grid, kyp_certificate, spr_frequency_check


def _tf(num, den):
    from scipy.signal import tf2ss

    return tf2ss(num, den)[:3]


def test_spr_first_order():
    A, B, C = _tf([1.0], [1.0, 1.0])
    f = spr_frequency_check(A, B, C, default_grid(1e-3, 1e3, 50))
    assert f.is_spr and f.hurwitz and f.high_freq > 0
    assert kyp_certificate(A, B, C).feasible


def test_not_spr_nonminimum_phase():
    A, B, C = _tf([1.0, -1.0], [1.0, 2.0, 1.0])
    f = spr_frequency_check(A, B, C, default_grid(1e-3, 1e3, 50))
    assert not f.is_spr and f.min_re < 0
    k = kyp_certificate(A, B, C)
    assert not k.feasible
    assert k.solver == "CLARABEL"


def test_empty_grid():
    A, B, C = _tf([1.0], [1.0, 1.0])
    with pytest.raises(ValueError, match="empty"):
        spr_frequency_check(A, B, C, np.array([]))
    with pytest.raises(ValueError, match="grid"):
        default_grid(10.0, 1.0)
