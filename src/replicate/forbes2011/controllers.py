"""The three SISO SPR controller parameterizations of Forbes & Damaren 2011, Sec. 5, each
returning the controller ``G = {Ac, Bc, Cc}`` (``u = -G y``, a :class:`~replicate.core.lti.System`)
and its exact derivatives with respect to the design variables (for the adjoint gradient of
J2 in :mod:`replicate.forbes2011.optimize`).

- :func:`ritz` (eq. (6), Sec. 5.2): ``g(s) = sum_n h_n (s - a)^(n-1) / (s + a)^n``.
- :func:`marquez_damaren` (eq. (5), Sec. 5.1): third order with the numerator of
  Marquez & Damaren (ref. [22]) from ``k1, k2, k3``.
- :func:`full_order` (eq. (7), Sec. 5.3): ``Ac = A - B2 Kc``, ``Kc = r^-1 B2^T X`` (LQR),
  ``Bc = Pc^-1 Kc^T`` with ``Pc Ac + Ac^T Pc = -Qc`` (KYP, eqs. (1a)-(1b)).

Invalid designs raise :class:`~replicate.errors.DesignError` (one line; a ``ComputeError``).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from replicate.core.h2 import care
from replicate.core.lti import System
from replicate.errors import DesignError  # an invalid design: a ComputeError (re-exported)

__all__ = ["DesignError", "Controller", "ritz", "ritz_freq", "marquez_damaren", "md_numerator",
           "md_feasible", "full_order", "MAX_ORDER"]

MAX_ORDER = 10


@dataclass(frozen=True)
class Controller:
    """A controller ``G = {Ac, Bc, Cc}`` (strictly proper) and its derivatives.

    G : System
        The controller ``x_c' = Ac x_c + Bc y``, ``u = -Cc x_c``; ``Ac``, ``Bc``, ``Cc`` are
        its matrices.
    dAc, dBc, dCc : ndarray, shape (p, ...) or None
        Derivatives of ``Ac``, ``Bc``, ``Cc`` with respect to the p controller parameters (Kp
        excluded).
    """

    G: System
    dAc: np.ndarray | None = None
    dBc: np.ndarray | None = None
    dCc: np.ndarray | None = None

    @property
    def Ac(self) -> np.ndarray:
        return self.G.A

    @property
    def Bc(self) -> np.ndarray:
        return self.G.B

    @property
    def Cc(self) -> np.ndarray:
        return self.G.C


def _ritz_A1(n: int) -> tuple[np.ndarray, np.ndarray]:
    """``Ac = a A1`` and ``Bc`` of the cascade realization of eq. (6):
    ``x_1 = y/(s + a)``, ``x_k = (s - a)/(s + a) x_(k-1)``, ``g = sum h_k x_k``."""
    A1 = np.zeros((n, n))
    B = np.zeros((n, 1))
    B[0, 0] = 1.0
    for k in range(n):
        A1[k, k] = -1.0
        if k > 0:
            A1[k] += A1[k - 1]
            A1[k, k - 1] -= 1.0
            B[k] += B[k - 1]
    return A1, B


def ritz(a: float, h) -> Controller:
    """Ritz controller of eq. (6); derivatives with respect to ``[h_1 .. h_n, a]``.

    Parameters
    ----------
    a : float
        Pole [1/s], must be positive (the denominator (s + a)^n is then Hurwitz).
    h : sequence of float
        Coefficients h_1..h_n, 1 <= n <= 10.
    """
    h = np.atleast_1d(np.asarray(h, dtype=float))
    n = h.size
    if not 1 <= n <= MAX_ORDER:
        raise DesignError(f"Ritz order n must be in 1..{MAX_ORDER}, got {n}")
    if not (np.isfinite(a) and a > 0):
        raise DesignError(f"Ritz pole a must be positive (Hurwitz denominator), got {a}")
    if not np.all(np.isfinite(h)):
        raise DesignError("Ritz coefficients h must be finite")
    A1, B = _ritz_A1(n)
    p = n + 1
    dA = np.zeros((p, n, n))
    dA[n] = A1
    dB = np.zeros((p, n, 1))
    dC = np.zeros((p, 1, n))
    for k in range(n):
        dC[k, 0, k] = 1.0
    return Controller(System(a * A1, B, h[None, :]), dA, dB, dC)


def ritz_freq(a: float, h, omega):
    """``g(j omega)`` of eq. (6) and its derivatives with respect to ``[h_1..h_n, a]``.

    Returns
    -------
    g : ndarray, complex, shape (len(omega),)
    dg : ndarray, complex, shape (n + 1, len(omega))
    """
    h = np.atleast_1d(np.asarray(h, dtype=float))
    omega = np.asarray(omega, dtype=float)
    if omega.size == 0:
        raise DesignError("frequency grid is empty")
    s = 1j * omega
    n = h.size
    basis = np.array([(s - a) ** k / (s + a) ** (k + 1) for k in range(n)])
    dbasis = np.array([-(k * (s - a) ** (k - 1) if k > 0 else 0 * s) / (s + a) ** (k + 1)
                       - (k + 1) * (s - a) ** k / (s + a) ** (k + 2) for k in range(n)])
    g = h @ basis
    dg = np.vstack([basis, (h @ dbasis)[None, :]])
    return g, dg


def md_numerator(a, b, c, k1, k2, k3):
    """Numerator ``[n2, n1, n0]`` of eq. (5) from ``k1, k2, k3`` (Marquez & Damaren, ref. [22]):
    ``n2 = (b c k1 + c k2 + a k3)/(a b c - c^2)``, ``n1 = (c^2 k1 + a c k2 + a^2 k3)/(a b c - c^2)``,
    ``n0 = k3 / c``."""
    den = a * b * c - c ** 2
    n2 = (b * c * k1 + c * k2 + a * k3) / den
    n1 = (c ** 2 * k1 + a * c * k2 + a ** 2 * k3) / den
    n0 = k3 / c
    return n2, n1, n0


def md_feasible(a, b, c, k1, k2, k3) -> str:
    """Empty string when the Sec. 5.1 constraints hold, else the first violated one."""
    if not (a > 0 and b > 0 and c > 0 and a * b > c):
        return f"denominator s^3 + {a:g} s^2 + {b:g} s + {c:g} is not Hurwitz (need a, b, c > 0 and ab > c)"
    if not k3 > 0:
        return f"k3 must be positive, got {k3:g}"
    if not k1 >= 0:
        return f"k1 must be non-negative, got {k1:g}"
    if not k2 > -2 * np.sqrt(k1 * k3):
        return f"k2 must exceed -2 sqrt(k1 k3) = {-2 * np.sqrt(k1 * k3):g}, got {k2:g}"
    return ""


def marquez_damaren(a, b, c, k1, k2, k3, *, check: bool = True) -> Controller:
    """Third-order controller of eq. (5) in controllable canonical form; derivatives with
    respect to ``[a, b, c, k1, k2, k3]`` (numerator derivatives by complex step: exact for
    this rational map)."""
    if check:
        msg = md_feasible(a, b, c, k1, k2, k3)
        if msg:
            raise DesignError(msg)
    x = np.array([a, b, c, k1, k2, k3], dtype=float)
    Ac = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [-c, -b, -a]])
    Bc = np.array([[0.0], [0.0], [1.0]])
    n2, n1, n0 = md_numerator(*x)
    Cc = np.array([[n0, n1, n2]])
    dA = np.zeros((6, 3, 3))
    dA[0, 2, 2] = dA[1, 2, 1] = dA[2, 2, 0] = -1.0
    dC = np.zeros((6, 1, 3))
    hstep = 1e-30
    for i in range(6):
        xc = x.astype(complex)
        xc[i] += 1j * hstep
        m2, m1, m0 = md_numerator(*xc)
        dC[i, 0] = np.array([m0, m1, m2]).imag / hstep
    return Controller(System(Ac, Bc, Cc), dA, np.zeros((6, 3, 1)), dC)


def full_order(A, B2, q, r, qc, dA_dKp=None) -> Controller:
    """Full-order SPR controller of eq. (7) (Sec. 5.3) and derivatives with respect to
    ``[q_1..q_N, r, qc_1..qc_N]`` and, when ``dA_dKp`` is given, ``Kp`` last.

    Parameters
    ----------
    A, B2 : ndarray
        Prewrapped plant (Kp loop closed) and control input.
    q, qc : array_like, positive
        diag(Q) of the LQR and diag(Qc) of eq. (1a).
    r : float, positive
        LQR control weight.
    """
    from replicate.core.lti import lyap

    q = np.asarray(q, dtype=float)
    qc = np.asarray(qc, dtype=float)
    N = A.shape[0]
    if q.shape != (N,) or qc.shape != (N,):
        raise DesignError(f"diag(Q) and diag(Qc) must have {N} entries")
    if not (np.all(q > 0) and np.all(qc > 0) and r > 0):
        raise DesignError("diag(Q), r and diag(Qc) must be positive (Sec. 5.3 constraints)")
    X = care(A, B2, np.diag(q), np.array([[r]]))  # LQR Riccati equation (core.h2, SciPy's solver)
    Kc = B2.T @ X / r
    Ac = A - B2 @ Kc
    Pc = lyap(Ac.T, -np.diag(qc))
    Pinv = np.linalg.inv(Pc)
    Bc = Pinv @ Kc.T
    p = 2 * N + 1 + (dA_dKp is not None)
    dAc = np.zeros((p, N, N))
    dBc = np.zeros((p, N, 1))
    dCc = np.zeros((p, 1, N))
    for i in range(p):
        dQ = np.zeros((N, N))
        dQc = np.zeros((N, N))
        dr = 0.0
        dAi = np.zeros((N, N))
        if i < N:
            dQ[i, i] = 1.0
        elif i == N:
            dr = 1.0
        elif i < 2 * N + 1:
            dQc[i - N - 1, i - N - 1] = 1.0
        else:
            dAi = dA_dKp
        if i < N + 1 or i == 2 * N + 1:
            rhs = dAi.T @ X + X @ dAi + dQ + (dr / r ** 2) * (X @ B2 @ B2.T @ X)
            dX = lyap(Ac.T, -rhs)
            dK = -dr / r ** 2 * (B2.T @ X) + B2.T @ dX / r
        else:
            dK = np.zeros_like(Kc)
        dA_c = dAi - B2 @ dK
        rhs2 = Pc @ dA_c + dA_c.T @ Pc + dQc
        dP = lyap(Ac.T, -rhs2)
        dAc[i] = dA_c
        dBc[i] = -Pinv @ dP @ Bc + Pinv @ dK.T
        dCc[i] = dK
    return Controller(System(Ac, Bc, Kc), dAc, dBc, dCc)
