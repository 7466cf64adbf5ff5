import numpy as np
from numpy.testing import assert_allclose

from replicate.forbes2011 import controllers
from replicate.forbes2011.results import calibration
from replicate.forbes2011 import optimize


def test_channel_decomposition_matches_direct_J2(P, M):
    rows = P.table2[:2]
    H, dH = calibration.channel_norms(P, rows)
    p = calibration.weight_vector(P.weights)
    direct = [optimize.j2(M, r.Kp, controllers.ritz(r.a, r.h)) for r in rows]
    assert_allclose(np.sqrt(H @ p), direct, rtol=1e-8)  # Lyapunov round-off ~1e-9


def test_used_weights_within_3_percent(P, M):
    J = np.array([optimize.j2(M, r.Kp, controllers.ritz(r.a, r.h)) for r in P.table2])
    pub = np.array([r.J2 for r in P.table2])
    assert np.max(np.abs(J / pub - 1)) < 0.03


def test_parameters_yaml_holds_the_fit_of_every_family(P):
    # the weights written in parameters.yaml 'families' are each family's calibration optimum
    H, dH = calibration.channel_norms(P)
    J = np.array([r.J2 for r in P.table2])
    for f in P.families:
        lp, _, _ = calibration.fit_weights(H, dH, J, 8, 0, fixed=calibration.fixed_of(f.channels))
        fitted = calibration._weights_dict(lp)
        for k in calibration.NAMES:
            assert abs(getattr(f.weights, k) - fitted[k]) <= 1e-3 * max(fitted[k], 1e-12), (f.name, k)
    assert P.weights == P.family(P.primary).weights


def test_residual_jacobian(P):
    H, dH = calibration.channel_norms(P)
    J = np.array([r.J2 for r in P.table2])
    lp = np.log([1.3, 0.2, 0.05, 0.7, 0.4, 2.0])
    jac = calibration.residuals_jac(lp, H, dH, J, 0.3)
    fd = np.array([(calibration.residuals(lp + e, H, dH, J, 0.3) - calibration.residuals(lp - e, H, dH, J, 0.3)) / 2e-6
                   for e in 1e-6 * np.eye(6)]).T
    assert_allclose(jac, fd, rtol=1e-5, atol=1e-9)
