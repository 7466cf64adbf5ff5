import numpy as np
import pytest
from numpy.testing import assert_allclose

from replicate.forbes2012 import design as D
from replicate.forbes2012.results.tracking import reference, simulate


@pytest.mark.parametrize("kind", ["ideal", "filtered"])
@pytest.mark.parametrize("which", ["hybrid", "h2"])
def test_linear_fast_path_equals_general_loop(P, design, kind, which):
    ctrl = design["g2"] if which == "hybrid" else design["g2s"]
    t1, r1, d1 = simulate(P, ctrl, kind)
    t2, r2, d2 = simulate(P, ctrl, kind, general=True)
    assert d1 == d2
    assert t1.size == t2.size
    for k in ("rho", "rho_dot", "u", "y1", "e", "e_dot"):
        assert_allclose(r1[k], r2[k], rtol=1e-7, atol=1e-9)


def test_reference_is_the_printed_quintic(P):
    t = np.array([0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 8.0])
    rho, v, a, th = reference(P, t)
    assert_allclose(th, [-np.pi / 4, 0.0, np.pi / 4, np.pi / 4, np.pi / 4, 0.0, -np.pi / 4, -np.pi / 4],
                    atol=1e-12)
    assert_allclose(rho, P.link.length * th, rtol=1e-12)
    assert v[0] == 0.0 and v[2] == 0.0


def test_testbed_noise_is_seeded(P, design):
    a = simulate(P, design["g2"], "testbed", np.random.default_rng(1))[1]["e"]
    b = simulate(P, design["g2"], "testbed", np.random.default_rng(1))[1]["e"]
    c = simulate(P, design["g2"], "testbed", np.random.default_rng(2))[1]["e"]
    assert_allclose(a, b, rtol=0, atol=0)
    assert not np.allclose(a, c, rtol=0, atol=1e-12)
