"""Positive-real (PR) and strictly-positive-real (SPR) tests for SISO and square MIMO
LTI systems: frequency sweeps (Definitions 1-2 of Forbes 2011) and a KYP certificate
(eqs. (1a)-(1b) of Forbes 2011) as an LMI feasibility problem solved with cvxpy.

Paper-agnostic; heavy imports (cvxpy) happen inside the functions.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from replicate.core.lti import freqresp, spectral_abscissa

__all__ = ["freqresp", "min_hermitian_part", "spr_frequency_check", "SPRFrequencyCheck", "kyp_certificate",
           "KYPCertificate", "default_grid"]


def default_grid(lo: float = 1e-4, hi: float = 1e6, per_decade: int = 200) -> np.ndarray:
    """Logarithmic frequency grid [rad/s] with ``per_decade`` points per decade."""
    if not (0 < lo < hi) or per_decade < 1:
        raise ValueError(f"frequency grid needs 0 < lo < hi and per_decade >= 1, got {lo}, {hi}, {per_decade}")
    n = int(round(np.log10(hi / lo) * per_decade)) + 1
    return np.logspace(np.log10(lo), np.log10(hi), n)


def min_hermitian_part(G) -> np.ndarray:
    """Minimum eigenvalue of ``(G + G^H)/2`` at each frequency (Fig. 9 of Forbes 2011)."""
    G = np.asarray(G)
    H = 0.5 * (G + np.conj(np.swapaxes(G, -1, -2)))
    return np.linalg.eigvalsh(H)[:, 0]


@dataclass(frozen=True)
class SPRFrequencyCheck:
    """Result of :func:`spr_frequency_check`.

    hurwitz : all poles in the open left half plane (condition 1)
    min_re : min over the grid of the minimum Hermitian part (condition 2)
    omega_min : frequency [rad/s] where it occurs
    high_freq : lim omega^2 Re G(j omega) = -(C A B + (C A B)^T)/2 min eigenvalue (condition 3)
    is_spr : all three hold (strictly), is_pr : conditions 1 and 2 with >= 0
    """

    hurwitz: bool
    min_re: float
    omega_min: float
    high_freq: float
    is_spr: bool
    is_pr: bool
    grid: tuple = field(default=(), repr=False)


def spr_frequency_check(A, B, C, omega, *, tol: float = 0.0) -> SPRFrequencyCheck:
    """SPR test of Definition 1/2 of Forbes 2011 for a strictly proper ``C (sI - A)^-1 B``
    on the frequency grid ``omega`` [rad/s].

    Condition 3 uses the expansion ``G(j w) = CB/(j w) - CAB/w^2 + ...``, so
    ``lim w^2 (G + G^H)/2 = -(CAB + (CAB)^T)/2``. ``tol`` is the margin required of
    the minimum Hermitian part for ``is_spr``.
    """
    A, B, C = (np.atleast_2d(np.asarray(m, dtype=float)) for m in (A, B, C))
    omega = np.asarray(omega, dtype=float)
    if omega.size == 0:
        raise ValueError("frequency grid is empty")
    hurwitz = bool(spectral_abscissa(A) < 0)
    G = freqresp(A, B, C, None, omega)
    mh = min_hermitian_part(G)
    k = int(np.argmin(mh))
    CAB = C @ A @ B
    hf = float(np.min(np.linalg.eigvalsh(-0.5 * (CAB + CAB.T))))
    return SPRFrequencyCheck(hurwitz, float(mh[k]), float(omega[k]), hf,
                             bool(hurwitz and mh[k] > tol and hf > 0), bool(hurwitz and mh[k] >= -tol))


@dataclass(frozen=True)
class KYPCertificate:
    """Result of :func:`kyp_certificate`: ``feasible`` when P = P^T > 0 with
    ``P A + A^T P <= -eps I`` and ``P B = C^T`` (eqs. (1a)-(1b), Q = -(PA + A^T P) > 0)."""

    feasible: bool
    solver: str
    status: str
    min_eig_P: float | None
    min_eig_Q: float | None
    equality_residual: float | None


def _real_modal_form(A, B, C):
    """Similarity to real block-diagonal (modal) coordinates with states scaled so |B| ~ 1,
    or None when A is not diagonalizable with well-conditioned eigenvectors."""
    lam, V = np.linalg.eig(A)
    if np.linalg.cond(V) > 1e8:
        return None
    cols, used = [], set()
    for i, lv in enumerate(lam):
        if i in used:
            continue
        if abs(lv.imag) <= 1e-12 * max(1.0, abs(lv)):
            cols.append(V[:, i].real)
            used.add(i)
            continue
        js = [k for k in range(lam.size) if k not in used and k != i and abs(lam[k] - np.conj(lv)) <= 1e-8 * max(1, abs(lv))]
        if not js:
            return None
        cols += [V[:, i].real, V[:, i].imag]
        used |= {i, js[0]}
    T = np.column_stack(cols)
    if np.linalg.cond(T) > 1e10:
        return None
    Ti = np.linalg.inv(T)
    A2, B2, C2 = Ti @ A @ T, Ti @ B, C @ T
    d = np.linalg.norm(B2, axis=1)
    d = np.where(d > 1e-12 * max(d.max(), 1e-300), d, 1.0)
    return (A2 / d[:, None]) * d[None, :], B2 / d[:, None], C2 * d[None, :]


def kyp_certificate(A, B, C, *, solver: str = "CLARABEL", eps: float = 1e-9, strict: bool = True) -> KYPCertificate:
    """KYP lemma as an LMI (eqs. (1a)-(1b) of Forbes 2011), solved with cvxpy.

    Tried in the given (balanced) coordinates and, if that gives no certificate, in real
    modal coordinates (KYP is invariant under similarity; ill-conditioned realizations
    such as LQG controllers often need it). The returned status says which.
    """
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)  # cvxpy "solution may be inaccurate": read the status
        first = _kyp(A, B, C, solver=solver, eps=eps, strict=strict)
        if first.feasible:
            return first
        mf = _real_modal_form(*(np.atleast_2d(np.asarray(m, dtype=float)) for m in (A, B, C)))
        if mf is None:
            return first
        second = _kyp(*mf, solver=solver, eps=eps, strict=strict)
    if second.feasible:
        return KYPCertificate(True, solver, f"{second.status} (modal coordinates; given coordinates: {first.status})",
                              second.min_eig_P, second.min_eig_Q, second.equality_residual)
    return first


def _kyp(A, B, C, *, solver: str = "CLARABEL", eps: float = 1e-9, strict: bool = True) -> KYPCertificate:
    """KYP lemma as an LMI (eqs. (1a)-(1b) of Forbes 2011), solved with cvxpy.

    Finds ``P = P^T >= eps I`` with ``P A + A^T P <= -eps I`` (``strict``; ``<= 0`` for
    the PR test of a lossless plant) and ``P B = C^T``. The problem is scaled by
    ``P -> P / ||C||`` so ``eps`` is relative. Feasible means the solver returned
    ``optimal`` and the returned P passes the constraints to 1e-6 (relative)
    after the fact; the status string is the solver's.

    Parameters
    ----------
    A, B, C : array_like
        Minimal realization of a strictly proper, square transfer matrix.
    solver : str
        A cvxpy solver name (e.g. "CLARABEL", "SCS").
    """
    import cvxpy as cp

    from scipy.linalg import matrix_balance

    A, B, C = (np.atleast_2d(np.asarray(m, dtype=float)) for m in (A, B, C))
    n = A.shape[0]
    # similarity balancing (the KYP conditions are invariant: P -> T^T P T); then scale
    # the input so ||B|| = ||C||, which only rescales P
    _, T = matrix_balance(A, permute=False)
    Ti = np.linalg.inv(T)
    A, B, C = Ti @ A @ T, Ti @ B, C @ T
    B = B * (np.linalg.norm(C) / max(np.linalg.norm(B), 1e-300))
    scale = max(np.linalg.norm(C), 1e-300)
    Cs = C / scale
    # balance A's scale so eps is meaningful for fast and slow systems alike
    P = cp.Variable((n, n), symmetric=True)
    t = cp.Variable()
    Anorm = max(np.linalg.norm(A, 2), 1e-300)
    lyap = P @ A + A.T @ P
    cons = [P >> t * np.eye(n), P @ B == Cs.T]
    if strict:
        cons.append(lyap / Anorm << -t * np.eye(n))
    else:
        cons.append(lyap << 0)
    cons.append(t <= 1.0)
    prob = cp.Problem(cp.Maximize(t), cons)
    try:
        prob.solve(solver=solver)
    except cp.error.SolverError as exc:
        return KYPCertificate(False, solver, f"solver error: {str(exc).splitlines()[0]}", None, None, None)
    status = str(prob.status)
    if P.value is None:
        return KYPCertificate(False, solver, status, None, None, None)
    Pv = 0.5 * (P.value + P.value.T)
    Q = -(Pv @ A + A.T @ Pv) / Anorm
    eP = float(np.min(np.linalg.eigvalsh(Pv)))
    eQ = float(np.min(np.linalg.eigvalsh(Q)))
    res = float(np.linalg.norm(Pv @ B - Cs.T) / max(np.linalg.norm(Cs), 1e-300))
    ok = status == "optimal" and res < 1e-6 and eP > 0 and (eQ > 0 if strict else eQ > -1e-9)
    # require a margin the solver tolerance cannot fake
    if strict:
        ok = ok and t.value is not None and t.value > eps
    return KYPCertificate(bool(ok), solver, status, eP, eQ, res)
