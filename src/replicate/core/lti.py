"""Linear time-invariant systems: the one frequency response, the spectral abscissa, the
Lyapunov solver, the diagonal (similarity) balancing and the balanced realization used by
every paper.

Paper-agnostic and numpy-only at import time (figure modules evaluate saved systems with
:func:`freqresp`); scipy is imported inside the functions that need it.

References
----------
K. Zhou, J. C. Doyle, K. Glover, Robust and Optimal Control, 1996, Ch. 3 (state-space
transfer matrices).
"""
from __future__ import annotations

import numpy as np

__all__ = ["freqresp", "FrequencyResponse", "evalfr", "spectral_abscissa", "lyap", "diagonal_balance",
           "balanced_realization", "EIG_COND_MAX"]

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


class FrequencyResponse:
    """``G(j omega) = C (j omega I - A)^-1 B + D`` of one system, prepared once for many
    evaluations (the margin searches call it at single frequencies many times).

    Parameters
    ----------
    A, B, C : array_like
        State-space matrices, shapes (n, n), (n, m), (p, n); a 1-D ``B`` is a column and a
        1-D ``C`` a row (SISO).
    D : array_like or None
        Feedthrough, shape (p, m); None means zero.
    method : {"auto", "eig", "solve"}
        ``"eig"``: one eigendecomposition ``A = V diag(lambda) V^-1`` (done here, once) and
        the modal sum ``G = sum_k (C V)[:, k] (V^-1 B)[k, :] / (j omega - lambda_k) + D``
        (fast on dense grids; exact to ~cond(V) eps).
        ``"solve"``: one linear solve ``(j omega I - A) X = B`` per frequency (any A, also
        defective ones such as a double pole at the origin). ``"auto"`` takes ``"eig"``
        when cond(V) < :data:`EIG_COND_MAX`, else ``"solve"``.

    Calling the object with frequencies ``omega`` [rad/s] (a scalar is one frequency)
    returns ``G``, complex, shape (len(omega), p, m).
    """

    def __init__(self, A, B, C, D=None, *, method: str = "auto"):
        if method not in ("auto", "eig", "solve"):
            raise ValueError(f"freqresp method must be 'auto', 'eig' or 'solve', got {method!r}")
        self.A, self.B, self.C, self.D = _matrices(A, B, C, D)
        self.modal = None
        if method != "solve":
            lam, V = np.linalg.eig(self.A)
            if method == "eig" or np.linalg.cond(V) < EIG_COND_MAX:
                self.modal = (lam, self.C @ V, np.linalg.solve(V, self.B))
        #: the method used: "eig" or "solve"
        self.method = "solve" if self.modal is None else "eig"

    def __call__(self, omega) -> np.ndarray:
        omega = np.atleast_1d(np.asarray(omega, dtype=float))
        if omega.size == 0:
            raise ValueError("frequency grid is empty")
        if self.modal is not None:
            lam, Ct, Bt = self.modal
            s = 1j * omega[:, None] - lam[None, :]
            return np.einsum("pk,wk,km->wpm", Ct, 1.0 / s, Bt) + self.D[None]
        return evalfr(self.A, self.B, self.C, self.D, 1j * omega)


def freqresp(A, B, C, D, omega, *, method: str = "auto") -> np.ndarray:
    """Frequency response ``G(j omega) = C (j omega I - A)^-1 B + D`` on ``omega`` [rad/s].

    One call of :class:`FrequencyResponse` (which documents ``A, B, C, D`` and ``method``).

    Returns
    -------
    G : ndarray, complex, shape (len(omega), p, m)
    """
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    if omega.size == 0:
        raise ValueError("frequency grid is empty")
    return FrequencyResponse(A, B, C, D, method=method)(omega)


def evalfr(A, B, C, D, s) -> np.ndarray:
    """Transfer matrix ``G(s) = C (s I - A)^-1 B + D`` at complex points ``s`` by one linear
    solve per point (also off the imaginary axis).

    Returns
    -------
    G : ndarray, complex, shape (len(s), p, m)
    """
    A, B, C, D = _matrices(A, B, C, D)
    s = np.atleast_1d(np.asarray(s, dtype=complex))
    n = A.shape[0]
    return np.array([C @ np.linalg.solve(z * np.eye(n) - A, B) + D for z in s])


def spectral_abscissa(A) -> float:
    """``max Re(eig(A))`` [1/s]: A is Hurwitz iff it is negative."""
    return float(np.max(np.linalg.eigvals(np.asarray(A, dtype=float)).real))


#: LAPACK routines and workspace sizes of :func:`lyap` (per order n), looked up once
_LYAP_LAPACK: dict = {}
_LYAP_LWORK: dict = {}


def _no_sort(x, y=None):
    return None


def lyap(A, Q) -> np.ndarray:
    """The solution X of ``A X + X A^T = Q`` (real, square).

    The same LAPACK calls on the same operands as ``scipy.linalg.solve_continuous_lyapunov``
    (Schur form of A by ``dgees`` with the optimal workspace, ``F = U^T Q U``, ``dtrsyl``,
    ``X = U Y U^T``), so the result is bit-identical to it (tests/core/test_lti.py), without
    its per-call validation, LAPACK lookup and workspace query: the J2 gradients of the
    optimizers solve tens of thousands of small Lyapunov equations per job (~40-70 us saved
    of 80-250 us each at n = 6-20). Non-float64, empty or non-square input, and a Schur
    failure, go to SciPy itself; non-finite input raises ``ValueError`` as SciPy's does.
    """
    a, q = np.asarray(A), np.asarray(Q)
    if (a.dtype != np.float64 or q.dtype != np.float64 or a.ndim != 2 or a.shape[0] != a.shape[1]
            or a.shape != q.shape or a.size == 0):
        from scipy.linalg import solve_continuous_lyapunov

        return solve_continuous_lyapunov(a, q)
    if not (np.isfinite(a).all() and np.isfinite(q).all()):
        raise ValueError("array must not contain infs or NaNs")
    if not _LYAP_LAPACK:
        from scipy.linalg import get_lapack_funcs

        _LYAP_LAPACK["gees"], _LYAP_LAPACK["trsyl"] = get_lapack_funcs(("gees", "trsyl"), (a,))
    gees, trsyl = _LYAP_LAPACK["gees"], _LYAP_LAPACK["trsyl"]
    n = a.shape[0]
    lwork = _LYAP_LWORK.get(n)
    if lwork is None:
        lwork = _LYAP_LWORK[n] = gees(_no_sort, a, lwork=-1)[-2][0].real.astype(np.int_)
    res = gees(_no_sort, a, lwork=lwork, overwrite_a=False, sort_t=0)
    if res[-1] != 0:
        from scipy.linalg import solve_continuous_lyapunov

        return solve_continuous_lyapunov(a, q)  # SciPy's own message for the failure
    r, u = res[0], res[-3]
    # the expressions of SciPy's solver, so the BLAS calls see the same operands and layouts
    f = u.conj().T.dot(q.dot(u))
    y, scale, info = trsyl(r, r, f, tranb="T")
    if info < 0:
        raise ValueError(f"?TRSYL exited with the internal error \"illegal value in argument number {-info}.\"")
    if info == 1:
        import warnings

        warnings.warn('Input "a" has an eigenvalue pair whose sum is very close to or exactly zero. The '
                      "solution is obtained via perturbing the coefficients.", RuntimeWarning, stacklevel=2)
    y *= scale
    return u.dot(y).dot(u.conj().T)


def diagonal_balance(A) -> np.ndarray:
    """Diagonal ``t`` of LAPACK's balancing similarity ``T = diag(t)`` of A (no permutation):
    ``T^-1 A T`` has rows and columns of comparable norm. The entries are powers of two, so
    ``(T^-1 A T, T^-1 B, C T)`` is computed without rounding."""
    from scipy.linalg import matrix_balance

    _, T = matrix_balance(np.asarray(A, dtype=float), permute=False)
    return np.diag(T).copy()



def balanced_realization(A, B, C, tol: float = 1e-10):
    """Balanced realization (equal, diagonal Gramians; square-root method) of a stable
    system, truncated to the Hankel singular values above ``tol`` times the largest: a
    minimal realization of the same transfer matrix.

    Parameters
    ----------
    A, B, C : ndarray
        Shapes (n, n), (n, m), (p, n); A Hurwitz.
    tol : float
        Relative Hankel-singular-value threshold [-]: states below it are (numerically)
        uncontrollable or unobservable and dropped.

    Returns
    -------
    Ab, Bb, Cb : ndarray
        ``(T^-1 A T, T^-1 B, C T)`` of order k <= n.

    Raises
    ------
    numpy.linalg.LinAlgError, ValueError
        Not stable (the Lyapunov solves or the SVD fail).

    References
    ----------
    Zhou, Doyle, Glover (1996), Sec. 7.1 (balanced realizations).
    """
    from scipy.linalg import svd

    def factor(W):  # W = L L^T for a PSD Gramian (eigh: tolerates a singular one)
        ev, V = np.linalg.eigh(0.5 * (W + W.T))
        return V * np.sqrt(np.clip(ev, 0.0, None))

    Lc = factor(lyap(A, -B @ B.T))
    Lo = factor(lyap(A.T, -C.T @ C))
    U, sv, Vt = svd(Lo.T @ Lc)
    k = int(np.sum(sv > tol * sv[0]))  # drop (numerically) uncontrollable/unobservable states
    U, sv, Vt = U[:, :k], sv[:k], Vt[:k]
    Sih = np.diag(sv ** -0.5)
    T = Lc @ Vt.T @ Sih
    Ti = Sih @ U.T @ Lo.T
    return Ti @ A @ T, Ti @ B, C @ T
