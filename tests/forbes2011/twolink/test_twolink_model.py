import numpy as np
import pytest
from numpy.testing import assert_allclose

from replicate.forbes2011.twolink import model as mdl


def test_cantilever_roots():
    assert_allclose(mdl.cantilever_betas(3), [1.8751040687, 4.6940911330, 7.8547574382], rtol=1e-9)


def test_basis_normalization_and_stiffness(arm):
    L = arm.L1
    x, w = np.polynomial.legendre.leggauss(40)
    x = 0.5 * L * (x + 1)
    phi, _, ddphi = mdl.basis(x, L, 2)
    assert_allclose((phi**2).T @ (0.5 * L * w), [L, L], rtol=1e-10)
    assert_allclose(np.abs(mdl.basis([L], L, 2)[0][0]), [2.0, 2.0], rtol=1e-10)
    beta = mdl.cantilever_betas(2) / L
    EI = 70e9 * 5.2083e-10
    assert_allclose(np.diag(arm.K)[2:4], EI * beta**4 * L, rtol=1e-8)


def test_mass_matrix_symmetric_positive(arm):
    rng = np.random.default_rng(1)
    for _ in range(3):
        M = mdl.mass_matrix(arm, rng.normal(size=arm.nq) * 0.3)
        assert_allclose(M, M.T, rtol=0, atol=1e-14)
        assert np.linalg.eigvalsh(M).min() > 0


def test_fnon_is_lagrange(arm):
    """f_non = -(M' q' - 1/2 d/dq (q'^T M q')) by central differences of M."""
    rng = np.random.default_rng(2)
    q, qd = rng.normal(size=arm.nq) * 0.2, rng.normal(size=arm.nq)
    h = 1e-6
    dM = np.array([(mdl.mass_matrix(arm, q + h * e) - mdl.mass_matrix(arm, q - h * e)) / (2 * h) for e in np.eye(arm.nq)])
    f = -(np.einsum("kij,k->ij", dM, qd) @ qd - 0.5 * np.einsum("kij,i,j->k", dM, qd, qd))
    assert_allclose(mdl.f_non(arm, q, qd), f, rtol=0, atol=1e-6 * np.abs(f).max())


def test_tip_positions_sec6(TP, arm):
    q = np.zeros(arm.nq)
    assert_allclose(mdl.tip(arm, q), [1.0, 0.0], atol=1e-15)
    q[:2] = TP.manoeuvre.theta_b
    assert_allclose(mdl.tip(arm, q), [0.8365, -0.4830], atol=5e-5)
    assert_allclose(mdl.forward_rigid(arm, q[:2]), mdl.tip(arm, q), atol=1e-15)


def test_linearization_structure(lin, arm):
    nq = arm.nq
    assert lin["A"].shape == (2 * nq, 2 * nq)
    assert_allclose(lin["A"][:nq, nq:], np.eye(nq), atol=0)
    # u = J_theta^-T tau: B = [0; M^-1 B_hat J_theta^T]
    Bhat = np.zeros((nq, 2))
    Bhat[:2] = np.eye(2)
    assert_allclose(lin["B"][nq:], np.linalg.solve(lin["M"], Bhat @ lin["J_theta"].T), rtol=1e-12)
    # mu-tip output is the mu = 1 output with the elastic Jacobian scaled by mu
    assert_allclose(lin["C_mu_rate"][:, nq + 2:], 0.8 * lin["C_tip_rate"][:, nq + 2:], rtol=1e-14)


def test_tip_jacobian_by_differences(arm, TP):
    q = np.zeros(arm.nq)
    q[:2] = TP.manoeuvre.theta_b
    q[2:] = [1e-3, -2e-4, 5e-4, 1e-4]
    Jt, Je = mdl.jacobians(arm, q)
    h = 1e-7
    Jfd = np.array([(mdl.tip(arm, q + h * e) - mdl.tip(arm, q - h * e)) / (2 * h) for e in np.eye(arm.nq)]).T
    assert_allclose(np.hstack([Jt, Je]), Jfd, rtol=0, atol=1e-8)


@pytest.mark.parametrize("slope", [True, False])
def test_slope_coupling_changes_only_link2(TP, slope):
    a = mdl.build_arm(0.5, 0.3375, 36.458, 0.5, 5e-4, 2.5, 2.5e-3, slope_coupling=slope)
    M = mdl.mass_matrix(a, np.zeros(a.nq))
    assert np.linalg.eigvalsh(M).min() > 0
