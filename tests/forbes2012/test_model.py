import numpy as np
import pytest
from numpy.testing import assert_allclose

from replicate.forbes2012 import model


def test_clamped_limit_matches_euler_bernoulli(P):
    # a very heavy hub and no payload: clamped-free beam, omega_1 = 1.8751^2 sqrt(EI / (rhoA L^4))
    link = P.link
    b = model.Beam(link.length, link.EI, link.rhoA, 1e6, 1e-12, 0.0, 16)
    w = model.natural_frequencies(b, 2)
    beta = np.array([1.8751040687, 4.6940911330])
    exact = beta**2 * np.sqrt(link.EI / (link.rhoA * link.length**4))
    assert_allclose(w, exact, rtol=1e-4)


def test_fe_converged(P):
    b12 = P.beam()
    b24 = model.Beam(**{**b12.__dict__, "n_elements": 24})
    assert_allclose(model.natural_frequencies(b12, 2), model.natural_frequencies(b24, 2), rtol=1e-6)


def test_rigid_mode_and_mass_normalization(P):
    w, Q = model.modes(P.beam())
    M, K, _, _ = model.fe_matrices(P.beam())
    assert w[0] == 0.0
    assert_allclose(Q.T @ M @ Q, np.eye(M.shape[0]), atol=1e-9)


def test_residue_vanishes_at_mu_limit(P):
    b = P.beam()
    lim = model.mu_passive_limits(b, 2)
    for a, mu in enumerate(lim, start=1):
        assert model.modal_residues(b, mu)[a] == pytest.approx(0.0, abs=1e-12)
        assert model.modal_residues(b, mu + 0.01)[a] < 0


def test_g1star_is_s_times_gp_and_g1_is_f_times_gp(P):
    from replicate.forbes2012.design import plants

    pl = plants(P)
    w = np.logspace(-1, 3, 50)
    gp = model.freqresp(pl.gp, w)
    assert_allclose(model.freqresp(pl.g1star, w), 1j * w * gp, rtol=1e-9)
    wf, zf = P.loop.omega_f, P.loop.zeta_f
    f = 1j * w * wf**2 / ((1j * w) ** 2 + 2 * zf * wf * 1j * w + wf**2)
    assert_allclose(model.freqresp(pl.g1, w), f * gp, rtol=1e-9)


def test_freqresp_matches_direct_solve(P):
    from replicate.forbes2012.design import plants

    g = plants(P).g1
    w = np.array([0.3, 8.25, 19.3, 66.0, 500.0])
    direct = [(g.C @ np.linalg.solve(1j * x * np.eye(g.n_states) - g.A, g.B))[0, 0] for x in w]
    assert_allclose(model.freqresp(g, w), direct, rtol=1e-9)


def test_model_result(P, data_dir):
    from replicate.forbes2012.results.model import compute

    v = compute({}, data_dir).values
    assert_allclose(v["natural_frequencies"], [19.5, 66.0], rtol=1e-6)
    assert v["natural_frequencies_printed"][0] == pytest.approx(43.73, abs=0.01)
    assert v["g1star_is_pr"] is False and v["all_residues_nonnegative"] is False
    assert all(0 < m < P.loop.mu for m in v["mu_passive_limit"])
