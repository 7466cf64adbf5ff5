"""The mass-ratio bound on mu of a noncollocated output (Damaren 2000, eqs. (17), (21)-(24)).

For a flexible system whose noncollocated output ``rho_nc`` sees a dominant mass ``M_nc``
and whose collocated output sees the rest of the rigid mass ``M_co``
(``M_t = M_nc + M_co``, eq. (17)), the map from the input to the mu-tip rate
``rho_mu' = (1 - mu) rho_co' + mu rho_nc'`` is positive real for

    mu < mu* = min_alpha lambda_alpha = inf_e (e^T M_nc e) / (e^T M_t e) < 1,      eq. (24)

where ``lambda_alpha (M_nc + M_co) e_alpha = M_nc e_alpha`` (eq. (22)); for one rigid degree
of freedom ``mu* = M_nc / (M_nc + M_co)`` (eq. (21)). The bound is first order in the mass
correction ``delta M`` and neglects the ``delta M_re`` coupling (the paper's condition
``||delta M_rr C_r^-1 C_e|| >> ||delta M_re||``), so it estimates, not equals, the exact
passivity limit of a given model.

Pure mathematics on arrays: no papers, no files.
"""
from __future__ import annotations

import numpy as np

__all__ = ["mass_ratio_eigenvalues", "mass_ratio_bound"]


def mass_ratio_eigenvalues(M_nc, M_t) -> np.ndarray:
    """The generalized eigenvalues ``lambda_alpha`` of ``lambda M_t e = M_nc e``, eq. (22), ascending.

    Parameters
    ----------
    M_nc : float or array_like, shape (N_r, N_r)
        Noncollocated mass matrix [kg] (symmetric, positive semidefinite).
    M_t : float or array_like, shape (N_r, N_r)
        Total mass matrix ``M_nc + M_co`` [kg] (symmetric, positive definite), eq. (17).

    Returns
    -------
    numpy.ndarray
        ``lambda_alpha`` [-], ascending; each in [0, 1] when ``M_co = M_t - M_nc`` is
        positive semidefinite.

    Raises
    ------
    ValueError
        If the shapes differ, a matrix is not symmetric, or ``M_t`` is not positive definite.

    References
    ----------
    C. J. Damaren, "Passivity and noncollocation in the control of flexible multibody
    systems", J. Dyn. Syst., Meas., Control 122(1) (2000) 11-17, eqs. (17), (22).
    """
    from scipy.linalg import eigh

    A = np.atleast_2d(np.asarray(M_nc, dtype=float))
    B = np.atleast_2d(np.asarray(M_t, dtype=float))
    if A.shape != B.shape or A.shape[0] != A.shape[1]:
        raise ValueError(f"mass_ratio_eigenvalues: M_nc {A.shape} and M_t {B.shape} must be square and alike")
    for name, X in (("M_nc", A), ("M_t", B)):
        if not np.allclose(X, X.T, rtol=1e-12, atol=0.0):
            raise ValueError(f"mass_ratio_eigenvalues: {name} is not symmetric")
    if np.min(np.linalg.eigvalsh(B)) <= 0.0:
        raise ValueError("mass_ratio_eigenvalues: M_t is not positive definite")
    return np.sort(eigh(A, B, eigvals_only=True))


def mass_ratio_bound(M_nc, M_t) -> float:
    """``mu* = min_alpha lambda_alpha`` of eq. (24) (``M_nc / M_t`` for one rigid degree of freedom, eq. (21)).

    Parameters
    ----------
    M_nc, M_t : float or array_like
        As :func:`mass_ratio_eigenvalues` [kg].

    Returns
    -------
    float
        The mass-ratio bound ``mu*`` [-]: the mu-tip map is passive for ``mu < mu*`` to first
        order in ``delta M`` (module docstring).
    """
    return float(mass_ratio_eigenvalues(M_nc, M_t)[0])
