"""The mass-ratio bound mu* of Damaren 2000, eqs. (21)-(24) (replicate.core.noncollocation)."""
import numpy as np
import pytest

from replicate.core.noncollocation import mass_ratio_bound, mass_ratio_eigenvalues


def test_siso_is_the_mass_ratio_of_eq_21():
    # Damaren 2000 Table 2 row 1: M_nc = J3, M_co = J1 + J2 (g m^2): mu* = 0.973 as printed
    J1, J2, J3 = 0.508, 0.008, 18.725
    assert mass_ratio_bound(J3, J1 + J2 + J3) == pytest.approx(J3 / (J1 + J2 + J3), rel=1e-14)
    assert round(mass_ratio_bound(J3, J1 + J2 + J3), 3) == 0.973


def test_mimo_is_the_infimum_of_the_rayleigh_quotient_eq_24():
    rng = np.random.default_rng(24)
    X = rng.standard_normal((3, 3))
    M_nc = X @ X.T + 0.1 * np.eye(3)
    Y = rng.standard_normal((3, 3))
    M_t = M_nc + Y @ Y.T  # M_co = Y Y^T >= 0
    lam = mass_ratio_eigenvalues(M_nc, M_t)
    assert np.all(np.diff(lam) >= 0) and 0 < lam[0] and lam[-1] < 1
    e = rng.standard_normal((3, 20000))
    q = np.einsum("ik,ij,jk->k", e, M_nc, e) / np.einsum("ik,ij,jk->k", e, M_t, e)
    assert q.min() >= lam[0] - 1e-12  # every Rayleigh quotient lies above the bound ...
    v = np.linalg.solve(np.linalg.cholesky(M_t).T, np.linalg.eigh(np.linalg.inv(np.linalg.cholesky(M_t))
                        @ M_nc @ np.linalg.inv(np.linalg.cholesky(M_t)).T)[1][:, 0])
    assert (v @ M_nc @ v) / (v @ M_t @ v) == pytest.approx(lam[0], rel=1e-10)  # ... and attains it


def test_bad_masses_are_refused():
    with pytest.raises(ValueError, match="positive definite"):
        mass_ratio_bound(1.0, 0.0)
    with pytest.raises(ValueError, match="symmetric"):
        mass_ratio_bound([[1.0, 0.2], [0.0, 1.0]], np.eye(2))
    with pytest.raises(ValueError, match="alike"):
        mass_ratio_bound(np.eye(2), np.eye(3))
