"""Two-link MIMO form of the synthesis (config option; the full run is slow)."""
import numpy as np
import pytest

from replicate.runtime.result import ComputeError
from replicate.synthesis import twolink
from replicate.synthesis.design import certify, modal_transform
from replicate.synthesis.lmi import AffineLoop, synthesize_qn


@pytest.fixture(scope="module")
def setup(root):
    from replicate.forbes2011.twolink import evaluation

    S = evaluation.setup(root / "data" / "forbes2011")
    Kp = np.array([[80.0, 5.0], [5.0, 120.0]])
    A = S.plant(Kp).A
    loop = AffineLoop.from_symmetric_kp(S.plant, Kp, A.shape[0], modal_transform(A))
    return S, loop, Kp


def test_affine_in_kp_and_rescaling_keeps_J2(setup):
    from replicate.core.h2 import closed_loop, h2_norm

    S, loop, Kp = setup
    Ac, b, _, _ = loop.unpack(twolink.cold_start(loop, S, Kp, twolink._lqg(S, Kp)[1]))
    K2 = np.array([[60.0, -10.0], [-10.0, 150.0]])
    v = loop.pack(Ac, b, K2)
    Ac2, Bc, Cc, K_back = loop.unpack(v)
    np.testing.assert_allclose(K_back, K2, rtol=0, atol=0)
    cl = closed_loop(S.plant(K2), Ac2, Bc, Cc)
    # rtol 1e-4: a lightly damped 24-state loop (J2 ~ 1e4, poles 1 to 1600 rad/s); Lyapunov
    # solves in the original coordinates (A entries over ~5 decades) and in the modal ones
    # differ by ~7e-6 (measured), a rescaling bug would differ by O(1)
    np.testing.assert_allclose(loop.J2(v), h2_norm(cl.A, cl.B, cl.C), rtol=1e-4)
    assert certify(loop, v)["certified"]


def test_non_affine_plant_is_rejected(setup):
    S, loop, Kp = setup
    with pytest.raises(ComputeError, match="not affine"):
        AffineLoop.from_symmetric_kp(lambda K: S.plant(K @ K / 100.0), Kp, loop.n)


@pytest.mark.slow
def test_qn_steps_decrease(setup):
    """(slow: the first quasi-Newton solve compiles a 171-variable parametrized problem)"""
    S, loop, Kp = setup
    Jb, Kp0, K = twolink.lower_bound(S)
    v0 = twolink.cold_start(loop, S, Kp0, K)
    r = synthesize_qn(loop, v0, max_iter=3)
    h = r.J2_history
    assert all(b <= a for a, b in zip(h, h[1:])) and h[-1] < h[0]
    assert h[-1] >= Jb


@pytest.mark.slow
def test_run(root, require_built):
    require_built("forbes2011", "twolink_full_order", "twolink_decoupled", "table4")  # twolink.best_nlp reads them
    r = twolink.run(root / "data" / "forbes2011", root / "results" / "forbes2011", qn_iter=30)
    assert r["twolink_certified"]
    assert r["twolink_J2_lower_bound"] <= r["twolink_J2_certified"] < r["twolink_J2_cold_start"]
