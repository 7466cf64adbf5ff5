"""The three MIMO SPR controller parameterizations of Forbes & Damaren 2011, Sec. 6: their
realizations, and the unconstrained coordinates the optimizer searches over.

* 6.1 diagonal-decoupled third-order controllers, eq. (8), with the Marquez-Damaren
  numerator parameterization (SPR iff the denominators are Hurwitz and
  ``k1 >= 0, k2 > -2 sqrt(k1 k3), k3 > 0``).
* 6.2 ``G(s) = g(s) Z``, ``g`` the Ritz expansion of eq. (6), ``Z = Z^T > 0``.
* 6.3 full-order ``Ac = A - B2 Kc``, ``Kc`` the LQR gain of (Q, R), ``Bc = Pc^-1 Kc^T`` with
  ``Pc Ac + Ac^T Pc = -Qc`` (eq. 7 and eqs. 1a-1b).

Each acts as ``u = -G y`` on the generalized plant of eq. (4)
(:func:`replicate.forbes2011.twolink.plant.generalized_plant`, pre-wrapped with
``u = -Kp rho_mu + u_G``); each ``*_build`` returns ``build(x) -> (GeneralizedPlant, Ac, Bc,
Cc)``. The analytic gradients of J2 in these coordinates are
:mod:`replicate.forbes2011.twolink.gradients`.
"""
from __future__ import annotations

import numpy as np

from replicate.core import h2
from replicate.errors import DesignError  # an invalid design: a ComputeError (re-exported)
from replicate.forbes2011.controllers import ritz
from replicate.forbes2011.twolink.plant import generalized_plant

__all__ = ["kron", "chol2", "chol2_inverse", "sym_from_entries", "ritz_siso", "ritz_mimo",
           "ritz_re", "ritz_re_basis", "third_order_numerator", "third_order_ss", "decoupled_ss",
           "full_order_ss", "DesignError", "kp_from_x", "z_from_x", "hurwitz_cubic", "spr_ks", "decoupled_params",
           "decoupled_build", "decoupled_x_from", "ks_from_numerator", "ritz_params", "ritz_build", "ritz_fixed_build",
           "ritz_spr_constraint", "spr_margin", "full_order_params", "full_order_build", "H_SCALE", "EPS_SPR",
           "DELTA_K2"]


def kron(A, B) -> np.ndarray:
    """``A (x) B`` of two 2-D arrays: ``numpy.kron``'s products (each entry one product
    ``a_ij b_kl``, so bit-identical to it) without its generic-ndim overhead (~60 us a call;
    the two-link J2 gradients form ~20 000 per job)."""
    A, B = np.asarray(A), np.asarray(B)
    if A.ndim != 2 or B.ndim != 2:
        return np.kron(A, B)
    (m, n), (p, q) = A.shape, B.shape
    return (A[:, None, :, None] * B[None, :, None, :]).reshape(m * p, n * q)


def chol2(l11, l21, l22) -> np.ndarray:
    """Symmetric positive-definite 2x2 ``L L^T`` with ``L = [[e^l11, 0], [l21, e^l22]]``."""
    L = np.array([[np.exp(l11), 0.0], [l21, np.exp(l22)]])
    return L @ L.T


def chol2_inverse(S) -> tuple:
    """Inverse of :func:`chol2` (raises DesignError unless S is symmetric positive definite)."""
    S = np.asarray(S, dtype=float)
    if S.shape != (2, 2) or not np.allclose(S, S.T, rtol=0, atol=1e-12 * max(1.0, np.abs(S).max())):
        raise DesignError(f"matrix must be symmetric 2x2, got {S.tolist()}")
    if np.linalg.eigvalsh(S).min() <= 0:
        raise DesignError(f"matrix must be positive definite, got eigenvalues {np.linalg.eigvalsh(S).tolist()}")
    L = np.linalg.cholesky(S)
    return float(np.log(L[0, 0])), float(L[1, 0]), float(np.log(L[1, 1]))


def sym_from_entries(k11, k12, k22, name="Kp") -> np.ndarray:
    """``[[k11, k12], [k12, k22]]``; DesignError unless positive definite."""
    S = np.array([[k11, k12], [k12, k22]], dtype=float)
    if not np.all(np.isfinite(S)) or k11 <= 0 or k11 * k22 - k12**2 <= 0:
        raise DesignError(f"{name} = {S.tolist()} is not positive definite")
    return S


# ---------------------------------------------------------------- 6.2: Ritz g(s) Z

def ritz_siso(a: float, h) -> tuple:
    """``(Ac, Bc, Cc)`` of ``g(s) = sum_n h_n (s - a)^(n-1) / (s + a)^n``, eq. (6): the
    cascade realization of :func:`replicate.forbes2011.controllers.ritz` (order ``len(h)``,
    ``Ac = a A1`` linear in ``a``, ``Bc = [1 .. 1]^T``, ``Cc = h``; DesignError for an order
    outside 1..10, ``a <= 0`` or a non-finite ``h``)."""
    G = ritz(a, h).G
    return G.A, G.B, G.C


def ritz_re(a: float, h, omega) -> np.ndarray:
    """Re g(j omega) of eq. (6) at ``omega`` [rad/s] (closed form, linear in h)."""
    return ritz_re_basis(a, np.atleast_1d(h).size, omega) @ np.atleast_1d(np.asarray(h, dtype=float))


def ritz_re_basis(a: float, n: int, omega) -> np.ndarray:
    """Matrix ``R`` with ``Re g(j omega_i) = R[i] . h`` (the linear SPR constraints of Sec. 5.2)."""
    s = 1j * np.asarray(omega, dtype=float)
    allpass = (s - a) / (s + a)  # |allpass| = 1: no overflow at any omega
    return np.stack([(allpass**k / (s + a)).real for k in range(n)], axis=1)


def ritz_mimo(a: float, h, Z) -> tuple:
    """``G(s) = g(s) Z`` (Sec. 6.2): ``Ac = Ac_g (x) I_2``, ``Bc = Bc_g (x) Z``, ``Cc = Cc_g (x) I_2``."""
    Ag, Bg, Cg = ritz_siso(a, h)
    Z = np.asarray(Z, dtype=float)
    if Z.shape != (2, 2) or np.linalg.eigvalsh(0.5 * (Z + Z.T)).min() <= 0 or not np.allclose(Z, Z.T):
        raise DesignError(f"Z must be symmetric positive definite, got {Z.tolist()}")
    I2 = np.eye(2)
    return kron(Ag, I2), kron(Bg, Z), kron(Cg, I2)


# ---------------------------------------------------------------- 6.1: decoupled third order

def third_order_numerator(a, b, c, k1, k2, k3) -> np.ndarray:
    """Numerator ``[n2, n1, n0]`` of eq. (5) (Marquez-Damaren parameterization, Sec. 5.1).

    ``n2 = (b c k1 + c k2 + a k3) / (a b c - c^2)``, ``n1 = (c^2 k1 + a c k2 + a^2 k3) /
    (a b c - c^2)``, ``n0 = k3 / c``; then ``Re{N(jw) D(-jw)} = k1 w^4 + k2 w^2 + k3``.
    Raises DesignError for a non-Hurwitz denominator or k's outside the SPR set.
    """
    if not (a > 0 and b > 0 and c > 0 and a * b > c):
        raise DesignError(f"denominator s^3 + {a:g} s^2 + {b:g} s + {c:g} is not Hurwitz")
    if not (k1 >= 0 and k3 > 0 and k2 > -2.0 * np.sqrt(k1 * k3)):
        raise DesignError(f"(k1, k2, k3) = ({k1:g}, {k2:g}, {k3:g}) violate k1 >= 0, k2 > -2 sqrt(k1 k3), k3 > 0")
    den = a * b * c - c**2
    return np.array([(b * c * k1 + c * k2 + a * k3) / den, (c**2 * k1 + a * c * k2 + a**2 * k3) / den, k3 / c])


def third_order_ss(a, b, c, k1, k2, k3) -> tuple:
    """Controllable canonical realization of eq. (5)."""
    n2, n1, n0 = third_order_numerator(a, b, c, k1, k2, k3)
    Ac = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [-c, -b, -a]])
    Bc = np.array([[0.0], [0.0], [1.0]])
    Cc = np.array([[n0, n1, n2]])
    return Ac, Bc, Cc


def decoupled_ss(p1, p2) -> tuple:
    """Block-diagonal eq. (8) from ``p_i = (a, b, c, k1, k2, k3)`` of channel i."""
    A1, B1, C1 = third_order_ss(*p1)
    A2, B2, C2 = third_order_ss(*p2)
    Z3 = np.zeros((3, 3))
    return (np.block([[A1, Z3], [Z3, A2]]), np.block([[B1, np.zeros((3, 1))], [np.zeros((3, 1)), B2]]),
            np.block([[C1, np.zeros((1, 3))], [np.zeros((1, 3)), C2]]))


# ---------------------------------------------------------------- 6.3: full order (KYP)

def full_order_ss(A, B2, q_diag, r_diag, qc_diag) -> tuple:
    """Full-order SPR controller of eq. (7) (Secs. 5.3, 6.3).

    ``Kc = R^-1 B2^T X`` (LQR, ``A^T X + X A - X B2 R^-1 B2^T X + Q = 0``), ``Ac = A - B2 Kc``,
    ``Pc Ac + Ac^T Pc = -Qc`` (eq. 1a), ``Bc = Pc^-1 Kc^T`` (eq. 1b), ``Cc = Kc``. The LQR is
    :func:`replicate.core.h2.lqr` with the ordered-Schur Riccati solver (Laub 1979, one
    Newton-Kleinman refinement), which these plants need: their undamped modes make SciPy's
    generalized-eigenvalue solver perturb the pencil (and warn). DesignError when there is no
    stabilizing solution.
    """
    from replicate.core.lti import lyap

    q_diag, r_diag, qc_diag = (np.asarray(v, dtype=float) for v in (q_diag, r_diag, qc_diag))
    for name, v in (("diag(Q)", q_diag), ("diag(R)", r_diag), ("diag(Qc)", qc_diag)):
        if not np.all(np.isfinite(v)) or np.any(v <= 0):
            raise DesignError(f"{name} must be positive, got min {v.min():g}")
    try:
        Kc, _ = h2.lqr(A, B2, np.diag(q_diag), np.diag(r_diag), method="schur")
    except h2.RiccatiError as exc:
        raise DesignError(str(exc)) from None
    Ac = A - B2 @ Kc
    Pc = lyap(Ac.T, -np.diag(qc_diag))
    Pc = 0.5 * (Pc + Pc.T)
    Bc = np.linalg.solve(Pc, Kc.T)
    return Ac, Bc, Kc


# ---------------------------------------------------------------- optimization parameterizations
# Each returns build(x) -> (GeneralizedPlant, Ac, Bc, Cc) on an unconstrained x that covers
# exactly the paper's open feasible set (so SLSQP needs no constraints beyond Sec. 5.2's
# frequency-domain SPR constraints).

def kp_from_x(x3) -> np.ndarray:
    """Kp = L L^T from log-Cholesky coordinates (Kp = Kp^T > 0, Sec. 4)."""
    return chol2(*x3)


def z_from_x(x2) -> np.ndarray:
    """Z = L L^T with det Z = 1 (the normalization of Sec. 6.2's scale redundancy g Z = (c g)(Z / c):
    the gain lives in h)."""
    return chol2(x2[0], x2[1], -x2[0])


def hurwitz_cubic(x3) -> tuple:
    """Every Hurwitz ``s^3 + a s^2 + b s + c`` as ``(s + p)(s^2 + beta s + gamma)``, p, beta, gamma > 0."""
    p, beta, gamma = np.exp(x3)
    return p + beta, p * beta + gamma, p * gamma


#: strictness margin of the decoupled design: k2 >= -2 (1 - DELTA_K2) sqrt(k1 k3), so that
#: min over w of k1 w^4 + k2 w^2 + k3 >= 2 DELTA_K2 sqrt(k1 k3) w*^2 > 0 (the optimum otherwise
#: sits on the SPR boundary k2 = -2 sqrt(k1 k3), where Re g touches zero and no strict KYP
#: certificate exists)
DELTA_K2 = 1e-3


def spr_ks(x3) -> tuple:
    """Every (k1 > 0, k2 > -2 (1 - DELTA_K2) sqrt(k1 k3), k3 > 0): k1 = e^x0, k3 = e^x2,
    k2 = 2 sqrt(k1 k3)(e^x1 - 1 + DELTA_K2)."""
    k1, k3 = np.exp(x3[0]), np.exp(x3[2])
    return k1, 2.0 * np.sqrt(k1 * k3) * (np.exp(x3[1]) - 1.0 + DELTA_K2), k3


def decoupled_params(x) -> tuple:
    """``((a, b, c, k1, k2, k3) for channel 1, same for channel 2, Kp)`` from x (15 entries)."""
    p1 = hurwitz_cubic(x[0:3]) + spr_ks(x[3:6])
    p2 = hurwitz_cubic(x[6:9]) + spr_ks(x[9:12])
    return p1, p2, kp_from_x(x[12:15])


def decoupled_build(lin, W):
    def build(x):
        p1, p2, Kp = decoupled_params(x)
        return (generalized_plant(lin, W, Kp),) + decoupled_ss(p1, p2)
    return build


def decoupled_x_from(p1, p2, Kp) -> np.ndarray:
    """Inverse map (a, b, c, k1, k2, k3) -> x for a starting design (needs a real root of the cubic)."""
    out = []
    for a, b, c, k1, k2, k3 in (p1, p2):
        r = np.roots([1.0, a, b, c])
        p = float(np.real(r[np.argmin(np.abs(r.imag))]))
        p = -p
        beta, gamma = a - p, c / p
        out += [np.log(p), np.log(beta), np.log(gamma), np.log(k1),
                np.log(1.0 - DELTA_K2 + k2 / (2.0 * np.sqrt(k1 * k3))), np.log(k3)]
    return np.array(out + list(chol2_inverse(Kp)))


def ks_from_numerator(a, b, c, n2, n1, n0) -> tuple:
    """(k1, k2, k3) of a given numerator: k1 = a n2 - n1, k2 = b n1 - a n0 - c n2, k3 = c n0."""
    return a * n2 - n1, b * n1 - a * n0 - c * n2, c * n0


def ritz_params(x, n) -> tuple:
    """``(a, h, Z, Kp)`` from x = [log a, h/H_SCALE (n), Z (2, det Z = 1), Kp (3)]."""
    return float(np.exp(x[0])), np.asarray(x[1:1 + n]) * H_SCALE, z_from_x(x[1 + n:3 + n]), kp_from_x(x[3 + n:6 + n])


#: scale of the Ritz coefficients in the optimizer's coordinates
H_SCALE = 100.0


def ritz_build(lin, W, n):
    def build(x):
        a, h, Z, Kp = ritz_params(x, n)
        return (generalized_plant(lin, W, Kp),) + ritz_mimo(a, h, Z)
    return build


def ritz_fixed_build(lin, W, a, h):
    """J2 at printed (a, h) (Table 4) over the unprinted Z (3, full: no redundancy once h is fixed) and Kp (3)."""
    def build(x):
        return (generalized_plant(lin, W, kp_from_x(x[3:6])),) + ritz_mimo(a, h, chol2(*x[:3]))
    return build


#: strictness margin of the SPR constraint, Re g(j w) >= EPS_SPR a / (w^2 + a^2) [same unit as h]:
#: keeps condition 3 of Definition 1 (w^2 Re g -> >= EPS_SPR a > 0) and a strict inequality
EPS_SPR = 1e-3


def spr_margin(a, omega, eps=EPS_SPR):
    a = max(float(a), 1e-300)
    w = np.minimum(np.asarray(omega, dtype=float) / a, 1e150)
    return (eps / a) / (w**2 + 1.0)


def ritz_spr_constraint(n, omega, eps=EPS_SPR):
    """SciPy 'ineq' dict: Re g(j omega_i) - eps a/(omega_i^2 + a^2) >= 0 on the grid (Sec. 5.2),
    with its Jacobian."""
    omega = np.asarray(omega, dtype=float)
    if omega.size == 0:
        raise DesignError("the SPR frequency grid is empty")

    def g_minus_margin(a, h):
        return ritz_re_basis(a, n, omega) @ h - spr_margin(a, omega, eps)

    def fun(x):
        return g_minus_margin(np.exp(x[0]), np.asarray(x[1:1 + n]) * H_SCALE)

    def jac(x):
        a = np.exp(x[0])
        h = np.asarray(x[1:1 + n]) * H_SCALE
        J = np.zeros((omega.size, x.size))
        J[:, 1:1 + n] = ritz_re_basis(a, n, omega) * H_SCALE
        da = 1e-7 * a
        J[:, 0] = (g_minus_margin(a + da, h) - g_minus_margin(a, h)) / da * a
        return J

    return {"type": "ineq", "fun": fun, "jac": jac}


def full_order_params(x, nx) -> tuple:
    """``(diag Q (nx), diag R (2), diag Qc (nx), Kp)`` from x = log-diagonals and Kp's log-Cholesky."""
    return (np.exp(x[:nx]), np.exp(x[nx:nx + 2]), np.exp(x[nx + 2:2 * nx + 2]), kp_from_x(x[2 * nx + 2:2 * nx + 5]))


def full_order_build(lin, W):
    nx = lin["A"].shape[0]

    def build(x):
        q, r, qc, Kp = full_order_params(x, nx)
        P = generalized_plant(lin, W, Kp)
        return (P,) + full_order_ss(P.A, P.B2, q, r, qc)
    return build
