"""Stacked linear algebra of the batched Monte Carlo: the N sampled closed loops of one
controller as one ``(N, n, n)`` array.

Every function here treats each sample on its own: elementwise ufuncs, and gufuncs
(``numpy.linalg.eig``, ``eigvals``, ``solve``, ``inv``, ``cholesky``, ``eigh``, ``matmul``)
that call LAPACK / BLAS once per matrix of the stack. So a sample's result does not
depend on which other samples share its stack, and the sweep stays bit-identical for any
number of shards (tests/robustness/test_montecarlo.py checks stacks of 1 and 3 and 1 to
10 shards against one stack). Avoided: anything that mixes samples in one BLAS call, such
as ``tensordot`` over the stack or a ``(N, m) @ (m,)`` product (one gemv whose rows
depend on N); per-sample dot products are ``einsum("nj,nj->n", ...)``.

The plants' parameter dependence comes from the papers' own model functions
(:func:`affine`): where the matrices a paper's model builds are affine in the perturbed
parameters (masses, inertias and stiffnesses enter mass and stiffness matrices linearly),
the model is evaluated at the nominal parameters and once per parameter, and the stack is
the affine combination; the fit is checked at a point off the axes.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Mapping

import numpy as np

from replicate.errors import ComputeError

__all__ = ["Affine", "affine", "abscissa", "discrete_abscissa", "h2_norm", "h2_norm_one", "h2_refined", "solve_lower", "modal_damping",
           "generalized_eigh", "lift", "unlift", "closed_loop", "STABILITY_MARGIN", "AFFINE_RTOL"]

#: a loop whose alpha is at or above -STABILITY_MARGIN [1/s] has no H2 norm (as core.h2.h2_norm)
STABILITY_MARGIN = 1e-8
#: relative misfit [-] of an affine fit at the off-axis check point above which the model is not affine
AFFINE_RTOL = 1e-9
#: check point of :func:`affine`: nominal x (1 + 0.3 x these), cycled over the parameters
_CHECK = (0.7, -0.4, 0.9, -0.8, 0.5, -0.6, 0.3, 1.0, -0.2, 0.6, -0.9, 0.4, -0.5)


@dataclass(frozen=True)
class Affine:
    """``X(p) = X0 + sum_q (p_q - p0_q) dX_q`` for every matrix ``X`` of a model.

    Attributes
    ----------
    names : tuple of str
        The parameters ``q``, in the order of ``dX``.
    p0 : dict
        Nominal values [SI].
    X0 : dict of ndarray
        The model's matrices at ``p0``.
    dX : dict of ndarray
        ``dX[key][j]``: derivative of ``X0[key]`` with respect to parameter ``names[j]``.
    """

    names: tuple
    p0: dict
    X0: dict
    dX: dict

    def __call__(self, P: Mapping[str, np.ndarray]) -> dict:
        """The matrices at the stacked parameters ``P`` (``{name: (N,) array}``; a name
        missing from ``P`` stays nominal): ``{key: (N, ...) array}``, elementwise only."""
        n = len(next(iter(P.values()))) if P else 1
        d = [np.asarray(P[q], dtype=float) - self.p0[q] if q in P else np.zeros(n) for q in self.names]
        out = {}
        for key, x0 in self.X0.items():
            X = np.broadcast_to(x0, (n,) + x0.shape).copy()
            for j, dq in enumerate(d):
                dx = self.dX[key][j]
                if np.any(dx):
                    X += dq.reshape((n,) + (1,) * x0.ndim) * dx
            out[key] = X
        return out


def affine(model: Callable[[dict], Mapping[str, np.ndarray]], p0: Mapping[str, float], names,
           what: str, rtol: float = AFFINE_RTOL) -> Affine:
    """Fit :class:`Affine` to ``model(p) -> {key: matrix}`` at ``p0`` and check it.

    ``dX_q = (X(p0 + h e_q) - X(p0)) / h`` with ``h = p0_q`` (1 when ``p0_q = 0``); then the
    model at ``p_q = p0_q (1 + 0.3 c_q)`` (fixed ``c_q`` between -1 and 1, every parameter
    moved at once) must match the fit to ``rtol`` times the largest entry of each matrix,
    or :class:`~replicate.errors.ComputeError` names ``what`` and the matrix that is not
    affine in the parameters.
    """
    names = tuple(names)
    p0 = {k: float(v) for k, v in p0.items()}
    X0 = {k: np.array(v, dtype=float) for k, v in model(dict(p0)).items()}
    dX = {k: np.zeros((len(names),) + v.shape) for k, v in X0.items()}
    for j, q in enumerate(names):
        h = p0[q] if p0[q] != 0 else 1.0
        X1 = model(dict(p0, **{q: p0[q] + h}))
        for k in X0:
            dX[k][j] = (np.asarray(X1[k], dtype=float) - X0[k]) / h
    fit = Affine(names, p0, X0, dX)
    pc = {q: p0[q] * (1 + 0.3 * _CHECK[j % len(_CHECK)]) if p0[q] != 0 else 0.3 * _CHECK[j % len(_CHECK)]
          for j, q in enumerate(names)}
    got = fit({q: np.array([v]) for q, v in pc.items()})
    for k, v in model(dict(p0, **pc)).items():
        v = np.asarray(v, dtype=float)
        scale = max(float(np.abs(v).max()), float(np.abs(X0[k]).max()), 1e-300)
        err = float(np.abs(got[k][0] - v).max()) / scale
        if not err <= rtol:
            raise ComputeError(f"{what}: {k} is not affine in {', '.join(names)} (misfit {err:.2g} at a check "
                               f"point): the batched sweep cannot stack this model")
    return fit


def abscissa(A: np.ndarray) -> np.ndarray:
    """alpha = max Re(eig A) [1/s] of each matrix of the stack (stable iff < 0)."""
    return np.linalg.eigvals(A).real.max(axis=-1)


def discrete_abscissa(Z: np.ndarray, Ts: float) -> np.ndarray:
    """alpha = ln(max |eig Z|) / Ts [1/s] of each transition matrix (stable iff < 0)."""
    with np.errstate(divide="ignore"):
        return np.log(np.abs(np.linalg.eigvals(Z)).max(axis=-1)) / Ts


def h2_norm(A: np.ndarray, B: np.ndarray, C: np.ndarray):
    """alpha = max Re(eig A) [1/s] and the H2 norm of each ``C (sI - A)^-1 B`` of the
    stack (NaN where alpha >= -STABILITY_MARGIN), from one ``numpy.linalg.eig`` per loop.

    Modal form of the observability Gramian: with ``A = V diag(lambda) V^-1``,
    ``P~ = V^H P V`` solves ``diag(conj lambda) P~ + P~ diag(lambda) = -(C V)^H (C V)``
    entry by entry, ``P~_kl = -((C V)^H C V)_kl / (conj lambda_k + lambda_l)``, and
    ``J2^2 = tr((V^-1 B)^H P~ (V^-1 B))``. Measured on the papers' nominal and sampled loops
    (``benchmarks/bench_montecarlo.py``, accuracy table) against :func:`h2_refined` it is
    within 1e-11 (relative; 1e-9 on the Forbes 2011 LQG loop), where
    :func:`replicate.core.h2.h2_balanced` errs by up to 2e-6 (two-link loops) and the
    unbalanced :func:`replicate.core.h2.h2_norm` by 1e-7 (single link) to 65 % (two-link
    decoupled loop): stiffnesses ~1e4 beside coordinates ~1e-3.

    Parameters
    ----------
    A, B, C : ndarray
        ``(N, n, n)``, ``(N, n, m)``, ``(N, p, n)``.

    Returns
    -------
    alpha : ndarray
        (N,) spectral abscissae [1/s] (the eigenvalues of ``eig``, which may differ from
        :func:`abscissa`'s ``eigvals`` in the last bits).
    J : ndarray
        (N,) H2 norms (NaN: not Hurwitz).
    """
    lam, V = np.linalg.eig(A)
    alpha = lam.real.max(axis=-1)
    out = np.full(A.shape[0], np.nan)
    ok = np.flatnonzero(alpha < -STABILITY_MARGIN)
    if ok.size:
        lam, V = lam[ok], V[ok]
        Bm = np.linalg.solve(V, B[ok].astype(complex))
        Cm = C[ok] @ V
        Gc = np.conj(np.swapaxes(Cm, -1, -2)) @ Cm          # [k, l] = c_k^H c_l
        Pt = -Gc / (np.conj(lam)[:, :, None] + lam[:, None, :])
        J2sq = np.conj(np.swapaxes(Bm, -1, -2)) @ Pt @ Bm
        tr = np.diagonal(J2sq, axis1=-2, axis2=-1).real.sum(axis=-1)
        out[ok] = np.sqrt(np.maximum(tr, 0.0))
    return alpha, out


def h2_norm_one(A, B, C, alpha: float) -> float | None:
    """:func:`h2_norm` of one loop (the per-sample reference path); None where it is NaN."""
    if not alpha < -STABILITY_MARGIN:
        return None
    J = float(h2_norm(np.asarray(A)[None], np.asarray(B)[None], np.asarray(C)[None])[1][0])
    return J if np.isfinite(J) else None


def h2_refined(A, B, C, corrections: int = 4) -> float:
    """The H2 norm of one loop from the observability Gramian refined in extended precision
    (the accuracy reference of :func:`h2_norm`, slow): ``P`` from SciPy's Lyapunov solver on
    the diagonally balanced realization, then ``corrections`` times ``P += dP`` with
    ``A^T dP + dP A = -R`` and the residual ``R = A^T P + P A + C^T C`` formed in
    ``numpy.longdouble`` (64-bit mantissa on x86)."""
    from replicate.core.lti import lyap

    from replicate.core.lti import diagonal_balance

    A, B, C = (np.asarray(x, dtype=float) for x in (A, B, C))
    t = diagonal_balance(A)
    A, B, C = A * (t[None, :] / t[:, None]), B / t[:, None], C * t[None, :]
    L = np.longdouble
    Q = C.T @ C
    PL = lyap(A.T, -Q).astype(L)
    AL, QL = A.astype(L), C.astype(L).T @ C.astype(L)
    for _ in range(corrections):
        R = AL.T @ PL + PL @ AL + QL
        PL = PL + lyap(A.T, -R.astype(float)).astype(L)
    BL = B.astype(L)
    return float(np.sqrt(np.trace(BL.T @ PL @ BL)))


def solve_lower(M: np.ndarray, X: np.ndarray) -> np.ndarray:
    """``M^-1 X`` for each sample (``M`` (N, q, q), ``X`` (N, q, k)): the velocity rows of
    a second-order model ``M q'' = X [q; q'; u]`` made explicit."""
    return np.linalg.solve(M, X)


def generalized_eigh(K: np.ndarray, M: np.ndarray):
    """``K v = w2 M v`` for each sample (symmetric K, positive definite M): ascending
    ``w2`` (N, q) and M-orthonormal ``V`` (N, q, q).

    LAPACK's ``dsygvd`` once per sample: the routine (and arguments) of
    ``scipy.linalg.eigh(K, M)``, which the papers' models call, so the modes match theirs to
    the bit for equal inputs. (A Cholesky reduction with ``numpy.linalg.eigh`` on the stack
    would be faster but differs by 3e-8 on the first flexible mode of the Forbes 2012 beam,
    whose stiffness spans eight decades: more than the sweep's tolerance.)
    """
    from scipy.linalg.lapack import dsygvd

    N, q = K.shape[0], K.shape[-1]
    w2, V = np.empty((N, q)), np.empty((N, q, q))
    for i in range(N):
        w, v, info = dsygvd(K[i], M[i], itype=1, jobz="V", uplo="L")
        if info != 0:
            raise ComputeError(f"generalized eigenproblem of sample {i}: LAPACK dsygvd info = {info} "
                               f"(mass matrix not positive definite?)")
        w2[i], V[i] = w, v
    return w2, V


def modal_damping(M: np.ndarray, K: np.ndarray, zeta: np.ndarray) -> np.ndarray:
    """``D = M Q diag(2 zeta omega) Q^T M`` over the flexible modes of ``K q = omega^2 M q``
    (mass-normalized Q, the rigid mode dropped: Damaren 2000's modal damping,
    :func:`replicate.damaren2000.model.damping_matrix`), ``zeta`` (N,) [-]."""
    w2, Q = generalized_eigh(K, M)
    w = np.sqrt(np.clip(w2[:, 1:], 0.0, None))
    Qf = Q[:, :, 1:]
    MQ = M @ Qf
    return (MQ * (2 * np.asarray(zeta, dtype=float)[:, None, None] * w[:, None, :])) @ np.swapaxes(MQ, -1, -2)


def lift(M: np.ndarray, mats: Mapping[str, np.ndarray], keys=("A", "B1", "B2")) -> dict:
    """The first-order model x = [q, q'] of ``M q'' = ...`` with its velocity rows
    multiplied by M (the descriptor form E x' = (E A) x + (E B) u, E = blkdiag(I, M)): for
    the papers' mechanical plants E A and E B are affine in masses, inertias and
    stiffnesses although A and B are not (:func:`affine` fits the lifted form)."""
    n = M.shape[-1]
    out = dict(mats)
    for k in keys:
        X = np.asarray(mats[k], dtype=float)
        out[k] = np.concatenate([X[:n], M @ X[n:]], axis=0)
    out["M"] = M
    return out


def unlift(X: Mapping[str, np.ndarray], keys=("A", "B1", "B2")) -> dict:
    """Inverse of :func:`lift` on a stack: the velocity rows solved with each sample's M
    (one :func:`solve_lower` for all ``keys`` together)."""
    M = X["M"]
    n = M.shape[-1]
    widths = [X[k].shape[-1] for k in keys]
    low = solve_lower(M, np.concatenate([X[k][:, n:] for k in keys], axis=-1))
    out = dict(X)
    j = 0
    for k, w in zip(keys, widths):
        out[k] = np.concatenate([X[k][:, :n], low[:, :, j:j + w]], axis=-2)
        j += w
    return out


def closed_loop(P: Mapping[str, np.ndarray], Ac, Bc, Cc):
    """Stacked closed loops w -> z of a generalized plant (``A, B1, B2, C1, C2, D12, D21``,
    each (N, ...)) with the fixed strictly proper controller ``x_c' = Ac x_c + Bc y``,
    ``u = -Cc x_c`` (:func:`replicate.core.h2.closed_loop`, Forbes 2011, Sec. 4):
    ``A_zw = [[A, -B2 Cc], [Bc C2, Ac]]``, ``B_zw = [[B1], [Bc D21]]``, ``C_zw = [C1, -D12 Cc]``."""
    Ac, Bc, Cc = (np.atleast_2d(np.asarray(m, dtype=float)) for m in (Ac, Bc, Cc))
    A, B1, B2, C1, C2, D12, D21 = (P[k] for k in ("A", "B1", "B2", "C1", "C2", "D12", "D21"))
    N, nc = A.shape[0], Ac.shape[0]
    top = np.concatenate([A, -B2 @ Cc], axis=-1)
    bot = np.concatenate([Bc @ C2, np.broadcast_to(Ac, (N, nc, nc))], axis=-1)
    Acl = np.concatenate([top, bot], axis=-2)
    Bcl = np.concatenate([B1, Bc @ D21], axis=-2)
    Ccl = np.concatenate([C1, -D12 @ Cc], axis=-1)
    return Acl, Bcl, Ccl
