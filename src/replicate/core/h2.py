"""H2 norms of LTI systems with adjoint (Gramian) gradients (plain and on the diagonally
balanced realization), closed loops of a generalized plant with a strictly proper
controller, the algebraic Riccati equation (one function, three solvers), LQR and the
unconstrained H2 (LQG) controller.

Paper-agnostic. The closed loop follows eq. (4) and the block matrices below it in
Forbes & Damaren 2011 (controller ``u = -G y`` with ``G = {Ac, Bc, Cc}``).

References
----------
J. R. Forbes, C. J. Damaren, "Design of optimal strictly positive real controllers using
numerical optimization for the control of flexible robotic systems", J. Franklin Inst. 348
(2011) 2191-2215, Sec. 4.
K. Zhou, J. C. Doyle, K. Glover, Robust and Optimal Control, 1996, Ch. 14 (H2 synthesis).
A. J. Laub, "A Schur method for solving algebraic Riccati equations", IEEE TAC 24 (1979) 913-921.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from replicate.core.lti import diagonal_balance, lyap, spectral_abscissa
from replicate.errors import ComputeError

__all__ = ["GeneralizedPlant", "ClosedLoop", "closed_loop", "h2_norm", "h2_norm_and_gradient", "h2_balanced",
           "h2_balanced_and_gradient", "care", "lqr", "h2_riccati", "h2_optimal_controller", "spectral_abscissa",
           "UnstableError", "RiccatiError", "STABILITY_MARGIN", "CARE_METHODS", "H2_UNSTABLE"]


class UnstableError(ComputeError):
    """The closed loop is not Hurwitz: its H2 norm is infinite."""


class RiccatiError(ComputeError):
    """The algebraic Riccati equation has no stabilizing solution (one line naming why)."""


@dataclass(frozen=True)
class GeneralizedPlant:
    """Generalized plant of eq. (4) of Forbes 2011.

    ``x' = A x + B1 w + B2 u``, ``z = C1 x + D12 u``, ``y = C2 x + D21 w``.
    """

    A: np.ndarray
    B1: np.ndarray
    B2: np.ndarray
    C1: np.ndarray
    C2: np.ndarray
    D12: np.ndarray
    D21: np.ndarray

    def as_dict(self) -> dict:
        return {k: np.atleast_2d(np.asarray(getattr(self, k), dtype=float)).tolist()
                for k in ("A", "B1", "B2", "C1", "C2", "D12", "D21")}


@dataclass(frozen=True)
class ClosedLoop:
    """Closed loop from w to z: ``A_zw, B_zw, C_zw`` (D_zw = 0 for strictly proper G)."""

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray

    @property
    def D(self) -> np.ndarray:
        return np.zeros((self.C.shape[0], self.B.shape[1]))


def closed_loop(P: GeneralizedPlant, Ac, Bc, Cc) -> ClosedLoop:
    """Closed loop of eq. (4) with ``x_c' = Ac x_c + Bc y``, ``u = -Cc x_c`` (Forbes 2011, Sec. 4).

    Returns ``A_zw = [[A, -B2 Cc], [Bc C2, Ac]]``, ``B_zw = [[B1], [Bc D21]]``,
    ``C_zw = [C1, -D12 Cc]``.
    """
    Ac, Bc, Cc = (np.atleast_2d(np.asarray(m, dtype=float)) for m in (Ac, Bc, Cc))
    A = np.block([[P.A, -P.B2 @ Cc], [Bc @ P.C2, Ac]])
    B = np.vstack([P.B1, Bc @ P.D21])
    C = np.hstack([P.C1, -P.D12 @ Cc])
    return ClosedLoop(A, B, C)


#: a loop whose spectral abscissa is above -STABILITY_MARGIN [1/s] counts as unstable
#: (a pole at the origin makes the Lyapunov solution meaningless)
STABILITY_MARGIN = 1e-8


#: values of ``unstable`` in :func:`h2_norm`
H2_UNSTABLE = ("raise", "inf")


def _h2_matrices(A, B, C, D, who: str):
    """``A, B, C`` (and D; None kept) as float64 2-D arrays. Arrays of that kind pass through as
    the same objects, so the paper computations' operands are unchanged; nested lists, other
    dtypes, a 1-D B (a column) or C (a row) of length n are coerced. Shapes are checked with the
    matrix named; non-finite entries are left to the eigenvalue solver (numpy's LinAlgError, a
    ValueError), as before D existed."""
    def arr(x, name):
        if type(x) is np.ndarray and x.dtype == np.float64 and x.ndim == 2:
            return x
        try:
            a = np.asarray(x, dtype=float)
        except (TypeError, ValueError) as exc:
            raise ValueError(f"{who}: {name} is not a real matrix ({exc})") from None
        if a.ndim > 2:
            raise ValueError(f"{who}: {name} must be 2-dimensional, got shape {a.shape}")
        return a

    A = arr(A, "A")
    A = A if A.ndim == 2 else np.atleast_2d(A)
    n = A.shape[0]
    if A.shape[1] != n or n == 0:
        raise ValueError(f"{who}: A must be square and non-empty, got shape {A.shape}")
    B, C = arr(B, "B"), arr(C, "C")
    if B.ndim != 2:
        B = B.reshape(n, 1) if B.ndim == 1 and B.size == n else np.atleast_2d(B)
    if C.ndim != 2:
        C = C.reshape(1, n) if C.ndim == 1 and C.size == n else np.atleast_2d(C)
    if B.shape[0] != n:
        raise ValueError(f"{who}: B must have {n} rows (the order of A), got shape {B.shape}")
    if C.shape[1] != n:
        raise ValueError(f"{who}: C must have {n} columns (the order of A), got shape {C.shape}")
    if D is not None:
        D = arr(D, "D")
        D = np.zeros((C.shape[0], B.shape[1])) if D.ndim == 0 and D == 0 else np.atleast_2d(D)
        if D.shape != (C.shape[0], B.shape[1]):
            raise ValueError(f"{who}: D must have shape {(C.shape[0], B.shape[1])} (outputs of C x inputs of B), "
                             f"got {D.shape}")
    return A, B, C, D


def h2_norm(A, B, C, D=None, *, dt=None, unstable: str = "raise") -> float:
    """H2 norm of ``G = C (sI - A)^-1 B + D`` by the observability Gramian (Forbes 2011, Sec. 4),
    or of ``G(z)`` in discrete time, with python-control's ``system_norm(sys, p=2)`` conventions.

    Continuous time (``dt`` None or 0): ``||G||_2 = sqrt(tr B^T Wo B)``,
    ``Wo A + A^T Wo = -C^T C``, when A is Hurwitz and D = 0; with D != 0 the norm is infinite
    (``G(j w) -> D``: the integral of ``|G|^2`` diverges) and ``math.inf`` is returned, as
    python-control does (it also warns; the value is exact here, so no warning).

    Discrete time (``dt`` True or > 0): ``||G||_2 = sqrt(tr (B^T Wo B + D^T D))``,
    ``A^T Wo A - Wo = -C^T C`` (D contributes), when A is Schur stable; the sampling period does
    not scale it (python-control and MATLAB alike).

    Parameters
    ----------
    A, B, C : array_like
        Shapes (n, n), (n, m), (p, n), n >= 1 (nested lists; a 1-D B is a column, a 1-D C a row).
    D : array_like or None
        Feedthrough (p, m); None or 0 is zero. Without D the computation is the one of the
        paper results (bit-identical to before D existed).
    dt : None, 0, True or float
        Timebase as python-control's: None or 0 continuous, True or a period > 0 [s] discrete.
    unstable : {"raise", "inf"}
        An unstable A, or one with a pole within :data:`STABILITY_MARGIN` of the stability
        boundary (``max Re lambda >= -STABILITY_MARGIN`` [1/s], ``max |lambda| >=
        1 - STABILITY_MARGIN``): ``"raise"`` (default, what every caller in the papers relies
        on: an unstable loop is an infeasible design, never a number) raises
        :class:`UnstableError`; ``"inf"`` returns ``math.inf`` (python-control's value, which it
        gives with a warning). The test is on A's eigenvalues, so an unstable mode that G does
        not see counts (python-control's ``poles()`` are A's eigenvalues too).

    Returns
    -------
    float
        ``||G||_2`` [units of G sqrt(rad/s)], or ``math.inf``.

    Raises
    ------
    UnstableError
        A not stable and ``unstable="raise"``.
    ValueError
        Malformed input (the matrix named), a bad ``dt`` or ``unstable``.

    References
    ----------
    K. Zhou, J. C. Doyle, K. Glover, Robust and Optimal Control, 1996, Sec. 4.4 (H2 norm by
    Gramians) and Ch. 21 (discrete time). python-control 0.10, ``control.system_norm``.
    """
    if unstable not in H2_UNSTABLE:
        raise ValueError(f"h2_norm: unstable must be 'raise' or 'inf', got {unstable!r}")
    A, B, C, D = _h2_matrices(A, B, C, D, "h2_norm")
    if _discrete_time(dt):
        radius = float(np.max(np.abs(np.linalg.eigvals(A))))
        if radius >= 1.0 - STABILITY_MARGIN:
            if unstable == "inf":
                return math.inf
            raise UnstableError(f"discrete-time system not Schur stable (spectral radius {radius:.3g})")
        from scipy.linalg import solve_discrete_lyapunov

        Wo = solve_discrete_lyapunov(A.T, C.T @ C)
        J2 = np.trace(B.T @ Wo @ B) + (0.0 if D is None else np.trace(D.T @ D))
        return float(np.sqrt(max(J2, 0.0)))
    if spectral_abscissa(A) >= -STABILITY_MARGIN:
        if unstable == "inf":
            return math.inf
        raise UnstableError(f"closed loop not Hurwitz (spectral abscissa {spectral_abscissa(A):.3g} 1/s)")
    if D is not None and np.any(D != 0):
        return math.inf
    P = lyap(A.T, -C.T @ C)
    return float(np.sqrt(max(np.trace(B.T @ P @ B), 0.0)))


def _discrete_time(dt) -> bool:
    """Discrete time? (:func:`replicate.core.lti.timebase`, named in the error)."""
    from replicate.core.lti import timebase

    try:
        return timebase(dt) is not None
    except ValueError as exc:
        raise ValueError(f"h2_norm: {exc}") from None


def h2_norm_and_gradient(A, B, C):
    """H2 norm and its gradient with respect to A, B and C (adjoint Lyapunov equations).

    With ``P A + A^T P + C^T C = 0`` (observability) and ``A Y + Y A^T + B B^T = 0``
    (controllability), ``J^2 = tr B^T P B = tr C Y C^T`` and
    ``d(J^2)/dA = 2 P Y``, ``d(J^2)/dB = 2 P B``, ``d(J^2)/dC = 2 C Y``.

    Returns
    -------
    J : float
        H2 norm.
    gA, gB, gC : ndarray
        dJ/dA, dJ/dB, dJ/dC (same shapes as A, B, C), i.e. ``d(J^2)/d(.) / (2 J)``.
    """
    if spectral_abscissa(A) >= -STABILITY_MARGIN:
        raise UnstableError(f"closed loop not Hurwitz (spectral abscissa {spectral_abscissa(A):.3g} 1/s)")
    P = lyap(A.T, -C.T @ C)
    Y = lyap(A, -B @ B.T)
    J2sq = float(np.trace(B.T @ P @ B))
    J = np.sqrt(max(J2sq, 0.0))
    s = 1.0 / J if J > 0 else 0.0
    return J, s * (P @ Y), s * (P @ B), s * (C @ Y)


def h2_balanced_and_gradient(A, B, C):
    """:func:`h2_norm_and_gradient` on the diagonally balanced realization
    ``(T^-1 A T, T^-1 B, C T)`` (:func:`replicate.core.lti.diagonal_balance`: T from LAPACK's
    balancing, powers of two, so the similarity is exact), gradients mapped back.

    Loops that mix stiffnesses ~1e6 with elastic coordinates ~1e-3 (the two-link arm of
    Forbes 2011, Sec. 6) lose ~0.4 % in the unbalanced observability-Gramian formula; the
    controllability and modal formulas, and python-control's norm, agree with the balanced
    one to 1e-8.
    """
    t = diagonal_balance(A)
    Ab = A * (t[None, :] / t[:, None])
    J, gAb, gBb, gCb = h2_norm_and_gradient(Ab, B / t[:, None], C * t[None, :])
    return J, gAb * (t[None, :] / t[:, None]), gBb / t[:, None], gCb * t[None, :]


def h2_balanced(A, B, C) -> float:
    """:func:`h2_norm` on the diagonally balanced realization (see :func:`h2_balanced_and_gradient`)."""
    t = diagonal_balance(A)
    return h2_norm(A * (t[None, :] / t[:, None]), B / t[:, None], C * t[None, :])


#: solvers of :func:`care`
CARE_METHODS = ("scipy", "schur", "eig")


def care(A, B, Q, R, *, method: str = "scipy") -> np.ndarray:
    """Stabilizing solution X of the algebraic Riccati equation
    ``A^T X + X A - X B R^-1 B^T X + Q = 0``.

    Parameters
    ----------
    A, B, Q, R : array_like
        Shapes (n, n), (n, m), (n, n), (m, m); Q = Q^T >= 0, R = R^T > 0.
    method : {"scipy", "schur", "eig"}
        ``"scipy"``: ``scipy.linalg.solve_continuous_are`` (generalized Schur form of the
        extended pencil). ``"schur"``: ordered real Schur form of the Hamiltonian
        ``H = [[A, -B R^-1 B^T], [-Q, -A^T]]`` (Laub 1979) and one Newton-Kleinman step (a
        Lyapunov solve) that removes the Schur vectors' rounding; faster than SciPy's on
        plants with undamped modes, where SciPy perturbs the pencil and warns.
        ``"eig"``: the stable eigenvectors of H (numpy ``eig``; an independent check of the
        other two).

    Returns
    -------
    X : ndarray, shape (n, n), symmetric

    Raises
    ------
    RiccatiError
        H has eigenvalues on the imaginary axis (no stabilizing solution).

    References
    ----------
    A. J. Laub, "A Schur method for solving algebraic Riccati equations", IEEE TAC 24 (1979) 913-921.
    """
    if method == "scipy":
        from scipy.linalg import solve_continuous_are

        return solve_continuous_are(A, B, Q, R)
    if method not in CARE_METHODS:
        raise ValueError(f"care method must be one of {', '.join(CARE_METHODS)}, got {method!r}")
    n = A.shape[0]
    if method == "eig":
        H = np.block([[A, -B @ np.linalg.solve(R, B.T)], [-Q, -A.T]])
        lam, V = np.linalg.eig(H)
        S = V[:, lam.real < 0]
        if S.shape[1] != n:
            raise RiccatiError("Hamiltonian has eigenvalues on the imaginary axis")
        X = np.real(S[n:] @ np.linalg.inv(S[:n]))
        return 0.5 * (X + X.T)
    from scipy.linalg import schur

    G = B @ np.linalg.solve(R, B.T)
    H = np.block([[A, -G], [-Q, -A.T]])
    T, U, sdim = schur(H, sort="lhp")
    if sdim != n:
        raise RiccatiError(f"Riccati equation has no stabilizing solution ({sdim} stable Hamiltonian eigenvalues of {2 * n})")
    X = np.linalg.solve(U[:n, :n].T, U[n:, :n].T).T
    X = 0.5 * (X + X.T)
    K = np.linalg.solve(R, B.T @ X)
    Acl = A - B @ K
    X = lyap(Acl.T, -(Q + K.T @ R @ K))
    return 0.5 * (X + X.T)


def lqr(A, B, Q, R, *, method: str = "scipy"):
    """LQR gain ``K = R^-1 B^T X`` (``u = -K x``) with X from :func:`care`.

    Returns
    -------
    K : ndarray, shape (m, n)
    X : ndarray, shape (n, n)
    """
    X = care(A, B, Q, R, method=method)
    return np.linalg.solve(R, B.T @ X), X


def h2_riccati(P: GeneralizedPlant, *, method: str = "scipy"):
    """The two Riccati solutions of the H2 problem of eq. (4) (Forbes 2011, Sec. 4;
    Zhou-Doyle-Glover Thm. 14.7):

    ``X``: ``A^T X + X A - X B2 (D12^T D12)^-1 B2^T X + C1^T C1 = 0`` (control),
    ``Z``: ``A Z + Z A^T - Z C2^T (D21 D21^T)^-1 C2 Z + B1 B1^T = 0`` (filter).

    Returns
    -------
    X, Z : ndarray
    """
    R = P.D12.T @ P.D12
    V = P.D21 @ P.D21.T
    X = care(P.A, P.B2, P.C1.T @ P.C1, R, method=method)
    Z = care(P.A.T, P.C2.T, P.B1 @ P.B1.T, V, method=method)
    return X, Z


def h2_optimal_controller(P: GeneralizedPlant, *, method: str = "scipy"):
    """Unconstrained H2-optimal (LQG) controller of eq. (4) under assumptions 1-4 of
    Forbes 2011 (Sec. 4), in the sign convention ``u = -G y``.

    ``X``: ``A^T X + X A - X B2 (D12^T D12)^-1 B2^T X + C1^T C1 = 0``, ``F = (D12^T D12)^-1 B2^T X``;
    ``Z``: ``A Z + Z A^T - Z C2^T (D21 D21^T)^-1 C2 Z + B1 B1^T = 0``, ``L = Z C2^T (D21 D21^T)^-1``;
    ``Ac = A - B2 F - L C2``, ``Bc = L``, ``Cc = F``.

    The Riccati solutions come from :func:`h2_riccati` (``method`` as in :func:`care`).

    Returns
    -------
    Ac, Bc, Cc : ndarray
    """
    R = P.D12.T @ P.D12
    V = P.D21 @ P.D21.T
    X, Z = h2_riccati(P, method=method)
    F = np.linalg.solve(R, P.B2.T @ X)
    Lg = Z @ P.C2.T @ np.linalg.inv(V)
    Ac = P.A - P.B2 @ F - Lg @ P.C2
    return Ac, Lg, F
