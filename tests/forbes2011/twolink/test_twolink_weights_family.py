"""The two-link position-noise weight family (issue 12, item 4; option weights_family):
the Kp-dependent B1 block and its gradient, the scale, and a bad option."""
from pathlib import Path

import numpy as np
import pytest

from replicate.runtime.result import ComputeError
from replicate.forbes2011.twolink import evaluation
from replicate.forbes2011.twolink import controllers as dz
from replicate.forbes2011.twolink.gradients import ritz_fixed_partial_grad
from replicate.core.j2opt import closed_loop_objective

DATA = Path(__file__).resolve().parents[3] / "data" / "forbes2011"


@pytest.fixture(scope="module")
def S():
    return evaluation.setup(DATA, {"weights_family": "position_noise", "weight_scale": 0.5})


def test_position_noise_block(S):
    Kp = np.diag([80.0, 120.0])
    P = S.plant(Kp)
    assert S.W.sigma_p == S.W.sigma_n and P.B1.shape[1] == 6 and P.D21.shape[1] == 6
    assert np.allclose(P.B1[:, 4:6], -S.W.sigma_p * S.lin["B"] @ Kp)
    assert S.W.sigma_tau == pytest.approx(0.5 * evaluation.setup(DATA).W.sigma_tau)


def test_kp_gradient_includes_the_noise_block(S):
    a, h = 105.4056, [122.2541, 49.1886, 72.1574]
    x = np.concatenate([dz.chol2_inverse(np.eye(2)), dz.chol2_inverse(np.diag([80.0, 120.0]))])
    o = closed_loop_objective(dz.ritz_fixed_build(S.lin, S.W, a, h),
                              partial_grad=ritz_fixed_partial_grad(S.lin, S.W, a, h))
    _, g = o.value_and_grad(x)
    for k in range(3, 6):
        e = np.zeros(6)
        e[k] = 1e-6
        fd = (o.value(x + e) - o.value(x - e)) / 2e-6
        assert g[k] == pytest.approx(fd, rel=3e-3)


def test_previous_family_option():
    S0 = evaluation.setup(DATA, {"weights_family": "torque_noise"})
    assert S0.W.sigma_p == 0.0 and S0.plant(np.eye(2)).B1.shape[1] == 4


def test_bad_family_option():
    with pytest.raises(ComputeError, match="option weights_family"):
        evaluation.setup(DATA, {"weights_family": "wind"})
