import numpy as np
from numpy.testing import assert_allclose

from replicate.core.h2 import closed_loop
from replicate.core.lti import System
from replicate.forbes2011.twolink import controllers as dz
from replicate.forbes2011.twolink import model as mdl
from replicate.forbes2011.twolink import simulate as sm


def test_quintic_boundary_conditions():
    th, thd, thdd = sm.quintic(np.array([0.0, 2.0]), 0.0, 2.0, [0.0, 0.0], [-1.0, 2.0])
    assert_allclose(th, [[0, 0], [-1, 2]], atol=1e-15)
    assert_allclose(thd, 0, atol=1e-15)
    assert_allclose(thdd, 0, atol=1e-12)


def test_rigid_feedforward_is_model_inverse_dynamics(arm):
    coef = sm.rigid_coefficients(arm)
    th, thd, thdd = np.array([0.3, -0.7]), np.array([0.5, -1.2]), np.array([2.0, 1.0])
    q = np.zeros(arm.nq)
    q[:2] = th
    qd = np.zeros(arm.nq)
    qd[:2] = thd
    M, f = mdl.mass_matrix(arm, q), mdl.f_non(arm, q, qd)
    assert_allclose(sm.feedforward(coef, th, thd, thdd), M[:2, :2] @ thdd - f[:2], rtol=1e-10)


def test_energy_conserved_unforced(arm, TP):
    q0 = np.zeros(arm.nq)
    q0[:2] = TP.manoeuvre.theta_b
    q0[2:] = 5e-4
    qd0 = np.zeros(arm.nq)
    qd0[:2] = [0.5, -0.5]
    t, E, nfev, ok = sm.energy_drift(arm, q0, qd0, 0.05, rtol=1e-9, atol=1e-11)
    assert ok
    assert abs(E[-1] - E[0]) / E[0] < 1e-6


def test_closed_loop_tolerance_independent(setup2, TP):
    S = setup2
    Kp = np.diag([300.0, 500.0])
    Ac, Bc, Cc = dz.ritz_mimo(500.0, [50.0], np.eye(2))
    cl = closed_loop(S.plant(Kp), Ac, Bc, Cc)
    kw = dict(mu=0.8, theta_a=TP.manoeuvre.theta_a, theta_b=TP.manoeuvre.theta_b, ta=0.0, tb=0.3, horizon=0.3,
              n_out=31, jac=cl.A)
    a = sm.simulate(S.arm, Kp, System(Ac, Bc, Cc), rtol=1e-4, atol=1e-6, **kw)
    b = sm.simulate(S.arm, Kp, System(Ac, Bc, Cc), rtol=1e-7, atol=1e-9, **kw)
    assert a.success and b.success
    # a 0.3 s slew (much faster than the default): the rtol = 1e-4 run is within 0.05 mm
    assert_allclose(a.rho, b.rho, rtol=0, atol=5e-5)
    # the tip starts at [1, 0] and moves toward theta_b (a 0.3 s slew excites the links: error ~0.1 m)
    assert_allclose(a.rho[0], [1.0, 0.0], atol=1e-12)
    assert a.rho[-1, 1] < -0.4


def test_closed_loop_rhs_matches_reference(arm, TP):
    """The integrator's right-hand side (scalar arithmetic around FastDynamics.terms) against
    the control law of Sec. 3.1 written with the reference model functions."""
    rng = np.random.default_rng(5)
    Kp = np.array([[300.0, 20.0], [20.0, 500.0]])
    Ac, Bc, Cc = dz.ritz_mimo(500.0, [50.0, 3.0], np.array([[1.0, 0.2], [0.2, 0.8]]))
    mv, mu, ta, tb = TP.manoeuvre, 0.8, 0.1, 1.6
    G = System(Ac, Bc, Cc)
    coef = sm.rigid_coefficients(arm)
    for feedback in (True, False):
        rhs, _ = sm.closed_loop_rhs(arm, Kp, G, mu=mu, theta_a=mv.theta_a, theta_b=mv.theta_b, ta=ta, tb=tb,
                                    feedback=feedback)
        for t in (0.05, 0.7, 1.2, 2.0):
            nq = arm.nq
            q, qd = np.r_[-0.1, -0.3, rng.normal(size=nq - 2) * 1e-3], rng.normal(size=nq) * 0.2
            xc = rng.normal(size=Ac.shape[0]) * 1e-2
            thd, thd_dot, thd_ddot = sm.quintic(t, ta, tb, mv.theta_a, mv.theta_b)
            rho_d, rho_d_dot = mdl.forward_rigid(arm, thd), sm._rigid_jacobian(arm, thd) @ thd_dot
            Jt, Je = mdl.jacobians(arm, q)
            rho_mu = mu * mdl.tip(arm, q) + (1 - mu) * mdl.forward_rigid(arm, q[:2])
            tau = sm.feedforward(coef, thd, thd_dot, thd_ddot)
            if feedback:
                tau = tau - Jt.T @ (Kp @ (rho_mu - rho_d) + Cc @ xc)
            y = Jt @ qd[:2] + mu * Je @ qd[2:] - rho_d_dot
            ref = np.concatenate([qd, mdl.dynamics(arm, q, qd, tau), Ac @ xc + Bc @ y])
            got = rhs(t, np.concatenate([q, qd, xc]))
            assert_allclose(got, ref, rtol=1e-9, atol=1e-9 * np.abs(ref).max())
