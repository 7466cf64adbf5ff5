"""Pure dynamics of the Quanser single-link flexible manipulator (Forbes 2012, Sec. II, V-A).

A hub (inertia ``J_h``) drives a clamped steel Euler-Bernoulli link of length ``L``
carrying a tip payload (mass ``m_p``, rotary inertia ``J_p``). The link is discretized by
Hermite cubic finite elements; the coordinates are ``q = [theta, q_e]`` of eq. (1) with
``b = [1 0]^T``. The tip position is ``rho = J_theta theta + J_e q_e`` with
``J_theta = L`` and ``J_e`` picking the tip deflection, the mu-tip position
``rho_mu = (1 - mu) J_theta theta + mu rho`` is eq. (4), the modified joint torque
``u = tau / J_theta`` and the modal transfer function ``g(s)`` is eq. (5).

With the proportional loop ``u = v - K_p rho_mu`` (Sec. II-B):
``g_p(s) = rho_mu / v``, ``g1*(s) = s g_p(s)`` (ideal rate) and
``g1(s) = f(s) g_p(s)`` with the derivative filter ``f(s)`` of eq. (6).

All functions take arrays/dataclasses and return arrays: no I/O.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from replicate.core import lti
from replicate.core.lti import System

__all__ = ["Beam", "fe_matrices", "modes", "modal_residues", "mu_passive_limits", "mass_ratio_masses",
           "plant", "filter_ss", "series", "freqresp", "natural_frequencies", "binding_limit", "pr_premise"]


@dataclass(frozen=True)
class Beam:
    """Physical parameters of the link (SI).

    Parameters
    ----------
    L : Link length [m]; EI : Bending stiffness [N m^2]; rhoA : Mass per length [kg/m];
    J_h : Hub inertia [kg m^2]; m_p : Payload mass [kg]; J_p : Payload rotary inertia
    about its centre [kg m^2]; n_elements : Finite elements along the link [-].
    """

    L: float
    EI: float
    rhoA: float
    J_h: float
    m_p: float
    J_p: float = 0.0
    n_elements: int = 12


def fe_matrices(beam: Beam):
    """Mass and stiffness matrices of eq. (1) and the Jacobians of eq. (2).

    Returns
    -------
    M, K : ndarray, shape (N, N)
        Mass [kg m^2 / mixed] and stiffness matrices in ``q = [theta, w_1, w'_1, ..., w_n, w'_n]``
        (``w_i`` [m], ``w'_i`` [rad] at the element nodes; the root is clamped to the hub).
    J_theta : float
        Rigid Jacobian ``L`` [m].
    J_e : ndarray, shape (N - 1,)
        Elastic Jacobian (tip deflection) [-].
    """
    ne = int(beam.n_elements)
    le = beam.L / ne
    nd = 2 * ne  # elastic dofs (root clamped)
    N = 1 + nd
    M = np.zeros((N, N))
    K = np.zeros((N, N))
    me = beam.rhoA * le / 420.0 * np.array([
        [156, 22 * le, 54, -13 * le],
        [22 * le, 4 * le**2, 13 * le, -3 * le**2],
        [54, 13 * le, 156, -22 * le],
        [-13 * le, -3 * le**2, -22 * le, 4 * le**2]])
    ke = beam.EI / le**3 * np.array([
        [12, 6 * le, -12, 6 * le],
        [6 * le, 4 * le**2, -6 * le, 2 * le**2],
        [-12, -6 * le, 12, -6 * le],
        [6 * le, 2 * le**2, -6 * le, 4 * le**2]])
    # integral of x N(x) over an element (4-point Gauss, exact for the quartic integrand)
    gx, gw = np.polynomial.legendre.leggauss(4)
    xi = 0.5 * (gx + 1.0)
    H = np.array([1 - 3 * xi**2 + 2 * xi**3, le * (xi - 2 * xi**2 + xi**3),
                  3 * xi**2 - 2 * xi**3, le * (-xi**2 + xi**3)])  # (4, ng)
    for e in range(ne):
        x1 = e * le
        idx = np.arange(2 * e - 2, 2 * e + 2) + 1  # global indices (theta is 0)
        xN = (H * (x1 + xi * le)) @ (0.5 * gw) * le
        for a in range(4):
            if idx[a] < 1:
                continue
            M[0, idx[a]] += beam.rhoA * xN[a]
            M[idx[a], 0] += beam.rhoA * xN[a]
            for b in range(4):
                if idx[b] < 1:
                    continue
                M[idx[a], idx[b]] += me[a, b]
                K[idx[a], idx[b]] += ke[a, b]
    M[0, 0] += beam.J_h + beam.rhoA * beam.L**3 / 3.0
    tip_w, tip_r = N - 2, N - 1
    # payload: point mass at x = L, rotary inertia about its centre
    v = np.zeros(N)
    v[0], v[tip_w] = beam.L, 1.0
    M += beam.m_p * np.outer(v, v)
    r = np.zeros(N)
    r[0], r[tip_r] = 1.0, 1.0
    M += beam.J_p * np.outer(r, r)
    J_e = np.zeros(N - 1)
    J_e[tip_w - 1] = 1.0
    return M, K, float(beam.L), J_e


def modes(beam: Beam):
    """Undamped modes of the unforced eq. (1): ``K q = omega^2 M q``, mass-normalized.

    Returns
    -------
    omega : ndarray
        Natural frequencies [rad/s], ascending; ``omega[0] = 0`` is the rigid mode.
    Q : ndarray, shape (N, N)
        Mass-normalized eigenvectors ``q_alpha = [theta_alpha, q_e_alpha]`` (columns),
        sign fixed so that ``theta_alpha >= 0``.
    """
    w, Q = _modes_cached(beam)
    return w.copy(), Q.copy()


@lru_cache(maxsize=16)
def _modes_cached(beam: Beam):
    from scipy.linalg import eigh

    M, K, _, _ = fe_matrices(beam)
    w2, Q = eigh(K, M)
    w2[0] = 0.0 if abs(w2[0]) < 1e-6 * abs(w2[1]) else w2[0]
    Q = Q * np.where(Q[0] < 0, -1.0, 1.0)
    return np.sqrt(np.clip(w2, 0.0, None)), Q


def natural_frequencies(beam: Beam, n: int = 2) -> np.ndarray:
    """The first ``n`` flexible natural frequencies [rad/s] (hub free, no control)."""
    return modes(beam)[0][1:1 + n]


def modal_residues(beam: Beam, mu: float) -> np.ndarray:
    """``c_alpha b_alpha`` of eq. (5) [1/(kg)]: rigid term first, then each flexible mode.

    ``c_alpha = J_theta theta_alpha + mu J_e q_e_alpha``, ``b_alpha = theta_alpha J_theta``.
    A mode's term ``s c b / (s^2 + ...)`` is positive real iff its residue is >= 0.
    """
    _, Q, = modes(beam)
    _, _, Jt, Je = fe_matrices(beam)
    th, qe = Q[0], Je @ Q[1:]
    return (Jt * th + mu * qe) * (th * Jt)


def mu_passive_limits(beam: Beam, n: int = 2) -> list:
    """For each of the first ``n`` flexible modes, the largest mu keeping ``c_alpha b_alpha >= 0``.

    ``c b = J_theta^2 theta^2 + mu J_theta theta J_e q_e`` is affine in mu; the limit is
    ``-J_theta theta / (J_e q_e)`` when ``theta J_e q_e < 0`` and +inf (None) otherwise.
    """
    _, Q = modes(beam)
    _, _, Jt, Je = fe_matrices(beam)
    out = []
    for a in range(1, 1 + n):
        th, qe = Q[0, a], Je @ Q[1:, a]
        out.append(float(-Jt * th / qe) if th * qe < 0 else None)
    return out


def mass_ratio_masses(beam: Beam, link: str = "collocated") -> tuple:
    """``(M_nc, M_t)`` [kg] of the mass-ratio bound of [14] (Damaren 2000, eqs. (17), (21)) for this link.

    Read off the mass matrix of eq. (1) (:func:`fe_matrices`), referred to the tip through the
    rigid Jacobian ``C_r = J_theta``:

    * ``M_t = M_thetatheta / J_theta^2``: the rigid (theta-theta) block, ``M_rr = C_r^T M_t C_r``;
    * ``M_nc``: the theta-theta entry of the payload's point-mass block
      ``m_p [J_theta, J_e]^T [J_theta, J_e]``, over ``J_theta^2`` (the mass that moves with the
      noncollocated output ``rho``: ``M_nc = m_p``), so ``M_co = M_t - M_nc`` holds the hub,
      the link's rigid inertia ``rhoA L^3 / 3`` and the payload's rotary inertia ``J_p`` (which
      turns with the tip slope, not with ``rho``).

    ``link="noncollocated"`` counts the link's rigid inertia in ``M_nc`` too (the most
    favourable split for a large bound, an upper estimate; the link's mass is distributed
    between the two outputs).
    """
    from dataclasses import replace as _replace

    M, _, Jt, _ = fe_matrices(beam)
    M0, _, _, _ = fe_matrices(_replace(beam, m_p=0.0))
    M_nc = (M[0, 0] - M0[0, 0]) / Jt**2
    if link == "noncollocated":
        Ml, _, _, _ = fe_matrices(_replace(beam, J_h=0.0, J_p=0.0))
        M_nc = Ml[0, 0] / Jt**2
    elif link != "collocated":
        raise ValueError(f"mass_ratio_masses: link must be 'collocated' or 'noncollocated', got {link!r}")
    return float(M_nc), float(M[0, 0] / Jt**2)


def plant(beam: Beam, mu: float, Kp: float, zeta, n_modes: int = 2, hub_damping: float = 0.0,
          input_lever: float | None = None):
    """Modal state-space model of the manipulator with the proportional loop closed.

    Parameters
    ----------
    beam : Beam
    mu : mu-tip parameter [-], eq. (2).
    Kp : Proportional gain on rho_mu [N/m], ``u = v - Kp rho_mu`` (Sec. II-B, V-A).
    zeta : float or sequence
        Modal damping ratio(s) of the flexible modes [-].
    n_modes : Flexible modes kept (N_e of eq. (5)) [-].
    hub_damping : Viscous damping at the hub [N m s/rad] (``D = b_h e_theta e_theta^T`` in eq. (1)).
    input_lever : ``tau = input_lever * u`` [m]. None: ``J_theta`` (the modified joint torque
        ``u = tau / J_theta`` of eq. (5)); 1.0 makes ``u`` numerically the joint torque (the
        convention the paper's printed gamma1, omega_c and crossovers agree with, errata E5).

    Returns
    -------
    dict with Systems (:class:`replicate.core.lti.System`) ``gp`` (v -> rho_mu [m/N]), ``g1star`` (v -> rho_mu' [m/(N s)]) and
    ``out`` : output matrices on the same state for ``theta``, ``rho`` (tip), ``rho_mu`` and their rates.
    State ``x = [eta, eta']`` of the rigid + ``n_modes`` flexible modal coordinates.
    """
    omega, Q = modes(beam)
    _, _, Jt, Je = fe_matrices(beam)
    m = 1 + int(n_modes)
    Phi = Q[:, :m]
    Om = omega[:m]
    z = np.zeros(m)
    z[1:] = np.broadcast_to(np.asarray(zeta, dtype=float), (m - 1,))
    lever = Jt if input_lever is None else float(input_lever)
    Bm = Phi[0] * lever  # Phi^T b tau / u
    c_theta = Phi[0]
    c_rho = Jt * Phi[0] + Je @ Phi[1:]
    c_mu = (1 - mu) * Jt * Phi[0] + mu * c_rho
    damp = np.diag(2 * z * Om) + hub_damping * np.outer(Phi[0], Phi[0])
    A = np.block([[np.zeros((m, m)), np.eye(m)],
                  [-np.diag(Om**2) - Kp * np.outer(Bm, c_mu), -damp]])
    B = np.concatenate([np.zeros(m), Bm])[:, None]
    Z = np.zeros(m)
    out = {"theta": np.concatenate([c_theta, Z]), "theta_dot": np.concatenate([Z, c_theta]),
           "rho": np.concatenate([c_rho, Z]), "rho_dot": np.concatenate([Z, c_rho]),
           "rho_mu": np.concatenate([c_mu, Z]), "rho_mu_dot": np.concatenate([Z, c_mu])}
    gp = System(A, B, out["rho_mu"][None, :])
    g1star = System(A, B, out["rho_mu_dot"][None, :])
    return {"gp": gp, "g1star": g1star, "out": out}


def filter_ss(omega_f: float, zeta_f: float) -> System:
    """Derivative filter ``f(s) = s omega_f^2 / (s^2 + 2 zeta_f omega_f s + omega_f^2)``, eq. (6)."""
    A = np.array([[0.0, 1.0], [-omega_f**2, -2 * zeta_f * omega_f]])
    return System(A, np.array([[0.0], [1.0]]), np.array([[0.0, omega_f**2]]))


def series(first: System, second: System) -> System:
    """``second(s) first(s)``: the output of ``first`` drives ``second`` (states [first, second])."""
    n1, n2 = first.n_states, second.n_states
    A = np.block([[first.A, np.zeros((n1, n2))], [second.B @ first.C, second.A]])
    B = np.vstack([first.B, second.B @ first.D])
    C = np.hstack([second.D @ first.C, second.C])
    D = second.D @ first.D
    return System(A, B, C, D)


def freqresp(sys: System, omega) -> np.ndarray:
    """SISO frequency response ``C (j omega I - A)^-1 B + D`` [complex] on ``omega`` [rad/s]
    (:func:`replicate.core.lti.freqresp`, modal sum when the eigenvectors are well
    conditioned, else a solve per frequency)."""
    return lti.freqresp(sys.A, sys.B, sys.C, sys.D, omega)[:, 0, 0]


def pr_premise(sys, omega) -> dict:
    """Minimum of Re g(jw) on ``omega`` and where; g is PR on the grid iff it is >= 0 (and stable)."""
    g = freqresp(sys, omega)
    k = int(np.argmin(g.real))
    return {"min_re": float(g.real[k]), "omega_min_re": float(omega[k]),
            "stable": bool(np.max(lti.poles(sys).real) < 0)}


def binding_limit(limits) -> tuple:
    """(smallest finite passive mu, its 1-based flexible mode) of :func:`mu_passive_limits`;
    (None, None) when every mode is passive for every mu. The binding limit is the smallest:
    above it at least one modal residue of eq. (5) is negative and g(s) is not positive real."""
    finite = [(m, i + 1) for i, m in enumerate(limits) if m is not None]
    return min(finite) if finite else (None, None)
