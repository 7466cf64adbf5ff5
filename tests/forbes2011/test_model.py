from dataclasses import replace

import numpy as np
import pytest
from numpy.testing import assert_allclose

from replicate.forbes2011 import controllers
from replicate.forbes2011 import optimize
from replicate.forbes2011 import model as mdl


def test_clamped_frequencies_match_beam_equation(P):
    # Ritz with the exact clamped-tip-mass eigenfunctions reproduces beta^2 sqrt(EI / rho)
    bL = mdl.mode_betas(P.link.m_tip / P.link.m, 2)
    assert_allclose(mdl.clamped_frequencies(P.link, P.disc), bL ** 2 * np.sqrt(P.link.EI / P.link.rho), rtol=1e-9)
    # no tip mass: the classical 1.8751 and 4.6941
    assert_allclose(mdl.mode_betas(0.0, 2), [1.8751041, 4.6940911], rtol=1e-7)


def test_mass_matrix_spd_and_rigid_inertia(P):
    M, K, Je = mdl.mass_stiffness(P.link, P.disc)
    assert_allclose(M, M.T, atol=1e-14)
    assert np.all(np.linalg.eigvalsh(M) > 0)
    assert_allclose(M[0, 0], 3.125e-4 + 1 / 3 + 1.5, rtol=1e-12)
    assert_allclose(Je, [1.0, 1.0], rtol=1e-12)  # tip_unit normalization
    assert np.all(K[0] == 0)


def test_order_six_and_frequency_convergence(P):
    assert mdl.Model(P.link, P.disc, P.mu, P.weights).n_states == 6
    w = [mdl.natural_frequencies(P.link, replace(P.disc, n_elastic=n))[0] for n in (2, 4, 6)]
    assert abs(w[1] - w[2]) < abs(w[0] - w[1])  # converging
    assert_allclose(w[2], 19.5138, rtol=1e-4)


def test_J2_independent_of_normalization(P):
    # the weights act on physical signals only, so the basis scaling must not change J2
    r = P.table2[2]
    c = controllers.ritz(r.a, r.h)
    J = [optimize.j2(mdl.Model(P.link, replace(P.disc, normalization=nz), P.mu, P.weights), r.Kp, c)
         for nz in ("tip_unit", "mass")]
    assert_allclose(J[0], J[1], rtol=1e-9)  # Lyapunov round-off (1.2e-10 with the position-noise column)


def test_affine_plant_matches_direct(P, M):
    G1 = M.plant(2.7)
    G2 = mdl.generalized_plant(P.link, P.disc, P.mu, 2.7, P.weights)
    for k in ("A", "B1", "B2", "C1", "C2", "D12", "D21"):
        assert_allclose(getattr(G1, k), getattr(G2, k), atol=1e-12)


def test_structure_assumptions(M):
    G = M.plant(3.0)
    assert_allclose(G.D12.T @ G.C1, 0, atol=0)  # assumption 3
    assert_allclose(G.D21 @ G.B1.T, 0, atol=0)  # assumption 4
    assert G.D12.T @ G.D12 > 0 and G.D21 @ G.D21.T > 0


def test_bad_Kp(M):
    with pytest.raises(ValueError, match="Kp"):
        M.plant(-1.0)


def test_initial_state_maps_to_pi_over_4(P):
    x0 = mdl.initial_state(P.link, P.disc, np.pi / 4, 1.0)
    _, _, _, tip_pos, tip_rate, _ = mdl.plant_state_space(P.link, P.disc, P.mu)
    assert_allclose([tip_pos @ x0, tip_rate @ x0], [[np.pi / 4], [1.0]], rtol=1e-14)
