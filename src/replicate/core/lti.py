"""Linear time-invariant systems: the one LTI type (:class:`System`), the one frequency
response, poles, transmission zeros, the DC gain, the spectral abscissa, the Lyapunov solver,
the diagonal (similarity) balancing and the balanced realization used by every paper.

Paper-agnostic and numpy-only at import time (figure modules evaluate saved systems with
:func:`freqresp`); scipy is imported inside the functions that need it, python-control only
inside :meth:`System.from_control` and :meth:`System.to_control`.

References
----------
K. Zhou, J. C. Doyle, K. Glover, Robust and Optimal Control, 1996, Ch. 3 (state-space
transfer matrices).
A. Emami-Naeini, P. Van Dooren, "Computation of zeros of linear multivariable systems",
Automatica 18 (1982) 415-430 (transmission zeros of non-square systems).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["System", "timebase", "freqresp", "FrequencyResponse", "evalfr", "poles", "zeros", "dcgain", "spectral_abscissa",
           "lyap", "diagonal_balance", "balanced_realization", "EIG_COND_MAX"]

#: the modal (eigenvector) path of :func:`freqresp` is used when cond(V) is below this
EIG_COND_MAX = 1e8


def _ssmatrix(data, name: str, column: bool = False) -> np.ndarray:
    """``data`` as a real, finite 2-D float array (a copy), python-control's ``_ssmatrix``
    rules: a scalar is 1 x 1, a 1-D array a row (``column``: a column), an empty one 0 x 0."""
    try:
        arr = np.array(data)  # a copy
        real = arr.dtype.kind != "c"
        arr = arr.astype(float, copy=False) if real else arr
    except (TypeError, ValueError) as exc:
        raise ValueError(f"state-space matrix {name} is not a numeric array: {exc}") from None
    if not real:
        raise ValueError(f"state-space matrix {name} must be real, got complex entries")
    if arr.ndim > 2:
        raise ValueError(f"state-space matrix {name} must be 2-dimensional, got shape {arr.shape}")
    if arr.shape in ((0,), (1, 0)):
        arr = arr.reshape(0, 0)
    elif arr.ndim < 2:
        arr = arr.reshape((-1, 1) if column else (1, -1))
    if not np.isfinite(arr).all():
        raise ValueError(f"state-space matrix {name} has non-finite entries (NaN or inf)")
    return arr


def timebase(dt):
    """python-control's time base of ``dt``, the one rule of the core: ``None`` (continuous
    time) for None or 0; ``True`` (discrete, period unspecified); or the sampling period [s] as
    a float > 0. Anything else (False included) is a ValueError."""
    if dt is None:
        return None
    if dt is True:
        return True
    number = isinstance(dt, (int, float, np.integer, np.floating)) and not isinstance(dt, bool)
    if not (number and np.isfinite(dt) and dt >= 0):
        raise ValueError(f"dt must be None (continuous time), True or a sampling period > 0 [s], got {dt!r}")
    return float(dt) or None


@dataclass(frozen=True, eq=False)
class System:
    """A linear time-invariant system, the one LTI type of the project::

        x' = A x + B u      (discrete time: x[k+1] = A x[k] + B u[k])
        y  = C x + D u

    Parameters
    ----------
    A, B, C : array_like
        State, input and output matrices, shapes (n, n), (n, m), (p, n). Coerced as
        python-control's ``StateSpace`` does (``control/statesp.py``, ``_ssmatrix``): nested
        lists, scalars (1 x 1) and 1-D arrays. A 1-D ``B`` is a column when its length is n
        (one input), else a row (n = 1 and one input per entry: ``B = [1, 2]`` with a 1 x 1 A
        has two inputs); a 1-D ``C`` is a row when its length is n, else a column.
    D : array_like, optional
        Feedthrough, shape (p, m); omitted (None) or a scalar 0: zeros. A 1-D ``D`` is a row.
    dt : float, True or None
        None (or 0): continuous time; a positive number: discrete time with that sampling
        period [s]; True: discrete time, period unspecified (as in python-control).

    Raises
    ------
    ValueError
        Naming the matrix: not numeric, complex, more than 2-D, not finite, or shapes that do
        not fit together (A square, B with n rows, C with n columns, D p x m); or a bad ``dt``.

    Notes
    -----
    The matrices are stored as read-only float64 copies, so a System is immutable. It is not
    ``control.StateSpace`` itself because ``import control`` costs ~2 s, in every job that
    touches a system (DESIGN.md, "Startup cost is real": thirty rules spend a minute
    importing); python-control is imported only by :meth:`from_control` and
    :meth:`to_control`. Systems compare by identity (``==`` on arrays is elementwise).
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray | None = None
    dt: float | bool | None = None

    def __post_init__(self):
        A = _ssmatrix(self.A, "A")
        n = A.shape[0]
        if A.shape[1] != n:
            raise ValueError(f"state-space matrix A must be square, got shape {A.shape}")
        B = _ssmatrix(self.B, "B", column=np.ndim(self.B) == 1 and len(self.B) == n)
        C = _ssmatrix(self.C, "C", column=not (np.ndim(self.C) == 1 and len(self.C) == n))
        if self.D is None or (np.ndim(self.D) == 0 and self.D == 0):
            D = np.zeros((C.shape[0], B.shape[1]))
        else:
            D = _ssmatrix(self.D, "D")
        if n == 0 and D.size:  # a static gain: no states (python-control's rule)
            B = B if B.size else np.zeros((0, D.shape[1]))
            C = C if C.size else np.zeros((D.shape[0], 0))
        if B.shape[0] != n:
            raise ValueError(f"state-space matrix B has {B.shape[0]} rows, expected {n} (the order of A); "
                             f"shapes A {A.shape}, B {B.shape}")
        if C.shape[1] != n:
            raise ValueError(f"state-space matrix C has {C.shape[1]} columns, expected {n} (the order of A); "
                             f"shapes A {A.shape}, C {C.shape}")
        if D.shape != (C.shape[0], B.shape[1]):
            raise ValueError(f"state-space matrix D has shape {D.shape}, expected {(C.shape[0], B.shape[1])} "
                             f"(outputs of C, inputs of B)")
        dt = timebase(self.dt)
        for name, M in zip("ABCD", (A, B, C, D)):
            M.setflags(write=False)
            object.__setattr__(self, name, M)
        object.__setattr__(self, "dt", dt)

    @property
    def n_states(self) -> int:
        """Order n (rows of A)."""
        return self.A.shape[0]

    @property
    def n_inputs(self) -> int:
        """Inputs m (columns of B)."""
        return self.B.shape[1]

    @property
    def n_outputs(self) -> int:
        """Outputs p (rows of C)."""
        return self.C.shape[0]

    @property
    def is_discrete(self) -> bool:
        """True for a discrete-time system (``dt`` set)."""
        return self.dt is not None

    @classmethod
    def from_control(cls, sys) -> "System":
        """The System of a python-control system (a ``StateSpace``, or anything ``control.ss``
        converts, e.g. a ``TransferFunction``); its ``dt`` 0 (or None) is continuous time."""
        import control

        ss = sys if isinstance(sys, control.StateSpace) else control.ss(sys)
        return cls(ss.A, ss.B, ss.C, ss.D, dt=ss.dt or None)

    def to_control(self):
        """This system as a ``control.StateSpace`` (``dt`` 0 when continuous)."""
        import control

        return control.StateSpace(self.A, self.B, self.C, self.D, 0 if self.dt is None else self.dt)


def _matrices(A, B, C, D):
    s = System(A, B, C, D)
    return s.A, s.B, s.C, s.D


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


def poles(sys: System) -> np.ndarray:
    """Poles of ``sys``: the eigenvalues of A (complex; empty for a static gain)."""
    return np.linalg.eigvals(sys.A).astype(complex) if sys.n_states else np.array([], dtype=complex)


def _rosenbrock(A, B, C, D):
    """``(L, M)`` of the Rosenbrock pencil ``L - s M = [[A - s I, B], [C, D]]``."""
    n = A.shape[0]
    L = np.block([[A, B], [C, D]])
    M = np.zeros(L.shape)
    M[:n, :n] = np.eye(n)
    return L, M


def _reduce(A, B, C, D, tol: float):
    """A system with the finite zeros of ``(A, B, C, D)`` and D of full row rank (Emami-Naeini
    & Van Dooren 1982, Sec. 3). Each pass compresses the rows of D (``U^T D = [D1; 0]``); the
    rows ``C2`` that D leaves at zero, compressed to their rank rho (``C2 [V1 V2] = [0, C22]``),
    fix rho states: eliminating them leaves ``A11 = V1^T A V1``, ``B1 = V1^T B``, outputs
    ``[V2^T A V1; C1 V1]`` with feedthrough ``[V2^T B; D1]``."""
    from scipy.linalg import svd

    while True:
        n, p = A.shape[0], C.shape[0]
        U, s, _ = svd(D) if D.size else (np.eye(p), np.zeros(0), None)
        sigma = int(np.sum(s > tol))
        if sigma == p:
            return A, B, C, D
        C1, D1, C2 = U[:, :sigma].T @ C, U[:, :sigma].T @ D, U[:, sigma:].T @ C
        _, s2, Vt = svd(C2) if C2.size else (None, np.zeros(0), np.eye(n))
        rho = int(np.sum(s2 > tol))
        if rho == 0:  # the rows D leaves at zero are zero in C too: they carry no zero
            return A, B, C1, D1
        V1, V2 = Vt[rho:].T, Vt[:rho].T
        A, B, C, D = V1.T @ A @ V1, V1.T @ B, np.vstack([V2.T @ A @ V1, C1 @ V1]), np.vstack([V2.T @ B, D1])


def zeros(sys: System) -> np.ndarray:
    """Finite transmission (invariant) zeros of ``sys``, SISO or MIMO, square or not.

    Square (m = p): the finite generalized eigenvalues of the Rosenbrock pencil
    ``[[A, B], [C, D]] - s [[I, 0], [0, 0]]`` by ``scipy.linalg.eigvals``, python-control's
    ``StateSpace.zeros()`` without Slycot (its infinite eigenvalues dropped; NaN ones too,
    which python-control keeps). Non-square, or MIMO square with a singular pencil (normal
    rank below n + m, e.g. two equal outputs; checked at one point ``s0`` off the axes): the pencil
    is first reduced to a square regular one with the same finite zeros, as SLICOT's AB08ND
    (python-control's path with Slycot) does: :func:`_reduce` on the system and on its dual
    (Emami-Naeini & Van Dooren 1982), ranks decided at ``max(n + p, n + m) eps ||[A B; C D]||_F``.

    Returns
    -------
    z : ndarray, complex
        In the order the eigenvalue solver returns them; empty for a static gain.
    """
    if not sys.n_states:
        return np.array([], dtype=complex)
    from scipy.linalg import eigvals

    A, B, C, D = sys.A, sys.B, sys.C, sys.D
    n, m, p = sys.n_states, sys.n_inputs, sys.n_outputs
    L, M = _rosenbrock(A, B, C, D)
    s0 = (0.6 + 0.8j) * max(1.0, np.abs(A).max())  # generically not a zero
    if m != p or (m > 1 and np.linalg.matrix_rank(L - s0 * M) < n + m):
        tol = max(n + p, n + m) * np.finfo(float).eps * np.linalg.norm(L)
        A, B, C, D = _reduce(A, B, C, D, tol)
        At, Ct, Bt, Dt = _reduce(A.T, C.T, B.T, D.T, tol)  # the dual: D of full column rank too
        A, B, C, D = At.T, Bt.T, Ct.T, Dt.T
        if A.shape[0] == 0 or D.shape[0] != D.shape[1]:
            return np.array([], dtype=complex)
        L, M = _rosenbrock(A, B, C, D)
    z = eigvals(L, M)
    return z[np.isfinite(z)].astype(complex)


def dcgain(sys: System) -> np.ndarray:
    """Zero-frequency gain ``G(0) = C (-A)^-1 B + D`` (discrete time: ``G(1) = C (I - A)^-1 B
    + D``), shape (p, m).

    When ``s = 0`` (``z = 1``) is a pole, i.e. the system has an integrator, every entry is
    ``+inf``, as python-control's ``dcgain`` gives: for the whole matrix (also the entries the
    integrator does not reach) and whatever the sign of the residue (``g = -1/s`` too). One
    difference: python-control gives NaN where that pole is also an (exactly computed)
    transmission zero, i.e. a non-minimal realization whose integrator the input or output does
    not reach; here that is ``inf`` as well. Otherwise the gain is finite, by one LU solve as
    python-control's (which solves in complex arithmetic: the two agree to round-off).
    """
    s0 = 1.0 if sys.is_discrete else 0.0
    try:
        return sys.C @ np.linalg.solve(s0 * np.eye(sys.n_states) - sys.A, sys.B) + sys.D
    except np.linalg.LinAlgError:  # exactly singular: a pole at s0
        return np.full((sys.n_outputs, sys.n_inputs), np.inf)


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
