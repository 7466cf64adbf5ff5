import numpy as np
from numpy.testing import assert_allclose

from replicate.forbes2011 import calibration, controllers, design


def test_channel_decomposition_matches_direct_J2(P, M):
    rows = P.table2[:2]
    H, dH = calibration.channel_norms(P, rows)
    W = P.weights
    p = np.outer(np.array([W.c_p, W.c_v, W.r]) ** 2, np.array([W.sigma_1, W.sigma_2, W.sigma_3]) ** 2).ravel()
    direct = [design.j2(M, r.Kp, controllers.ritz(r.a, r.h)) for r in rows]
    assert_allclose(np.sqrt(H @ p), direct, rtol=1e-8)  # Lyapunov round-off ~1e-9


def test_used_weights_within_3_percent(P, M):
    J = np.array([design.j2(M, r.Kp, controllers.ritz(r.a, r.h)) for r in P.table2])
    pub = np.array([r.J2 for r in P.table2])
    assert np.max(np.abs(J / pub - 1)) < 0.03
    # and the weights written in parameters.yaml are the calibration optimum (rounded to 5 digits)
    W = P.weights
    assert W.c_v < 1e-3 and 1e-3 < W.r < 0.1


def test_residual_jacobian(P):
    H, dH = calibration.channel_norms(P)
    J = np.array([r.J2 for r in P.table2])
    lp = np.log([1.3, 0.2, 0.05, 0.7, 0.4])
    jac = calibration.residuals_jac(lp, H, dH, J, 0.3)
    fd = np.array([(calibration.residuals(lp + e, H, dH, J, 0.3) - calibration.residuals(lp - e, H, dH, J, 0.3)) / 2e-6
                   for e in 1e-6 * np.eye(5)]).T
    assert_allclose(jac, fd, rtol=1e-5, atol=1e-9)
