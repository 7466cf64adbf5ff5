"""Pure dynamics of the single-link flexible manipulator (Forbes & Damaren 2011, Sec. 3.2)
and the generalized plant of eq. (4).

Assumed modes: ``w(x, t) = sum_i phi_i(x) q_i(t)`` with clamped-beam eigenfunctions
(with or without the tip mass in the eigenproblem); coordinates ``q = [theta_1, q_e]``;
``M q'' + K q = b (tau_1 + w_1)`` with ``b = [1, 0, ...]``. Tip position
``rho_mu = J_theta theta_1 + mu J_e q_e`` with ``J_theta = L`` and ``J_e = [phi_i(L)]``;
modified input ``u = tau_1 / J_theta``. State ``x = [q, q']``.

Arrays in, arrays out; no I/O.
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np

from replicate.core.h2 import GeneralizedPlant
from replicate.forbes2011.params import Discretization, Link, Weights

__all__ = ["mode_betas", "mode_shapes", "mass_stiffness", "natural_frequencies", "clamped_frequencies",
           "output_rows", "plant_state_space", "generalized_plant", "initial_state", "Model"]


def _freq_equation(bL: np.ndarray, alpha: float) -> np.ndarray:
    """Clamped-(tip mass) frequency equation divided by cosh(bL) (no overflow)."""
    c, s = np.cos(bL), np.sin(bL)
    sech = 1.0 / np.cosh(bL)
    th = np.tanh(bL)
    return sech + c + alpha * bL * (c * th - s)


@lru_cache(maxsize=64)
def mode_betas(alpha: float, n: int) -> np.ndarray:
    """First n roots beta_i L of ``1 + cos(bL) cosh(bL) + alpha bL (cos(bL) sinh(bL) -
    sin(bL) cosh(bL)) = 0`` (clamped beam with a tip mass ratio alpha = m_tip/(rho L))."""
    from scipy.optimize import brentq

    out, lo = [], 1e-6
    x = np.linspace(lo, np.pi * (n + 2), 400 * (n + 2))
    v = _freq_equation(x, alpha)
    for i in np.nonzero(np.sign(v[:-1]) * np.sign(v[1:]) < 0)[0]:
        out.append(brentq(_freq_equation, x[i], x[i + 1], args=(alpha,), xtol=1e-14))
        if len(out) == n:
            break
    if len(out) < n:
        raise ValueError(f"found only {len(out)} of {n} clamped-beam frequencies")
    return np.array(out)


def _phi(bL: float, xi: np.ndarray, d: int = 0) -> np.ndarray:
    """Clamped-free-type eigenfunction (zero moment at the tip) and its derivatives in xi = x/L."""
    s = (np.cosh(bL) + np.cos(bL)) / (np.sinh(bL) + np.sin(bL))
    z = bL * xi
    # written with exp to stay accurate for large bL: cosh z - sinh z s = e^-z (1+s)/2 + e^z (1-s)/2
    ep, em = np.exp(z - bL), np.exp(-z)
    ebL = np.exp(bL)
    # (1 - s) e^z = (1 - s) e^bL e^(z - bL); (1 - s) is O(e^-2bL)
    one_minus_s = (np.sin(bL) - np.cos(bL) - np.exp(-bL)) / (np.sinh(bL) + np.sin(bL))  # 1 - s without cancellation
    if d == 0:
        return 0.5 * em * (1 + s) + 0.5 * one_minus_s * ebL * ep - np.cos(z) + s * np.sin(z)
    if d == 2:
        return bL ** 2 * (0.5 * em * (1 + s) + 0.5 * one_minus_s * ebL * ep + np.cos(z) - s * np.sin(z))
    raise ValueError("derivative order must be 0 or 2")


@lru_cache(maxsize=256)
def mode_shapes(link: Link, disc: Discretization):
    """Quadrature nodes x [m], weights, and basis phi_i(x), phi_i''(x) [1/m^2] per node,
    normalized by ``disc.normalization`` ('tip_unit': phi_i(L) = 1; 'mass': unit modal
    mass of the clamped problem)."""
    alpha = link.m_tip / (link.rho * link.L) if disc.basis == "clamped_tip_mass" else 0.0
    bL = mode_betas(float(alpha), disc.n_elastic)
    xg, wg = np.polynomial.legendre.leggauss(disc.quadrature_points)
    xi = (xg + 1) / 2
    x, wq = xi * link.L, wg * link.L / 2
    P = np.array([_phi(b, xi) for b in bL])
    P2 = np.array([_phi(b, xi, 2) for b in bL]) / link.L ** 2
    PL = np.array([_phi(b, np.array([1.0]))[0] for b in bL])
    if disc.normalization == "tip_unit":
        s = 1.0 / PL
    else:
        mii = link.rho * (P ** 2) @ wq + link.m_tip * PL ** 2
        s = 1.0 / np.sqrt(mii)
    return x, wq, P * s[:, None], P2 * s[:, None], PL * s, bL


@lru_cache(maxsize=1024)
def mass_stiffness(link: Link, disc: Discretization, basis_link: Link | None = None):
    """M, K of ``M q'' + K q = b (tau_1 + w_1)`` (Sec. 3.2) and J_e = [phi_i(L)].

    ``basis_link``: the link whose clamped modes form the basis (default ``link``); a
    perturbed plant keeps the nominal basis and changes only the physical values.

    T = 1/2 J_hub theta'^2 + 1/2 int rho (x theta' + w')^2 dx + 1/2 m_tip (L theta' + w'(L))^2,
    V = 1/2 int EI w''^2 dx (the hub mass is on the axis and does not enter).
    """
    x, wq, P, P2, PL, _ = mode_shapes(basis_link or link, disc)
    n = disc.n_elastic + 1
    M = np.zeros((n, n))
    K = np.zeros((n, n))
    M[0, 0] = link.J_hub + link.rho * link.L ** 3 / 3 + link.m_tip * link.L ** 2
    M[0, 1:] = M[1:, 0] = link.rho * (P * x) @ wq + link.m_tip * link.L * PL
    M[1:, 1:] = link.rho * (P * wq) @ P.T + link.m_tip * np.outer(PL, PL)
    K[1:, 1:] = link.EI * (P2 * wq) @ P2.T
    for arr in (M, K, PL):
        arr.setflags(write=False)
    return M, K, PL


def clamped_frequencies(link: Link, disc: Discretization) -> np.ndarray:
    """Natural frequencies [rad/s] with the joint locked (theta_1 = 0)."""
    from scipy.linalg import eigh

    M, K, _ = mass_stiffness(link, disc)
    return np.sqrt(eigh(K[1:, 1:], M[1:, 1:], eigvals_only=True))


def natural_frequencies(link: Link, disc: Discretization) -> np.ndarray:
    """Unconstrained (free joint) flexible natural frequencies [rad/s], rigid mode dropped."""
    from scipy.linalg import eigh

    M, K, _ = mass_stiffness(link, disc)
    w2 = eigh(K, M, eigvals_only=True)
    return np.sqrt(np.clip(w2[1:], 0, None))


def output_rows(link: Link, J_e: np.ndarray, mu: float) -> np.ndarray:
    """Row ``[J_theta, mu J_e]`` mapping q to rho_mu (J_theta = L)."""
    return np.concatenate([[link.L], mu * np.asarray(J_e)])


def plant_state_space(link: Link, disc: Discretization, mu: float, Kp: float = 0.0, zeta: float = 0.0,
                      basis_link: Link | None = None):
    """Plant ``u -> rho_mu'`` with the position loop ``u = -Kp rho_mu + v`` closed (Sec. 4).

    Returns A (2N x 2N), B (u column), C (rho_mu' row), and the rows for the true tip
    (mu = 1) position and rate. ``zeta`` adds modal damping (PR premise only).
    """
    M, K, J_e = mass_stiffness(link, disc, basis_link)
    n = M.shape[0]
    Minv = np.linalg.inv(M)
    b = np.zeros(n)
    b[0] = 1.0
    cmu = output_rows(link, J_e, mu)
    c1 = output_rows(link, J_e, 1.0)
    D = np.zeros((n, n))
    if zeta > 0:
        from scipy.linalg import eigh

        w2, Q = eigh(K, M)
        w = np.sqrt(np.clip(w2, 0, None))
        D = M @ Q @ np.diag(2 * zeta * w) @ Q.T @ M
    # tau = J_theta u = L u;  u = -Kp rho_mu + v
    A = np.block([[np.zeros((n, n)), np.eye(n)],
                  [-Minv @ K - Kp * link.L * np.outer(Minv @ b, cmu), -Minv @ D]])
    B = np.concatenate([np.zeros(n), Minv @ b * link.L])[:, None]
    C = np.concatenate([np.zeros(n), cmu])[None, :]
    tip_pos = np.concatenate([c1, np.zeros(n)])[None, :]
    tip_rate = np.concatenate([np.zeros(n), c1])[None, :]
    return A, B, C, tip_pos, tip_rate, Minv @ b


def generalized_plant(link: Link, disc: Discretization, mu: float, Kp: float, W: Weights,
                      penalty: str = "rate", basis_link: Link | None = None) -> GeneralizedPlant:
    """Generalized plant of eq. (4) with the Kp loop closed (the 'prewrapped' plant of Sec. 4).

    ``w = [w1, w2, w3, w4]``: torque disturbance (added to tau_1), rate-sensor noise
    (``y = rho_mu' + sigma_2 w2``), position-sensor noise in the Kp loop
    (``u_tot = -Kp (rho_mu + sigma_3 w3) + u``) and a force w4 at the tip (generalized
    force ``[L, J_e]^T sigma_4 w4``); the columns of w3, w4 are omitted when their sigma is 0;
    ``z = [c_p rho_{mu=1}, c_v rho_{mu=1}', r u_tot]``; ``y = rho_mu' + sigma_2 w2``.
    ``penalty = "total"``: ``u_tot = -Kp rho_mu + u`` (the whole modified torque is
    penalized, so C1 gets the row ``-r Kp [J_theta, mu J_e, 0]``); ``"rate"``: only the
    SPR controller's output u (then D12^T C1 = 0 exactly, assumption 3).
    """
    if not (np.isfinite(Kp) and Kp > 0):
        raise ValueError(f"Kp must be positive, got {Kp}")
    A, B2, C2, tip_pos, tip_rate, Mb = plant_state_space(link, disc, mu, Kp, basis_link=basis_link)
    N = A.shape[0]
    n = N // 2
    cols = [np.concatenate([np.zeros(n), W.sigma_1 * Mb]), np.zeros(N)]
    d21 = [0.0, W.sigma_2]
    if W.sigma_3 > 0:  # position noise in the Kp loop
        cols.append(-Kp * W.sigma_3 * B2[:, 0])
        d21.append(0.0)
    if W.sigma_4 > 0:  # force at the tip: generalized force [J_theta, J_e] f
        M, _, J_e = mass_stiffness(link, disc, basis_link)
        cols.append(np.concatenate([np.zeros(n), W.sigma_4 * np.linalg.solve(M, output_rows(link, J_e, 1.0))]))
        d21.append(0.0)
    B1 = np.column_stack(cols)
    D21 = np.array([d21])
    if penalty not in ("total", "rate"):
        raise ValueError(f"penalty must be 'total' or 'rate', got {penalty!r}")
    row3 = -W.r * Kp * np.concatenate([C2[0, n:], np.zeros(n)])[None, :] if penalty == "total" else np.zeros((1, N))
    C1 = np.vstack([W.c_p * tip_pos, W.c_v * tip_rate, row3])
    D12 = np.array([[0.0], [0.0], [W.r]])
    return GeneralizedPlant(A, B1, B2, C1, C2, D12, D21)


def dA_dKp(link: Link, disc: Discretization, mu: float) -> np.ndarray:
    """Derivative of the prewrapped A with respect to Kp (constant)."""
    A0 = plant_state_space(link, disc, mu, 0.0)[0]
    A1 = plant_state_space(link, disc, mu, 1.0)[0]
    return A1 - A0


def initial_state(link: Link, disc: Discretization, rho0: float, rhodot0: float) -> np.ndarray:
    """State for the Sec. 5 initial condition ``[rho_{mu=1}(0), rho_dot_{mu=1}(0)] = [pi/4, 1]``:
    the link starts undeformed (q_e = q_e' = 0), so theta_1(0) = rho0/L and theta_1'(0) = rhodot0/L."""
    n = disc.n_elastic + 1
    x = np.zeros(2 * n)
    x[0] = rho0 / link.L
    x[n] = rhodot0 / link.L
    return x


class Model:
    """Convenience bundle: link, discretization, mu, weights -> generalized plant for a Kp."""

    def __init__(self, link: Link, disc: Discretization, mu: float, weights: Weights, penalty: str = "rate",
                 basis_link: Link | None = None):
        self.link, self.disc, self.mu, self.weights, self.penalty = link, disc, mu, weights, penalty
        self.basis_link = basis_link
        P0 = generalized_plant(link, disc, mu, 0.0 + 1.0, weights, penalty, basis_link)
        P1 = generalized_plant(link, disc, mu, 2.0, weights, penalty, basis_link)
        # every matrix of eq. (4) is affine in Kp: plant(Kp) = P0 + (Kp - 1) dP
        self._P0 = P0
        self._dA = P1.A - P0.A
        self._dC1 = P1.C1 - P0.C1
        self._dB1 = P1.B1 - P0.B1

    def plant(self, Kp: float) -> GeneralizedPlant:
        """Generalized plant of eq. (4) prewrapped with Kp [N/m]."""
        if not (np.isfinite(Kp) and Kp > 0):
            raise ValueError(f"Kp must be positive, got {Kp}")
        d = Kp - 1.0
        P0 = self._P0
        return GeneralizedPlant(P0.A + d * self._dA, P0.B1 + d * self._dB1, P0.B2, P0.C1 + d * self._dC1, P0.C2,
                                P0.D12, P0.D21)

    @property
    def dB1_dKp(self) -> np.ndarray:
        """Derivative of B1 with respect to Kp (position-noise column)."""
        return self._dB1

    @property
    def dC1_dKp(self) -> np.ndarray:
        """Derivative of C1 with respect to Kp (nonzero for penalty = 'total')."""
        return self._dC1

    @property
    def dA_dKp(self) -> np.ndarray:
        return self._dA

    @property
    def n_states(self) -> int:
        return 2 * (self.disc.n_elastic + 1)
