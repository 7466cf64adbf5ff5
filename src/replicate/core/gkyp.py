"""Generalized (finite-frequency) KYP lemma for SISO systems, as cvxpy LMIs.

For ``g(s) = C (sI - A)^-1 B + D`` and a Hermitian ``Pi`` the frequency-domain inequality

    [g(jw); 1]^* Pi [g(jw); 1] <= 0   for every w in the band

holds iff there are real symmetric ``P``, ``Q >= 0`` with (Iwasaki & Hara 2005, Theorem 1)

    [A B; I 0]^T (Phi (x) P + Psi (x) Q) [A B; I 0] + [C D; 0 1]^T Pi [C D; 0 1] <= 0,

``Phi = [0 1; 1 0]`` and, for the low band ``|w| <= w_l``, ``Psi = [-1 0; 0 w_l^2]``; for the
high band ``|w| >= w_h``, ``Psi = [1 0; 0 -w_h^2]`` (A Hurwitz, (A, B) controllable; real data
allow real P, Q). Two inequalities are used here:

* ``Re g(jw) >= delta`` on ``|w| <= w_l``: ``Pi = [0 -1; -1 2 delta]``, linear in ``C, D``;
* ``|g(jw)| <= gamma`` on ``|w| >= w_h``: ``Pi = [1 0; 0 -gamma^2]``; the term ``C^T C`` is
  handled by a Schur complement, so the LMI is linear in ``C, D`` and in ``gamma^2``.

Both are therefore convex in the output row ``C`` for fixed ``A, B``: a controller design
that keeps ``A, B`` and optimizes ``C`` is one semidefinite program, exact (no frequency grid).
With ``C`` fixed the same LMIs give the band values themselves (``inf Re g`` on the low band,
``sup |g|`` on the high band) as small SDPs: :func:`band_real_part_min`, :func:`band_gain_max`.

References
----------
T. Iwasaki and S. Hara, "Generalized KYP lemma: unified frequency domain inequalities with
design applications", IEEE Trans. Autom. Control 50(1) (2005) 41-59.
T. Iwasaki, S. Hara and H. Yamauchi, "Dynamical systems design from a control perspective:
finite frequency positive-realness approach", IEEE Trans. Autom. Control 48(8) (2003) 1337-1354
(reference [21] of Forbes & Damaren 2012).
"""
from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np

from replicate.core.lti import freqresp
from replicate.errors import ComputeError

__all__ = ["real_part_lmi", "gain_lmi", "band_real_part_min", "band_gain_max", "normalize", "BandBound", "GKYPError"]


class GKYPError(ComputeError):
    """An SDP of this module did not solve (status other than optimal); carries the status (a
    compute error: the result that hit it writes a ``failed`` summary with this message)."""


def _ab(A, B):
    A = np.atleast_2d(np.asarray(A, dtype=float))
    B = np.asarray(B, dtype=float).reshape(A.shape[0], 1)
    return A, B


def _kyp_term(A, B, P, Q, omega, band):
    """``[A B; I 0]^T (Phi (x) P + Psi (x) Q) [A B; I 0]`` as a cvxpy expression, (n+1) x (n+1)."""
    import cvxpy as cp

    n = A.shape[0]
    F = np.vstack([np.hstack([A, B]), np.hstack([np.eye(n), np.zeros((n, 1))])])
    s = -1.0 if band == "low" else 1.0
    Mid = cp.bmat([[s * Q, P], [P, -s * omega**2 * Q]])
    return F.T @ Mid @ F


def _sym(M):
    return 0.5 * (M + M.T)


def real_part_lmi(A, B, c, d, delta, omega_l, eps=0.0):
    """Constraints (list) and the multipliers (P, Q) of ``Re g(jw) >= delta`` for ``|w| <= omega_l``.

    ``c`` is a cvxpy row variable/expression of length n (or a fixed array), ``d`` the
    feedthrough (number or scalar expression), ``delta`` a number or scalar expression.
    ``eps`` >= 0 makes the LMI strict by ``eps I`` (for a strict inequality after rounding).
    """
    import cvxpy as cp

    A, B = _ab(A, B)
    n = A.shape[0]
    P = cp.Variable((n, n), symmetric=True)
    Q = cp.Variable((n, n), symmetric=True)
    c = cp.reshape(c, (1, n), order="C") if isinstance(c, cp.Expression) else np.reshape(c, (1, n))
    d = cp.reshape(d, (1, 1), order="C") if isinstance(d, cp.Expression) else np.reshape(float(d), (1, 1))
    dl = cp.reshape(delta, (1, 1), order="C") if isinstance(delta, cp.Expression) else np.reshape(float(delta), (1, 1))
    Pi_term = cp.bmat([[np.zeros((n, n)), -c.T], [-c, 2 * dl - 2 * d]])
    M = _kyp_term(A, B, P, Q, omega_l, "low") + Pi_term
    return [_sym(M) << -eps * np.eye(n + 1), Q >> 0], (P, Q)


def gain_lmi(A, B, c, d, gamma_sq, omega_h, eps=0.0):
    """Constraints and (P, Q) of ``|g(jw)| <= gamma`` for ``|w| >= omega_h`` (``gamma_sq = gamma^2``,
    a number or scalar expression): ``[[K + diag(0, -gamma^2), [C D]^T], [[C D], -1]] <= 0``."""
    import cvxpy as cp

    A, B = _ab(A, B)
    n = A.shape[0]
    P = cp.Variable((n, n), symmetric=True)
    Q = cp.Variable((n, n), symmetric=True)
    c = cp.reshape(c, (1, n), order="C") if isinstance(c, cp.Expression) else np.reshape(c, (1, n))
    d = cp.reshape(d, (1, 1), order="C") if isinstance(d, cp.Expression) else np.reshape(float(d), (1, 1))
    g2 = cp.reshape(gamma_sq, (1, 1), order="C") if isinstance(gamma_sq, cp.Expression) else \
        np.reshape(float(gamma_sq), (1, 1))
    K = _kyp_term(A, B, P, Q, omega_h, "high")
    corner = cp.bmat([[np.zeros((n, n)), np.zeros((n, 1))], [np.zeros((1, n)), -g2]])
    cd = cp.hstack([c, d])
    M = cp.bmat([[K + corner, cd.T], [cd, -np.ones((1, 1))]])
    return [_sym(M) << -eps * np.eye(n + 2), Q >> 0], (P, Q)


@dataclass(frozen=True)
class BandBound:
    """A band value from an analysis SDP and the solver's status (``optimal`` or
    ``optimal_inaccurate``: the latter is common when the extremum sits on the band edge and
    the multiplier Q tends to 0; callers that need certainty use the grid-free certificates
    of :mod:`replicate.core.hybrid`)."""

    value: float
    status: str


def _solve(prob, solver, what, allow_inaccurate=False):
    import cvxpy as cp

    ok = (cp.OPTIMAL, cp.OPTIMAL_INACCURATE) if allow_inaccurate else (cp.OPTIMAL,)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)  # cvxpy's "may be inaccurate": the status says it
            prob.solve(solver=solver)
    except cp.error.SolverError as exc:
        raise GKYPError(f"{what}: solver {solver} failed: {str(exc).splitlines()[0]}") from None
    if prob.status not in ok:
        raise GKYPError(f"{what}: solver {solver} returned status '{prob.status}'")
    return str(prob.status)


def normalize(A, B, omega, C=None):
    """Frequency scaling ``s = omega s~`` and a state similarity ``x = T z`` for the SDP's numerics.

    Returns ``(A~, B~, T)`` with ``A~ = T^-1 A T / omega``, ``B~ = T^-1 B / omega``: then
    ``g(j w) = C T (j (w/omega) I - A~)^-1 B~``, so a band edge ``w_c`` becomes ``w_c / omega`` and
    the row ``C`` becomes ``C T``. With ``C`` (a reference row, e.g. the H2 controller's) ``T``
    is the balancing transformation of ``(A/omega, B/omega, C)`` (both Gramians equal and
    diagonal); without it, the Cholesky factor of the controllability Gramian (which it makes
    the identity). Balancing matters when A has widely spread poles (1e3 : 1 here).
    """
    from scipy.linalg import cholesky, svd

    from replicate.core.lti import lyap

    if not (np.isfinite(omega) and omega > 0):
        raise GKYPError(f"GKYP: band edge must be a positive frequency, got {omega}")
    if np.max(np.linalg.eigvals(A).real) >= 0:
        raise GKYPError("GKYP: A is not Hurwitz (the lemma is used here for stable systems only)")
    As, Bs = A / omega, B / omega
    W = lyap(As, -Bs @ Bs.T)
    Lc = cholesky(0.5 * (W + W.T), lower=True)  # W = Lc Lc^T
    if C is None:
        T = Lc
        Ti = np.linalg.inv(T)
    else:
        C = np.reshape(np.asarray(C, dtype=float), (1, A.shape[0]))
        Wo = lyap(As.T, -C.T @ C)
        Lo = cholesky(0.5 * (Wo + Wo.T), lower=True)
        U, sv, Vt = svd(Lo.T @ Lc)
        T = Lc @ Vt.T @ np.diag(sv**-0.5)
        Ti = np.diag(sv**-0.5) @ U.T @ Lo.T
    return Ti @ As @ T, Ti @ Bs, T


def _output_scale(A, B, C, d):
    """Peak of |g| on a coarse grid (normalized frequency), so the SDP sees a gain of order one."""
    w = np.concatenate([[0.0], np.logspace(-3, 3, 121)])
    g = freqresp(A, B, C, d, w)
    return float(max(np.abs(g).max(), 1e-300))


def band_real_part_min(A, B, C, D, omega_l, solver="CLARABEL") -> BandBound:
    """``inf_{|w| <= omega_l} Re g(jw)`` by the generalized KYP lemma (maximize delta), no grid."""
    import cvxpy as cp

    A, B = _ab(A, B)
    C = np.reshape(np.asarray(C, dtype=float), (1, A.shape[0]))
    A, B, T = normalize(A, B, omega_l, C)
    d = float(np.ravel(D)[0]) if D is not None else 0.0
    s = _output_scale(A, B, C @ T, d)
    delta = cp.Variable()
    cons, _ = real_part_lmi(A, B, C @ T / s, d / s, delta, 1.0)
    prob = cp.Problem(cp.Maximize(delta), cons)
    st = _solve(prob, solver, "GKYP real-part bound", allow_inaccurate=True)
    return BandBound(float(delta.value) * s, st)


def band_gain_max(A, B, C, D, omega_h, solver="CLARABEL") -> BandBound:
    """``sup_{|w| >= omega_h} |g(jw)|`` by the generalized KYP lemma (minimize gamma^2), no grid."""
    import cvxpy as cp

    A, B = _ab(A, B)
    C = np.reshape(np.asarray(C, dtype=float), (1, A.shape[0]))
    A, B, T = normalize(A, B, omega_h, C)
    d = float(np.ravel(D)[0]) if D is not None else 0.0
    s = _output_scale(A, B, C @ T, d)
    g2 = cp.Variable(nonneg=True)
    cons, _ = gain_lmi(A, B, C @ T / s, d / s, g2, 1.0)
    prob = cp.Problem(cp.Minimize(g2), cons)
    st = _solve(prob, solver, "GKYP gain bound", allow_inaccurate=True)
    return BandBound(float(np.sqrt(g2.value)) * s, st)
