"""Model of the torsional apparatus: eq. (40), modes, mu*, rigid eigenvalues."""
from dataclasses import replace

import numpy as np
import pytest
from numpy.testing import assert_allclose

from replicate.damaren2000 import model
from replicate.damaren2000.results import model as modal
from replicate.damaren2000.params import Apparatus, load
from replicate.params import ParameterError


@pytest.fixture(scope="module")
def P(damaren_data):
    return load(damaren_data)


def test_mass_matrix_symmetric_positive_definite(P):
    M = model.mass_matrix(P.apparatus)
    assert_allclose(M, M.T, atol=0)
    assert np.linalg.eigvalsh(M).min() > 0


def test_mass_matrix_is_kinetic_energy(P):
    """q' M q' = J1 th1'^2 + J2 th2'^2 + J3 th3'^2 with theta = T q (eq. 40 from the disks)."""
    a = P.apparatus
    T = np.array([[1.0, 0, 0], [1, 1, 0], [1, 1, 1]])
    assert_allclose(model.mass_matrix(a), T.T @ np.diag([a.J1, a.J2, a.J3]) @ T, rtol=1e-14)


def test_modes_are_mass_orthonormal(P):
    a = P.apparatus
    w, Q = model.modes(a)
    M, K = model.mass_matrix(a), model.stiffness_matrix(a)
    assert_allclose(Q.T @ M @ Q, np.eye(2), atol=1e-10)
    assert_allclose(Q.T @ K @ Q, np.diag(w**2), rtol=1e-9, atol=1e-6)  # entries ~1e3..1e6


def test_mu_star_table1(P):
    assert_allclose(P.apparatus.mu_star, 0.973, atol=5e-4)


def test_mu_star_is_exact_passivity_limit_without_disk2(P):
    """With delta M_re = [J2 0] negligible, eq. (21) is the exact limit of the first mode."""
    a = P.apparatus
    assert_allclose(model.mu_passive_limits(a)[0], a.mu_star, atol=5e-4)
    assert np.all(model.modal_residues(a, 0.9 * a.mu_star) > 0)
    assert model.modal_residues(a, 1.0)[0] < 0


def test_rigid_eigenvalues_printed(P):
    a, c = P.apparatus, P.controller
    lam = modal.rigid_eigenvalues(a.M_t, c.Kd, c.Lambda)
    assert_allclose(sorted(lam.imag), [-10.4, 10.4], atol=0.05)
    assert_allclose(lam.real, [-15.7, -15.7], atol=0.05)


def test_rigid_pair_is_in_full_closed_loop(P):
    """At mu* (first-order theory) the full model's rigid pair is within 0.1 % of the
    rigid-body prediction: J2 = 0.008 g m^2 leaves a small residual coupling (delta M_re)."""
    a, c = P.apparatus, P.controller
    ev = np.linalg.eigvals(model.pd_closed_loop(a, a.mu_star, c.Kd, c.Lambda))
    lam = modal.rigid_eigenvalues(a.M_t, c.Kd, c.Lambda)
    assert np.min(np.abs(ev - lam[0])) < 1e-3 * abs(lam[0])


def test_negative_inertia_rejected():
    with pytest.raises(ParameterError, match="J1"):
        Apparatus(J1=-1e-3, J2=1e-5, J3=1e-2, k1=2.8, k2=2.7)


def test_sampled_loop_matches_continuous_for_small_Ts(P):
    """As Ts -> 0 the sampled boundary tends to the continuous one (consistency)."""
    a = replace(P.apparatus, zeta=0.01)
    c = P.controller
    mu = 0.9
    Z = model.sampled_pd_closed_loop(a, mu, c.Kd, c.Lambda, 1e-5, damped=True)
    ev_d = np.log(np.linalg.eigvals(Z).astype(complex)) / 1e-5
    ev_c = np.linalg.eigvals(model.pd_closed_loop(a, mu, c.Kd, c.Lambda, damped=True))
    assert_allclose(np.max(ev_d.real), np.max(ev_c.real), atol=0.05)


def test_zeros_undamped_are_the_transmission_zeros():
    """model.zeros_undamped (modal expansion) against the generalized eigenvalues of the
    state-space Rosenbrock pencil, below and above mu* and above 1."""
    from pathlib import Path

    import numpy as np
    import scipy.linalg as sl

    from replicate.damaren2000 import model
    from replicate.damaren2000.params import load

    a = load(Path(__file__).resolve().parents[2] / "data" / "damaren2000").apparatus
    for mu in (0.3, 0.9, 0.99, 1.05):
        A, B, C = model.state_space(a, mu, friction=False, modal=False)
        R = np.block([[A, B], [C[:1], np.zeros((1, 1))]])
        E = np.zeros((7, 7))
        E[:6, :6] = np.eye(6)
        ev = sl.eigvals(R, E)
        def order(z):
            return np.array(sorted(z, key=lambda x: (round(x.imag, 3), round(x.real, 3))))

        ev = order(ev[np.isfinite(ev)])
        got = order(model.zeros_undamped(a, mu))
        np.testing.assert_allclose(got, ev, rtol=1e-6, atol=1e-6 * 830)
    assert np.max(model.zeros_undamped(a, 0.99).real) < 1e-6 * 830 < np.max(model.zeros_undamped(a, 1.05).real)
