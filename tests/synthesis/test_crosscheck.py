"""Cross-check tier (issue 15 item 2): a certified design passes every independent check,
deliberately wrong controllers fail each."""
import numpy as np
import pytest

from replicate.synthesis import design
from replicate.synthesis.crosscheck import crosscheck


@pytest.fixture(scope="module")
def setup(root):
    P, M = design.load_model(root / "data" / "forbes2011")
    Jb, Kp, K = design.lower_bound(M)
    loop, _ = design.make_loop(M, Kp)
    return loop, design.cold_start(loop, M, Kp, K)


def test_certified_design_passes(setup):
    loop, v = setup
    c = crosscheck(loop, v)
    assert c["passed"], c
    np.testing.assert_allclose(c["J2_impulse"], c["J2_lyapunov"], rtol=1e-3)


def test_pole_across_axis_fails(setup):
    """A controller pole moved into the right half plane: not SPR on the sweep, and the
    loop's J2 is not finite by either route."""
    loop, v = setup
    Ac, b, _, Kp = loop.unpack(v)
    Ac2 = Ac.copy()
    Ac2[0, 0] = -Ac2[0, 0]
    c = crosscheck(loop, loop.pack(Ac2, b, Kp))
    assert not c["spr_frequency"]
    assert not c["passed"]


def test_sign_flip_fails(setup):
    """Positive feedback (the controller's sign flipped through Kp < 0 and b -> b):
    emulate by a negative prewrap: the closed loop is unstable, J2 infinite."""
    loop, v = setup
    Ac, b, _, Kp = loop.unpack(v)
    c = crosscheck(loop, loop.pack(Ac, b, -Kp))
    assert not c["closed_loop_hurwitz"]
    assert not c["J2_agree"]
    assert not c["passed"]
