"""The rank-one residue derivation of replicate.forbes2011.twolink.residues (issue 29,
item 4), checked against independent numpy computations: the state-space frequency
response, a numerical residue at each pole, numpy's eigenvalues, scipy's generalized
eigensolver for the limit pencil, and the mass matrix for the payload Jacobian."""
from dataclasses import replace

import numpy as np
import pytest

from replicate.forbes2011.twolink import model as mdl
from replicate.forbes2011.twolink import residues as rs

MU = 0.8


def _lin(TP, n=2, scale=1.0):
    return mdl.linearize(TP.arm(n_modes=(n, n), payload_scale=scale), np.array(TP.manoeuvre.theta_b), MU)


def _freqresp(lin, w):
    """G(j w) of u -> rho_mu' from the state space by a linear solve (no modal algebra)."""
    nq = lin["M"].shape[0]
    C = np.hstack([np.zeros((2, nq)), np.hstack([lin["J_theta"], MU * lin["J_e"]])])
    A = lin["A"]
    return C @ np.linalg.solve(1j * w * np.eye(A.shape[0]) - A, lin["B"])


@pytest.mark.parametrize("n", [1, 2, 3])
def test_modal_sum_is_the_frequency_response(TP, n):
    """(R4): G(j w) = sum_rigid b b^T / (j w) + sum_k c_k b_k^T j w / (omega_k^2 - w^2)."""
    lin = _lin(TP, n)
    r = rs.modal_residues(lin, MU)
    from scipy.linalg import eigh

    _, Phi = eigh(lin["K"], lin["M"])
    Br = lin["J_theta"] @ Phi[:2, :2]
    for w in (0.7, 13.0, 150.0, 555.0, 2.5e3):
        G = _freqresp(lin, w)
        modal = Br @ Br.T / (1j * w)
        for k in range(r["omega"].size):
            modal = modal + np.outer(r["c"][:, k], r["b"][:, k]) * 1j * w / (r["omega"][k] ** 2 - w**2)
        assert np.allclose(G, modal, rtol=1e-8, atol=1e-12 * np.abs(G).max())


@pytest.mark.parametrize("n", [1, 2, 3])
def test_numerical_residue_is_rank_one_c_b(TP, n):
    """The residue of G at j omega_k, by the trapezoidal contour integral (1 / 2 pi j) of G(s) ds
    over a small circle around the pole (exact for the pole, spectrally accurate for the rest),
    is R_k / 2 = c_k b_k^T / 2, a rank-one matrix."""
    lin = _lin(TP, n)
    r = rs.modal_residues(lin, MU)
    phi = 2 * np.pi * np.arange(32) / 32
    for k, wk in enumerate(r["omega"]):
        rho = 1e-3 * wk
        pts = 1j * wk + rho * np.exp(1j * phi)
        res = sum(_freqresp(lin, s / 1j) * rho * np.exp(1j * f) for s, f in zip(pts, phi)) / phi.size
        ref = 0.5 * np.outer(r["c"][:, k], r["b"][:, k])
        assert np.allclose(res, ref, rtol=1e-7, atol=1e-7 * np.abs(ref).max())
        sv = np.linalg.svd(res, compute_uv=False)
        assert sv[1] <= 1e-5 * sv[0]


def test_state_space_residues_match_modal(TP):
    lin = _lin(TP, 2, 10.0)
    r = rs.modal_residues(lin, MU)
    om, R = rs.state_space_residues(lin, MU)
    assert np.allclose(om, r["omega"], rtol=1e-10)
    for k in range(om.size):
        assert np.allclose(R[k], np.outer(r["c"][:, k], r["b"][:, k]), rtol=1e-8, atol=1e-10)


def test_closed_form_eigenvalues_and_ratio():
    """(R6) against numpy's eigvalsh on random pairs: lambda_min = -|b||c| sin^2(theta/2) and the
    ratio is -tan^2(theta/2); zero only when c is parallel to b with a positive coefficient."""
    rng = np.random.default_rng(29)
    for _ in range(50):
        b, c = rng.standard_normal(2), rng.standard_normal(2)
        th = rs.misalignment(b[:, None], c[:, None])[0]
        ev = np.linalg.eigvalsh(0.5 * (np.outer(c, b) + np.outer(b, c)))
        nb, nc = np.linalg.norm(b), np.linalg.norm(c)
        assert ev[0] == pytest.approx(-nb * nc * np.sin(th / 2) ** 2, abs=1e-12)
        assert ev[1] == pytest.approx(nb * nc * np.cos(th / 2) ** 2, abs=1e-12)
        if ev[1] > 1e-6:
            assert ev[0] / ev[1] == pytest.approx(-np.tan(th / 2) ** 2, rel=1e-9, abs=1e-12)
    b = rng.standard_normal(2)
    for alpha, psd in ((0.3, True), (-0.3, False)):
        ev = np.linalg.eigvalsh(0.5 * (np.outer(alpha * b, b) + np.outer(b, alpha * b)))
        assert (ev[0] >= -1e-15) == psd


def test_c_is_mu_mix_of_b_and_tip(TP):
    """(R7): c_k(mu) = (1 - mu) b_k + mu t_k with t_k = c_k(1), the true tip's modal motion."""
    lin = _lin(TP, 2)
    r08, r1 = rs.modal_residues(lin, MU), rs.modal_residues(lin, 1.0)
    assert np.allclose(r08["b"], r1["b"])
    assert np.allclose(r08["c"], (1 - MU) * r08["b"] + MU * r1["c"], rtol=1e-12, atol=1e-12)


def test_result_ratio_is_tan_half_angle(TP):
    """The pre-issue-29 residue ratio of twolink_model is -tan^2(theta/2) of the worst mode."""
    from replicate.forbes2011.results.twolink_model import residue_asymmetry

    lin = _lin(TP, 2)
    _, ratios = residue_asymmetry(lin, MU)
    th = rs.modal_residues(lin, MU)["theta"]
    assert np.allclose(ratios[2:], -np.tan(th / 2) ** 2, rtol=1e-8, atol=1e-14)


def test_payload_jacobian_is_the_payload_mass(TP):
    """T^T diag(m2, m2, J2) T is the payload's part of the mass matrix."""
    arm = TP.arm()
    q = np.zeros(arm.nq)
    q[:2] = TP.manoeuvre.theta_b
    q[2:] = 1e-3 * np.arange(1, arm.nq - 1)
    bare = replace(arm, m_tip2=0.0, J_tip2=0.0)
    T = mdl.payload_jacobian(arm, q)
    dM = mdl.mass_matrix(arm, q) - mdl.mass_matrix(bare, q)
    assert np.allclose(dM, T.T @ np.diag([arm.m_tip2, arm.m_tip2, arm.J_tip2]) @ T, rtol=1e-10, atol=1e-12)


@pytest.mark.parametrize("n", [1, 2, 3])
def test_limit_pencil_closed_form_against_eig(TP, n):
    """(R9): the closed form against scipy's generalized eigensolver, and the model's payload
    mode at a very large payload (x1e5) against theta* (O(1/s) remainder)."""
    from scipy.linalg import eig

    arm = TP.arm(n_modes=(n, n))
    q0 = np.zeros(arm.nq)
    q0[:2] = TP.manoeuvre.theta_b
    T = mdl.payload_jacobian(arm, q0)
    Jt, Je = mdl.jacobians(arm, q0)
    lim = rs.limit_payload_mode(arm.K, T, arm.m_tip2, arm.J_tip2, Jt, Je, MU)
    lam, V = eig(arm.K, T.T @ np.diag([arm.m_tip2, arm.m_tip2, arm.J_tip2]) @ T)
    fin = [k for k in range(lam.size) if np.isfinite(lam[k]) and 1.0 < abs(lam[k]) < 1e12]
    assert len(fin) == 1
    assert lim["lambda_star"] == pytest.approx(float(lam[fin[0]].real), rel=1e-9)
    v = V[:, fin[0]].real
    th_eig = rs.misalignment((Jt @ v[:2])[:, None], (np.hstack([Jt, MU * Je]) @ v)[:, None])[0]
    assert lim["theta_star"] == pytest.approx(th_eig, rel=1e-9)
    big = rs.modal_residues(_lin(TP, n, 1e5), MU)
    assert big["theta"][0] == pytest.approx(lim["theta_star"], rel=1e-3)
    assert big["omega"][0] ** 2 * 1e5 == pytest.approx(lim["lambda_star"], rel=1e-3)
    assert np.all(np.abs(big["theta"][1:]) < 1e-5)
    assert rs.limit_payload_mode(arm.K, T, arm.m_tip2, 0.0, Jt, Je, MU)["count"] == 0


def test_mass_alone_aligns_every_mode(TP):
    """(R8): with the payload mass alone x1e5 every misalignment is O(1/s) and c_k -> (1 - mu) b_k."""
    arm = TP.arm()
    big = replace(arm, m_tip2=arm.m_tip2 * 1e5)
    r = rs.modal_residues(mdl.linearize(big, np.array(TP.manoeuvre.theta_b), MU), MU)
    assert np.all(np.abs(r["theta"]) < 1e-5)
    assert np.allclose(r["c"], (1 - MU) * r["b"], rtol=1e-3, atol=1e-4 * np.abs(r["b"]).max())


def test_sweep_decisions(TP):
    """The sweep's booleans follow from its numbers (twolink_model.payload_sweep)."""
    from replicate.forbes2011.results import twolink_model as tm

    sw = tm.payload_sweep(TP, TP.manoeuvre.theta_b, MU)
    assert sw["rank_one_identity"] and sw["identity_max_error"] < 1e-7
    assert sw["rate_consistent"] == {"mass_and_inertia": True, "mass_only": True}
    assert sw["limit_passive"] == {"mass_and_inertia": False, "mass_only": True}
    assert sw["worst_theta_decreases"] == {"mass_and_inertia": True, "mass_only": True}
    assert sw["pencil_limit_consistent"]
    for n in ("1", "2", "3"):
        th_star = abs(sw["pencil"][n]["mass_and_inertia"]["theta_star"])
        assert sw["limit_theta_extrapolated"]["mass_and_inertia"][n] == pytest.approx(th_star, rel=1e-3)
        assert abs(sw["limit_theta_extrapolated"]["mass_only"][n]) < tm.LIMIT_BAND * sw["worst_theta"]["mass_only"][n][0]
