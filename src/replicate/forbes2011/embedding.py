"""Full-order SPR search that contains every lower-order design (issue 12, item 2).

Every strictly positive real controller of order ``n_c`` has, in the coordinates where the
KYP matrix is the identity (``x~ = Pc^(1/2) x``, eqs. (1a)-(1b) with ``Pc = I``), the form

    Ac = U - U^T - L L^T,    Bc = b,    Cc = b^T,

``U`` strictly upper triangular, ``L`` lower triangular: then ``Ac + Ac^T = -2 L L^T``
(``-Qc``) and ``Pc Bc = Cc^T``, so ``g(s) = b^T (sI - Ac)^-1 b`` is SPR whenever ``L`` is
nonsingular and ``b != 0``, with no constraint left for the optimizer. The controllers of
eq. (7) (Sec. 5.3) are a subset of this set, and so is every lower-order SPR controller
padded with ``n_c - n`` decoupled states (``b = 0`` there, ``L = sqrt(alpha) I``): the
padded controller has the same transfer function, hence the same J2. Starting a descent
method from those embeddings makes ``J2(full order) <= J2(lower order)`` hold by
construction.

Design variables ``x = [U (n_c (n_c - 1) / 2), L (n_c (n_c + 1) / 2), b (n_c), log Kp]``.
"""
from __future__ import annotations

from functools import partial

import numpy as np

from replicate.core import j2opt
from replicate.core.h2 import UnstableError, closed_loop, h2_norm_and_gradient
from replicate.forbes2011.controllers import DesignError, marquez_damaren

__all__ = ["unpack", "pack", "objective", "to_kyp_coordinates", "pad", "embed", "optimize", "kyp_matrix", "embedded_J2",
           "triangle_indices"]

#: failure value of :func:`objective` (the single-link designs' value, design.PENALTY)
PENALTY = 1e6


def triangle_indices(n):
    """``(iu, il)``: the entries of ``U`` (strictly upper triangular) and ``L`` (lower
    triangular) of order ``n`` in the design vector, in row-major order."""
    return np.triu_indices(n, 1), np.tril_indices(n)


def unpack(x, n):
    """``(Ac, Bc, Cc, Kp)`` of the design vector ``x`` for order ``n``."""
    x = np.asarray(x, dtype=float)
    iu, il = triangle_indices(n)
    nu, nl = len(iu[0]), len(il[0])
    if x.size != nu + nl + n + 1:
        raise DesignError(f"order-{n} SPR design needs {nu + nl + n + 1} variables, got {x.size}")
    U = np.zeros((n, n))
    U[iu] = x[:nu]
    L = np.zeros((n, n))
    L[il] = x[nu:nu + nl]
    b = x[nu + nl:nu + nl + n][:, None]
    return U - U.T - L @ L.T, b, b.T.copy(), float(np.exp(x[-1]))


def pack(Ac, b, Kp):
    """Inverse of :func:`unpack` for ``Ac`` with ``Ac + Ac^T < 0`` (KYP coordinates)."""
    n = Ac.shape[0]
    iu, il = triangle_indices(n)
    S = 0.5 * (Ac - Ac.T)
    Q = -0.5 * (Ac + Ac.T)
    try:
        L = np.linalg.cholesky(0.5 * (Q + Q.T))
    except np.linalg.LinAlgError:
        # -(Ac + Ac^T) not positive definite to round-off: the KYP coordinates of a design on the
        # SPR boundary (seen with NumPy's AVX-512 dispatch disabled): that start cannot be embedded
        lam = float(np.linalg.eigvalsh(0.5 * (Q + Q.T)).min())
        raise DesignError(f"KYP coordinates need -(Ac + Ac^T) > 0, its smallest eigenvalue is {lam:.3g}") from None
    return np.concatenate([S[iu], L[il], np.ravel(b), [np.log(Kp)]])


def objective(model, x, n):
    """J2 and its exact gradient with respect to ``x`` (PENALTY, 0 for an unstable loop)."""
    return j2opt.evaluate(partial(_j2, model, n), x, PENALTY)


def _j2(model, n, x):
    """:func:`objective`'s ``fun_grad`` (a malformed ``x`` raises DesignError: an error, not
    an infeasible point)."""
    Ac, Bc, Cc, Kp = unpack(x, n)
    P = model.plant(Kp)
    cl = closed_loop(P, Ac, Bc, Cc)
    with j2opt.infeasible_on(UnstableError):
        J, gA, gB, gC = h2_norm_and_gradient(cl.A, cl.B, cl.C)
    N = P.A.shape[0]
    G_A = gA[N:, N:]
    G_B = gA[N:, :N] @ P.C2.T + gB[N:] @ P.D21.T
    G_C = -P.B2.T @ gA[:N, N:] - P.D12.T @ gC[:, N:]
    iu, il = triangle_indices(n)
    Lm = np.zeros((n, n))
    nu = len(iu[0])
    Lm[il] = x[nu:nu + len(il[0])]
    gU = (G_A - G_A.T)[iu]
    gL = (-(G_A + G_A.T) @ Lm)[il]
    gb = G_B[:, 0] + G_C[0, :]
    gKp = np.sum(gA[:N, :N] * model.dA_dKp)
    dC1 = getattr(model, "dC1_dKp", None)
    if dC1 is not None:
        gKp += np.sum(gC[:, :N] * dC1)
    dB1 = getattr(model, "dB1_dKp", None)
    if dB1 is not None:
        gKp += np.sum(gB[:N] * dB1)
    return J, np.concatenate([gU, gL, gb, [gKp * Kp]])


def kyp_matrix(Ac, Bc, Cc, *, solver="CLARABEL"):
    """A KYP matrix ``Pc > 0`` with ``Pc Ac + Ac^T Pc < 0`` and ``Pc Bc = Cc^T`` exactly
    (SISO; the LMI's solution (:func:`replicate.core.passivity.kyp_lmi`), then the equality
    restored by a symmetric rank-2 update)."""
    from replicate.core.passivity import kyp_lmi

    Ac, Bc, Cc = (np.atleast_2d(np.asarray(m, dtype=float)) for m in (Ac, Bc, Cc))
    _, Pv, _ = kyp_lmi(Ac, Bc, Cc, strict=True, solver=solver)
    if Pv is None:
        raise DesignError("no KYP matrix: the controller is not SPR")
    Pv = 0.5 * (Pv + Pv.T)
    E = Cc.T - Pv @ Bc
    bb = (Bc.T @ Bc).item()
    Pv = Pv + (E @ Bc.T + Bc @ E.T) / bb - (Bc.T @ E).item() * (Bc @ Bc.T) / bb ** 2
    if np.min(np.linalg.eigvalsh(Pv)) <= 0 or np.max(np.linalg.eigvalsh(Pv @ Ac + Ac.T @ Pv)) >= 0:
        raise DesignError("KYP matrix lost definiteness in the equality update")
    return Pv


def to_kyp_coordinates(Ac, Bc, Cc, Pc=None):
    """``(Ac~, b~)`` with ``Cc~ = b~^T``: the similarity ``T = Pc^(1/2)``, after a diagonal
    balancing of ``Ac`` and ``||Bc|| = ||Cc||`` (the third-order realization spans ~12
    decades; neither changes the transfer function)."""
    from scipy.linalg import matrix_balance, sqrtm

    Ac, Bc, Cc = (np.atleast_2d(np.asarray(m, dtype=float)) for m in (Ac, Bc, Cc))
    if Pc is None:
        _, D = matrix_balance(Ac, permute=False)
        Di = np.linalg.inv(D)
        Ac, Bc, Cc = Di @ Ac @ D, Di @ Bc, Cc @ D
        beta = np.sqrt(np.linalg.norm(Cc) / np.linalg.norm(Bc))
        Bc, Cc = Bc * beta, Cc / beta
        Pc = kyp_matrix(Ac, Bc, Cc)
    T = np.real(sqrtm(0.5 * (Pc + Pc.T)))
    Ti = np.linalg.inv(T)
    return T @ Ac @ Ti, T @ Bc


def pad(A0, b0, n, alpha=None):
    """``(A, b)`` of order ``n``: the controller ``(A0, b0, b0^T)`` in KYP coordinates plus
    ``n - n_0`` decoupled states ``x' = -alpha x`` (no input, no output; default ``alpha``:
    the largest |eigenvalue| of A0), so the transfer function is unchanged. SISO and MIMO
    (``b0`` with one column per input); also used by the two-link embedding."""
    n0 = A0.shape[0]
    if n0 > n:
        raise DesignError(f"cannot embed an order-{n0} controller in order {n}")
    alpha = float(np.max(np.abs(np.linalg.eigvals(A0)))) if alpha is None else alpha
    A = np.zeros((n, n))
    A[:n0, :n0] = A0
    A[n0:, n0:] = -alpha * np.eye(n - n0)
    b = np.zeros((n, b0.shape[1]))
    b[:n0] = b0
    return A, b


def embed(Ac, Bc, Cc, Kp, n, *, alpha=None, Pc=None):
    """Design vector of order ``n`` equal to the lower-order SPR controller (Ac, Bc, Cc)
    padded with ``n - n_0`` decoupled states ``x' = -alpha x`` (no input, no output)."""
    A, b = pad(*to_kyp_coordinates(Ac, Bc, Cc, Pc), n, alpha)
    return pack(A, b, Kp)


def optimize(model, x0, n, *, ftol=1e-12, maxiter=2000, Kp_bounds=(1e-4, 1e4)):
    """L-BFGS-B from ``x0`` (Kp [N/m] within ``Kp_bounds``, the bounds of the other
    optimizers); returns ``(x, J2, OptResult)``; never worse than the start
    (:func:`replicate.core.j2opt.minimize`, ``keep_best="start"``)."""
    x0 = np.asarray(x0, dtype=float)
    bounds = [(None, None)] * (x0.size - 1) + [tuple(np.log(Kp_bounds))]
    obj = j2opt.Objective(partial(_j2, model, n), failure=PENALTY)
    r = j2opt.minimize(obj, x0, method="L-BFGS-B", bounds=bounds, ftol=ftol, gtol=1e-10, maxiter=maxiter,
                       keep_best="start")
    return r.x, r.J2, r


def embedded_J2(M, md_x) -> float:
    """J2 of the eq. (5) controller ``md_x = [a, b, c, k1, k2, k3, Kp]`` on the embedded
    (balanced KYP) realization, as the full-order search evaluates its starts: the companion
    form of eq. (5) spans ~12 decades and its Lyapunov solution can lose every digit."""
    c = marquez_damaren(*md_x[:6])
    try:
        x = embed(c.Ac, c.Bc, c.Cc, md_x[6], M.n_states)
    except DesignError:
        return float("inf")
    return float(objective(M, x, M.n_states)[0])
