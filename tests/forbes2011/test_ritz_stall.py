"""The Ritz stall (issue 12, item 3): the basis identity of eq. (6) and the stationarity of
the padded start h_{n+1} = 0 at an order-n optimum (table2 docstring)."""
import numpy as np
import pytest

from replicate.forbes2011 import controllers
from replicate.forbes2011 import optimize


def test_basis_derivative_identity():
    """d phi_k / da = [-(k-1) phi_{k-1} - phi_k + k phi_{k+1}] / (2a), phi_k = (s-a)^(k-1)/(s+a)^k."""
    a, w = 37.0, np.logspace(-1, 4, 50)
    s = 1j * w
    phi = lambda k, a: (s - a) ** (k - 1) / (s + a) ** k  # noqa: E731
    for k in range(1, 6):
        h = 1e-6 * a
        d = (phi(k, a + h) - phi(k, a - h)) / (2 * h)
        rhs = (-(k - 1) * (phi(k - 1, a) if k > 1 else 0) - phi(k, a) + k * phi(k + 1, a)) / (2 * a)
        assert np.allclose(d, rhs, rtol=1e-6, atol=1e-12)


def test_j2_derivative_identity(P, M):
    """At any order-(n+1) point: dJ/da = (1/2a) sum_k h_k [-(k-1) dJ/dh_{k-1} - dJ/dh_k + k dJ/dh_{k+1}],
    so at an order-n optimum padded with h_{n+1} = 0 (dJ/dh_k = 0, k <= n, dJ/da = 0),
    dJ/da = n h_n/(2a) dJ/dh_{n+1} = 0 forces dJ/dh_{n+1} = 0: the padded start is stationary."""
    r = P.table2[2]
    x = np.array(list(r.h) + [0.0, r.a, r.Kp])
    J, g = optimize.ritz_objective(M, x)
    h, a = x[:-2], x[-2]
    gh = g[:-2]
    n1 = h.size
    rhs = sum(h[k - 1] * (-(k - 1) * (gh[k - 2] if k > 1 else 0) - gh[k - 1] + (k * gh[k] if k < n1 else 0))
              for k in range(1, n1 + 1)) / (2 * a)
    # the k = n1 term would need dJ/dh_{n1+1}, but h_{n1} = 0 multiplies it
    assert g[-2] == pytest.approx(rhs, rel=1e-6)


def test_padded_start_is_stationary(single_results, P, M):
    """At the re-optimized n = 3 design of the primary family, the order-4 gradient at the padded start
    vanishes (to the optimizer's tolerance) relative to the gradient at the printed row 4."""
    x3 = np.asarray(single_results["table2"].values["h_optimized"][2] + [single_results["table2"].values["a_optimized"][2],
                    single_results["table2"].values["Kp_optimized"][2]])
    x4 = np.concatenate([x3[:-2], [0.0], x3[-2:]])
    _, g = optimize.ritz_objective(M, x4)
    r4 = P.table2[3]
    _, g_pub = optimize.ritz_objective(M, np.array(list(r4.h) + [r4.a, r4.Kp]))
    scale = np.abs(x4) + 1.0
    assert abs(g[3] * scale[3]) < 1e-3 * np.max(np.abs(g_pub * (np.abs(np.array(list(r4.h) + [r4.a, r4.Kp])) + 1)))


def test_escape_starts_leave_the_padded_point(P, single_results):
    """The escape starts differ from the stationary padded start in h_{n+1} and a, and J2_escape is
    reported separately from J2_optimized (which stays the best of the paper's starts)."""
    from replicate.forbes2011.results import table2

    v = single_results["table2"].values
    x1 = np.asarray(v["h_optimized"][0] + [v["a_optimized"][0], v["Kp_optimized"][0]])
    for x0 in table2.escape_starts(x1):
        assert x0.size == 4 and x0[1] != 0 and x0[2] != x1[1]
    v = single_results["ritz_escape"].values
    assert v["J2_escape"][0] is None and len(v["J2_escape"]) == 5
    from replicate.core.decide import J2_BAND

    for j, e, low in zip(v["J2_optimized"][1:], v["J2_escape"][1:], v["escape_lowers"][1:]):
        assert low == (e is not None and e < j - J2_BAND * j)
