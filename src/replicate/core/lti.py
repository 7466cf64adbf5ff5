"""Linear time-invariant systems: the one frequency response, the spectral abscissa and the
diagonal (similarity) balancing used by every paper.

Paper-agnostic and numpy-only at import time (figure modules evaluate saved systems with
:func:`freqresp`); scipy is imported inside the functions that need it.

References
----------
K. Zhou, J. C. Doyle, K. Glover, Robust and Optimal Control, 1996, Ch. 3 (state-space
transfer matrices).
"""
from __future__ import annotations

import numpy as np

__all__ = ["freqresp", "spectral_abscissa", "diagonal_balance", "EIG_COND_MAX"]

#: the modal (eigenvector) path of :func:`freqresp` is used when cond(V) is below this
EIG_COND_MAX = 1e8


def _matrices(A, B, C, D):
    A = np.atleast_2d(np.asarray(A, dtype=float))
    n = A.shape[0]
    B = np.asarray(B, dtype=float)
    B = B.reshape(n, 1) if B.ndim < 2 else B
    C = np.asarray(C, dtype=float)
    C = C.reshape(1, n) if C.ndim < 2 else C
    if D is None:
        D = np.zeros((C.shape[0], B.shape[1]))
    else:
        D = np.asarray(D, dtype=float)
        D = D.reshape(C.shape[0], B.shape[1]) if D.size == C.shape[0] * B.shape[1] else np.atleast_2d(D)
    if A.shape != (n, n) or B.shape[0] != n or C.shape[1] != n or D.shape != (C.shape[0], B.shape[1]):
        raise ValueError(f"inconsistent state-space shapes: A {A.shape}, B {B.shape}, C {C.shape}, D {D.shape}")
    return A, B, C, D


def freqresp(A, B, C, D, omega, *, method: str = "auto") -> np.ndarray:
    """Frequency response ``G(j omega) = C (j omega I - A)^-1 B + D``.

    Parameters
    ----------
    A, B, C : array_like
        State-space matrices, shapes (n, n), (n, m), (p, n); a 1-D ``B`` is a column and a
        1-D ``C`` a row (SISO).
    D : array_like or None
        Feedthrough, shape (p, m); None means zero.
    omega : array_like
        Frequencies [rad/s] (a scalar is one frequency).
    method : {"auto", "eig", "solve"}
        ``"eig"``: one eigendecomposition ``A = V diag(lambda) V^-1`` for the whole grid and
        the modal sum ``G = sum_k (C V)[:, k] (V^-1 B)[k, :] / (j omega - lambda_k) + D``
        (fast on dense grids; exact to ~cond(V) eps).
        ``"solve"``: one linear solve ``(j omega I - A) X = B`` per frequency (any A, also
        defective ones such as a double pole at the origin). ``"auto"`` takes ``"eig"``
        when cond(V) < :data:`EIG_COND_MAX`, else ``"solve"``.

    Returns
    -------
    G : ndarray, complex, shape (len(omega), p, m)
    """
    A, B, C, D = _matrices(A, B, C, D)
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    if omega.size == 0:
        raise ValueError("frequency grid is empty")
    if method not in ("auto", "eig", "solve"):
        raise ValueError(f"freqresp method must be 'auto', 'eig' or 'solve', got {method!r}")
    if method != "solve":
        lam, V = np.linalg.eig(A)
        if method == "eig" or np.linalg.cond(V) < EIG_COND_MAX:
            Ct = C @ V
            Bt = np.linalg.solve(V, B)
            s = 1j * omega[:, None] - lam[None, :]
            return np.einsum("pk,wk,km->wpm", Ct, 1.0 / s, Bt) + D[None]
    n = A.shape[0]
    return np.array([C @ np.linalg.solve(1j * w * np.eye(n) - A, B) + D for w in omega])


def spectral_abscissa(A) -> float:
    """``max Re(eig(A))`` [1/s]: A is Hurwitz iff it is negative."""
    return float(np.max(np.linalg.eigvals(np.asarray(A, dtype=float)).real))


def diagonal_balance(A) -> np.ndarray:
    """Diagonal ``t`` of LAPACK's balancing similarity ``T = diag(t)`` of A (no permutation):
    ``T^-1 A T`` has rows and columns of comparable norm. The entries are powers of two, so
    ``(T^-1 A T, T^-1 B, C T)`` is computed without rounding."""
    from scipy.linalg import matrix_balance

    _, T = matrix_balance(np.asarray(A, dtype=float), permute=False)
    return np.diag(T).copy()

