"""Hybrid passivity/finite-gain parameters of SISO LTI systems and grid-free certificates.

For ``g(s) = C (sI - A)^-1 B + D`` (Forbes & Damaren 2012, Sec. III-B):
``delta = inf_{|w| < w_c} Re g(jw)``, ``kappa = sup_{|w| < w_c} |g(jw)|``,
``gamma = sup_{|w| >= w_c} |g(jw)|``; ``w_c`` is where passivity (``Re g >= 0``) is first lost.

Level crossings are found without a grid as the imaginary-axis zeros of a para-Hermitian
system (``g(s) + g(-s) - 2 level`` for the real part, ``level^2 - g(-s) g(s)`` for the gain),
computed as finite generalized eigenvalues of the Rosenbrock pencil. A band bound is
certified when the level is crossed nowhere inside the band and holds at one point of it.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from replicate.core.lti import System, freqresp, zeros

__all__ = ["ss_zeros", "real_part_crossings", "gain_crossings", "passivity_loss_frequency",
           "HybridParameters", "hybrid_parameters", "certify_real_part_above", "certify_gain_below"]


def _abcd(A, B, C, D):
    A = np.atleast_2d(np.asarray(A, dtype=float))
    B = np.asarray(B, dtype=float).reshape(A.shape[0], 1)
    C = np.asarray(C, dtype=float).reshape(1, A.shape[0])
    D = np.asarray(D if D is not None else 0.0, dtype=float).reshape(1, 1)
    return A, B, C, D


def _resp(A, B, C, D, w):
    """g(jw) by a linear solve per frequency (exact at isolated points)."""
    return freqresp(A, B, C, D, w, method="solve")[:, 0, 0]


def ss_zeros(A, B, C, D) -> np.ndarray:
    """Finite transmission zeros of ``(A, B, C, D)`` (:func:`replicate.core.lti.zeros`: for a
    SISO system the finite generalized eigenvalues of ``[[A, B], [C, D]] - s [[I, 0], [0, 0]]``)."""
    return zeros(System(A, B, C, D))


def _imag_axis(z, tol):
    scale = np.maximum(np.abs(z), 1.0)
    w = np.abs(z[np.abs(z.real) <= tol * scale].imag)
    return np.unique(np.round(w, 10))


def real_part_crossings(A, B, C, D, level: float, tol: float = 1e-7) -> np.ndarray:
    """Frequencies ``w >= 0`` [rad/s] where ``Re g(jw) = level``: imaginary-axis zeros of
    ``g(s) + g(-s) - 2 level``."""
    A, B, C, D = _abcd(A, B, C, D)
    n = A.shape[0]
    Ap = np.block([[A, np.zeros((n, n))], [np.zeros((n, n)), -A]])
    Bp = np.vstack([B, B])
    Cp = np.hstack([C, -C])
    Dp = 2 * D - 2 * level
    w = _imag_axis(ss_zeros(Ap, Bp, Cp, Dp), tol)
    # keep true crossings (the pencil can return spurious near-axis zeros for lossless parts)
    if w.size:
        g = _resp(A, B, C, D, w)
        w = w[np.abs(g.real - level) <= 1e-6 * np.maximum(max(abs(level), 1e-300), np.abs(g))]
    return w


def gain_crossings(A, B, C, D, level: float, tol: float = 1e-7) -> np.ndarray:
    """Frequencies ``w >= 0`` [rad/s] where ``|g(jw)| = level``: imaginary-axis zeros of
    ``level^2 - g(-s) g(s)``."""
    A, B, C, D = _abcd(A, B, C, D)
    n = A.shape[0]
    # g(-s) = (-A, B, -C, D); series g(-s) g(s): states [x, x~]
    As = np.block([[A, np.zeros((n, n))], [B @ C, -A]])
    Bs = np.vstack([B, B @ D])
    Cs = np.hstack([D @ C, -C])  # output of g(-s) driven by the output of g(s)
    Ds = D @ D
    w = _imag_axis(ss_zeros(As, Bs, -Cs, level**2 - Ds), tol)
    if w.size:
        m = np.abs(_resp(A, B, C, D, w))
        w = w[np.abs(m - level) <= 1e-6 * max(level, 1e-12)]
    return w


def passivity_loss_frequency(A, B, C, D, omega) -> float | None:
    """``w_c``: the first frequency [rad/s] of the grid ``omega`` (refined by bisection)
    where ``Re g(jw)`` turns negative; None if it never does on the grid."""
    A, B, C, D = _abcd(A, B, C, D)
    omega = np.asarray(omega, dtype=float)
    re = _resp(A, B, C, D, omega).real if omega.size < 2000 else _fast(A, B, C, D, omega).real
    neg = np.nonzero(re < 0)[0]
    if neg.size == 0:
        return None
    k = neg[0]
    if k == 0:
        return float(omega[0])
    lo, hi = omega[k - 1], omega[k]
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        if _resp(A, B, C, D, mid)[0].real < 0:
            hi = mid
        else:
            lo = mid
    return float(0.5 * (lo + hi))


def _fast(A, B, C, D, omega):
    """g(jw) on a dense grid by the modal residue sum (one eigendecomposition)."""
    return freqresp(A, B, C, D, omega, method="eig")[:, 0, 0]


@dataclass(frozen=True)
class HybridParameters:
    """delta, kappa, gamma of Sec. III-B on the band split at ``omega_c`` [rad/s]."""

    omega_c: float
    delta: float
    kappa: float
    gamma: float
    omega_delta: float
    omega_gamma: float


def hybrid_parameters(A, B, C, D, omega_c: float, omega) -> HybridParameters:
    """delta, kappa (over ``0 <= w < omega_c``) and gamma (over ``w >= omega_c``) on the
    dense grid ``omega`` [rad/s] (the band edge ``omega_c`` itself is added to the grid)."""
    if not omega_c > 0:
        raise ValueError(f"omega_c must be positive, got {omega_c}")
    A, B, C, D = _abcd(A, B, C, D)
    omega = np.unique(np.concatenate([np.asarray(omega, dtype=float), [0.0, omega_c]]))
    g = _fast(A, B, C, D, omega)
    lo, hi = omega < omega_c, omega >= omega_c
    kd = int(np.argmin(g.real[lo]))
    kg = int(np.argmax(np.abs(g[hi])))
    return HybridParameters(float(omega_c), float(g.real[lo][kd]), float(np.abs(g[lo]).max()),
                            float(np.abs(g[hi][kg])), float(omega[lo][kd]), float(omega[hi][kg]))


def certify_real_part_above(A, B, C, D, level: float, band) -> bool:
    """True iff ``Re g(jw) > level`` for every ``w`` in ``band = (lo, hi)`` [rad/s], without
    a grid: no crossing of the level inside the closed band and the bound holds at its centre."""
    A, B, C, D = _abcd(A, B, C, D)
    lo, hi = band
    w = real_part_crossings(A, B, C, D, level)
    if np.any((w >= lo) & (w <= hi)):
        return False
    return bool(_resp(A, B, C, D, 0.5 * (lo + hi))[0].real > level)


def certify_gain_below(A, B, C, D, level: float, band) -> bool:
    """True iff ``|g(jw)| < level`` for every ``w`` in ``band = (lo, hi)`` (``hi`` may be inf)."""
    A, B, C, D = _abcd(A, B, C, D)
    lo, hi = band
    w = gain_crossings(A, B, C, D, level)
    if np.any((w >= lo) & (w <= hi)):
        return False
    probe = 0.5 * (lo + hi) if np.isfinite(hi) else lo
    return bool(abs(_resp(A, B, C, D, probe)[0]) < level)
