"""KYP matrices of the two-link ``G(s) = g(s) Z`` controllers (Sec. 6.2) without an LMI
(issue 12, item 2: the embedding of the lower-order designs into the full-order search).

The re-optimized Table 4 designs sit on the SPR constraint (``(1 + w^2/a^2) Re g`` down to
~3e-6 on the grid), so the LMI solver cannot resolve their KYP margin
(:func:`replicate.forbes2011.embedding.kyp_matrix` fails for n >= 3). The structure gives
the certificate directly:

* SISO: ``g`` SPR means ``g(s - delta)`` PR for some ``delta > 0``. The spectral factor
  ``m(s)/d(s)`` of ``g(s - delta) + g(-s - delta)`` (roots of an even polynomial of degree
  ``2 (n - 1)``, the left half-plane ones) realized on the same ``(A + delta I, b)`` as
  ``L (sI - A - delta I)^-1 b`` gives ``P`` from the Lyapunov equation
  ``P (A + delta I) + (A + delta I)^T P = -L^T L``; then ``P b = c^T`` (positive real
  lemma) and ``P A + A^T P = -L^T L - 2 delta P < 0``: a strict KYP matrix of the
  unchanged controller, margin ``2 delta lambda_min(P)``.
* MIMO: with ``B = b (x) Z^(1/2)``, ``C = c (x) Z^(1/2)`` (the same ``g(s) Z``),
  ``P (x) I_2`` is a KYP matrix.

Orders whose Ritz optimum stalls (``h_n`` ~ 0, the same controller as order n - 1 up to a
near pole-zero cancellation) have a singular ``P``; they are rejected (DesignError), as the
single-link search skips them.
"""
from __future__ import annotations

import numpy as np
from numpy.polynomial import polynomial as Pl

from replicate.core.lti import evalfr
from replicate.forbes2011.embedding import triangle_indices
from replicate.forbes2011.twolink.controllers import DesignError, kron, ritz_siso

__all__ = ["spectral_kyp", "ritz_mimo_kyp", "embed", "unpack", "build", "partial_grad", "DELTA_REL", "COND_MIN"]

#: shift delta as a fraction of the Ritz pole a [1/s]
DELTA_REL = 1e-6
#: smallest accepted lambda_min(P) / lambda_max(P)
COND_MIN = 1e-12


def spectral_kyp(Ac, Bc, Cc, delta: float) -> np.ndarray:
    """KYP matrix ``P`` (``P > 0``, ``P Ac + Ac^T P < 0``, ``P Bc = Cc^T`` exactly) of a SISO
    controller with no feedthrough from the spectral factor of ``g(s - delta) + g(-s - delta)``
    (module docstring); ``delta`` [1/s] > 0. DesignError when ``g(s - delta)`` is not PR or
    ``P`` is not definite."""
    from replicate.core.lti import lyap

    A = np.asarray(Ac, dtype=float)
    b = np.asarray(Bc, dtype=float).reshape(-1, 1)
    c = np.asarray(Cc, dtype=float).reshape(1, -1)
    n = A.shape[0]
    Ad = A + delta * np.eye(n)
    lam = np.linalg.eigvals(Ad)
    if not delta > 0 or np.max(lam.real) >= 0:
        raise DesignError(f"shift delta = {delta} leaves A + delta I not Hurwitz")
    d = np.real(np.poly(lam))[::-1]  # ascending coefficients
    # numerator of g(s - delta) (degree n - 1) by least squares on a circle of radius max |lam|
    sk = np.max(np.abs(lam)) * np.exp(1j * np.linspace(0.3, 2 * np.pi - 0.3, 2 * n))
    X = evalfr(Ad, b, np.eye(n), None, sk)[:, :, 0]  # (s I - Ad)^-1 b at each s
    gk = X @ c.ravel()
    num = np.linalg.lstsq(np.vander(sk, n, increasing=True), gk * Pl.polyval(sk, d), rcond=None)[0].real
    flip = (-1.0) ** np.arange(n + 1)
    N = np.trim_zeros(Pl.polyadd(Pl.polymul(num, d * flip), Pl.polymul(num * flip[:n], d)), "b")
    r = Pl.polyroots(N) if N.size > 1 else np.array([])
    if np.any(np.abs(r.real) <= 1e-9 * np.abs(r)):
        raise DesignError(f"g(s - {delta:g}) is not strictly positive real (roots on the imaginary axis)")
    lhp = r[r.real < 0]
    kappa = N[-1] * (-1.0) ** len(lhp)
    if kappa <= 0:
        raise DesignError(f"g(s - {delta:g}) is not positive real (sign of the leading coefficient)")
    m = np.sqrt(kappa) * np.real(Pl.polyfromroots(lhp))
    wk = Pl.polyval(sk, m) / Pl.polyval(sk, d)
    L = np.linalg.lstsq(np.vstack([X.real, X.imag]), np.concatenate([wk.real, wk.imag]), rcond=None)[0][None, :]
    P = lyap(Ad.T, -L.T @ L)
    P = 0.5 * (P + P.T)
    # restore P b = c^T exactly (symmetric rank-2 update, as embedding.kyp_matrix)
    E = c.T - P @ b
    bb = (b.T @ b).item()
    P = P + (E @ b.T + b @ E.T) / bb - (b.T @ E).item() * (b @ b.T) / bb ** 2
    ev = np.linalg.eigvalsh(P)
    if ev[0] <= COND_MIN * ev[-1] or np.max(np.linalg.eigvalsh(P @ A + A.T @ P)) >= 0:
        raise DesignError(f"spectral KYP matrix not definite (lambda_min/lambda_max = {ev[0] / ev[-1]:.1e}): "
                          "a near pole-zero cancellation (stalled Ritz order)?")
    return P


def ritz_mimo_kyp(a: float, h, Z, delta_rel: float = DELTA_REL) -> tuple:
    """``(Ac, Bc, Cc, Pc)``: a realization of ``g(s) Z`` (Sec. 6.2, ``a`` [1/s], ``h``, ``Z``
    2x2 SPD) with ``Bc = b (x) Z^(1/2)``, ``Cc = c (x) Z^(1/2)`` and its KYP matrix
    ``Pc = P (x) I_2`` (:func:`spectral_kyp` with ``delta = delta_rel a``)."""
    from scipy.linalg import sqrtm

    Ag, Bg, Cg = ritz_siso(a, h)
    P = spectral_kyp(Ag, Bg, Cg, delta_rel * a)
    Zh = np.real(sqrtm(0.5 * (np.asarray(Z, dtype=float) + np.asarray(Z, dtype=float).T)))
    I2 = np.eye(2)
    return kron(Ag, I2), kron(Bg, Zh), kron(Cg, Zh), kron(P, I2)


# ---------------------------------------------------------------- full-order KYP coordinates
# Every MIMO SPR controller of order n has, where its KYP matrix is the identity,
# Ac = U - U^T - L L^T, Bc = b (n x 2), Cc = b^T (single-link: embedding.py); a lower-order
# design with KYP matrix Pc, padded with decoupled states x' = -alpha x, has the same G(s).

def unpack(x, n) -> tuple:
    """``(Ac, Bc, Cc, Kp)`` of ``x = [U (n(n-1)/2), L (n(n+1)/2), b (2n, row-major), Kp log-Cholesky (3)]``."""
    from replicate.forbes2011.twolink.controllers import kp_from_x

    x = np.asarray(x, dtype=float)
    iu, il = triangle_indices(n)
    nu, nl = len(iu[0]), len(il[0])
    if x.size != nu + nl + 2 * n + 3:
        raise DesignError(f"order-{n} MIMO SPR design needs {nu + nl + 2 * n + 3} variables, got {x.size}")
    U = np.zeros((n, n))
    U[iu] = x[:nu]
    L = np.zeros((n, n))
    L[il] = x[nu:nu + nl]
    b = x[nu + nl:nu + nl + 2 * n].reshape(n, 2)
    return U - U.T - L @ L.T, b, b.T.copy(), kp_from_x(x[-3:])


def embed(Ac, Bc, Cc, Pc, Kp, n, alpha=None) -> np.ndarray:
    """Design vector of order ``n`` with the transfer function of ``(Ac, Bc, Cc)`` (KYP matrix
    ``Pc``: ``Pc Bc = Cc^T``) padded with ``n - n_0`` states ``x' = -alpha x`` (default: the
    largest |eigenvalue| of Ac), and ``Kp`` [N/m]."""
    from replicate.forbes2011.embedding import pad, to_kyp_coordinates
    from replicate.forbes2011.twolink.controllers import chol2_inverse

    if np.shape(Ac)[0] > n:  # this package's DesignError, before the shared padding raises its own
        raise DesignError(f"cannot embed an order-{np.shape(Ac)[0]} controller in order {n}")
    A, b = pad(*to_kyp_coordinates(Ac, Bc, Cc, Pc), n, alpha)
    iu, il = triangle_indices(n)
    Q = -0.5 * (A + A.T)
    L = np.linalg.cholesky(0.5 * (Q + Q.T))
    return np.concatenate([(0.5 * (A - A.T))[iu], L[il], b.ravel(), chol2_inverse(Kp)])


def build(lin, W, n):
    """``build(x) -> (GeneralizedPlant, Ac, Bc, Cc)`` of :func:`unpack`
    (:func:`replicate.core.j2opt.closed_loop_j2`)."""
    from replicate.forbes2011.twolink.plant import generalized_plant

    def b_(x):
        Ac, Bc, Cc, Kp = unpack(x, n)
        return generalized_plant(lin, W, Kp), Ac, Bc, Cc
    return b_


def partial_grad(lin, W, n):
    """Analytic dJ2/dx of :func:`build`: dJ/dU = (G_A - G_A^T)[iu], dJ/dL = (-(G_A + G_A^T) L)[il],
    dJ/db = G_B + G_C^T, Kp through its Cholesky factor."""
    from replicate.forbes2011.twolink.controllers import kp_from_x
    from replicate.forbes2011.twolink.gradients import chol_dirs, gradient_blocks

    iu, il = triangle_indices(n)
    nu, nl = len(iu[0]), len(il[0])

    def pg(x, cl, gA, gB, gC):
        Kp = kp_from_x(x[-3:])
        G_Ac, G_Bc, G_Cc, G_Kp = gradient_blocks(lin, W, Kp, gA, gB, gC)
        L = np.zeros((n, n))
        L[il] = x[nu:nu + nl]
        g = np.concatenate([(G_Ac - G_Ac.T)[iu], (-(G_Ac + G_Ac.T) @ L)[il], (G_Bc + G_Cc.T).ravel(),
                            [np.sum(G_Kp * dK) for dK in chol_dirs(kp_from_x, x[-3:])]])
        return np.arange(x.size), g
    return pg
