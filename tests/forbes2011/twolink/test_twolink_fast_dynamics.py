"""FastDynamics (replicate.forbes2011.twolink.fast_dynamics, the integrator's arm) against the
reference model (replicate.forbes2011.twolink.model: mass_matrix, f_non, dynamics, tip,
jacobians, forward_rigid), on random states of the arm of Table 3 with other mode counts
and without link 2's slope coupling too.

Tolerance: every entry within ``TOL = 1e-13`` (about 450 eps) times the largest entry of
the reference quantity (M; f_non, or f_non - K q; the tip position, with |rho| ~ 1 m; the
Jacobian). Both sides form the same sums over the same mass points, but in another order
and another frame (link 1's body frame here, the world frame there) and with link 2's
points summed in closed form (modal integrals) or point by point: the results differ by
rounding, of order (number of points, ~36) x eps x the largest term, ~1e-14 relative;
the measured differences are below 3e-15 relative. q'' = M^-1 (...) is held to
``cond(M) TOL`` relative (the first-order bound for a relative perturbation TOL of M and
of the right-hand side; cond(M) is up to ~6e5 with three modes on link 1).
"""
from dataclasses import replace

import numpy as np
import pytest
from numpy.testing import assert_allclose

from replicate.forbes2011.twolink import model as mdl
from replicate.forbes2011.twolink.fast_dynamics import FastDynamics

TOL = 1e-13
#: (elastic coordinates per link, slope coupling) of the arms checked
ARMS = [((2, 2), True), ((2, 2), False), ((1, 1), True), ((3, 2), True)]


def _arm(TP, n_modes, slope):
    return replace(TP.arm(n_modes=n_modes), slope_coupling=slope)


def _states(arm, n=10, seed=3):
    rng = np.random.default_rng(seed)
    return [(rng.normal(size=arm.nq) * 0.3, rng.normal(size=arm.nq)) for _ in range(n)]


def _close(got, want):
    assert_allclose(got, want, rtol=0, atol=TOL * np.abs(want).max())


@pytest.mark.parametrize("n_modes, slope", ARMS)
def test_mass_and_fnon_match_reference(TP, n_modes, slope):
    """mass_and_fnon (link 2 in closed form) and mass_and_fnon_points (link 2 point by point)
    against model.mass_matrix and model.f_non; tip_and_jacobian against model.tip and
    model.jacobians."""
    arm = _arm(TP, n_modes, slope)
    F = FastDynamics(arm)
    for q, qd in _states(arm):
        M0, f0 = mdl.mass_matrix(arm, q), mdl.f_non(arm, q, qd)
        for M, f in (F.mass_and_fnon(q, qd), F.mass_and_fnon_points(q, qd)):
            _close(M, M0)
            _close(f, f0)
        r, J = F.tip_and_jacobian(q)
        Jt, Je = mdl.jacobians(arm, q)
        _close(r, mdl.tip(arm, q))
        _close(J, np.hstack([Jt, Je]))


@pytest.mark.parametrize("n_modes, slope", ARMS)
def test_terms_match_reference(TP, n_modes, slope):
    """FastDynamics.terms (what the tracking loop's right-hand side uses) against the reference
    M, f_non - K q, tip, tip Jacobian, F_r and rho_mu' = J_theta theta' + mu J_e q_e' (eq. 2)."""
    arm = _arm(TP, n_modes, slope)
    F = FastDynamics(arm)
    for i, (q, qd) in enumerate(_states(arm, seed=4)):
        mu = (0.8, 1.0)[i % 2]
        M, Fv, rho, r_F, Jt, rmd = F.terms(np.concatenate([q, qd]), mu)
        _close(M, mdl.mass_matrix(arm, q))
        _close(Fv, mdl.f_non(arm, q, qd) - arm.K @ q)
        J_t, J_e = mdl.jacobians(arm, q)
        _close(rho, mdl.tip(arm, q))
        _close(r_F, mdl.forward_rigid(arm, q[:2]))
        _close(np.reshape(Jt, (2, 2)), J_t)
        _close(rmd, J_t @ qd[:2] + mu * J_e @ qd[2:])


@pytest.mark.parametrize("n_modes, slope", ARMS)
def test_accelerations_match_reference_dynamics(TP, n_modes, slope):
    """q'' from FastDynamics.terms (M q'' = f_non - K q + B_hat tau) against model.dynamics."""
    arm = _arm(TP, n_modes, slope)
    F = FastDynamics(arm)
    rng = np.random.default_rng(5)
    for q, qd in _states(arm, seed=5):
        tau = rng.normal(size=2) * 10.0
        M, Fv, *_ = F.terms(np.concatenate([q, qd]), 1.0)
        rhs = Fv.copy()
        rhs[:2] += tau
        want = mdl.dynamics(arm, q, qd, tau)
        assert_allclose(np.linalg.solve(M, rhs), want, rtol=0,
                        atol=np.linalg.cond(M) * TOL * np.abs(want).max())
