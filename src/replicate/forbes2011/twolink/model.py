"""Nonlinear planar two-link flexible manipulator (Forbes & Damaren 2011, Sec. 3.1, Table 3).

Equations of motion (Sec. 3.1 of Forbes 2011)::

    M(theta, q_e) q'' + K q = B_hat (tau + w_1) + f_non(theta, q_e, theta', q_e')

with ``q = [theta_1, theta_2, q_e1 (n_1), q_e2 (n_2)]``, ``B_hat = [I 0]^T``.

Discretization (the paper only cites refs. 18, 19): each link is an Euler-Bernoulli beam
clamped at its hub, deflection ``w_i(x) = phi_i(x) . q_ei`` with clamped-free eigenfunctions
normalized to ``int_0^L phi^2 dx = L``. Link 2's base frame is rotated by
``alpha_2 = theta_1 + theta_2 + phi_1'(L_1) . q_e1`` (clamped to the motor-2 rotor on the
deflected tip of link 1). Kinetic energy is evaluated with Gauss-Legendre points along each
link plus the payload point masses and rotary inertias, so ``M = sum m_k J_k^T J_k +
sum J_k g_k^T g_k`` and ``f_non = -sum m_k J_k^T (dJ_k/dt q')`` (the velocity-product
accelerations of every material point; the rotation angles are linear in ``q``).

Everything here is pure numpy: arrays in, arrays out. This is the reference; the
integrator evaluates the same M and f_non through
:class:`replicate.forbes2011.twolink.fast_dynamics.FastDynamics`.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["Arm", "cantilever_betas", "basis", "build_arm", "mass_matrix", "f_non", "stiffness",
           "dynamics", "kinetic_energy", "potential_energy", "tip", "forward_rigid", "jacobians",
           "payload_jacobian", "linearize"]

_S = np.array([[0.0, -1.0], [1.0, 0.0]])


def cantilever_betas(n: int) -> np.ndarray:
    """First ``n`` roots beta_j L of ``cos(x) cosh(x) = -1`` (clamped-free beam) [-]."""
    from scipy.optimize import brentq

    out = []
    for j in range(n):
        guess = (2 * j + 1) * np.pi / 2
        out.append(brentq(lambda x: np.cos(x) * np.cosh(x) + 1.0, guess - 1.0, guess + 1.0, xtol=1e-14))
    return np.array(out)


def basis(x, L: float, n: int):
    """Clamped-free eigenfunctions and their derivatives at ``x`` [m].

    Returns ``(phi, dphi, ddphi)``, each of shape (len(x), n), normalized so that
    ``int_0^L phi_j^2 dx = L`` (unit mean square; ``|phi_j(L)| = 2``).
    """
    x = np.atleast_1d(np.asarray(x, dtype=float))
    bl = cantilever_betas(n)
    b = bl / L
    sig = (np.cosh(bl) + np.cos(bl)) / (np.sinh(bl) + np.sin(bl))
    bx = np.outer(x, b)
    phi = np.cosh(bx) - np.cos(bx) - sig * (np.sinh(bx) - np.sin(bx))
    dphi = b * (np.sinh(bx) + np.sin(bx) - sig * (np.cosh(bx) - np.cos(bx)))
    ddphi = b**2 * (np.cosh(bx) + np.cos(bx) - sig * (np.sinh(bx) + np.sin(bx)))
    return phi, dphi, ddphi


@dataclass(frozen=True)
class Arm:
    """Discretized two-link arm: geometry, quadrature points and modal matrices.

    Attributes (SI): ``L1, L2`` [m]; ``n1, n2`` elastic coordinates; ``x1, x2`` quadrature
    abscissae [m] and ``m1k, m2k`` their masses [kg]; ``P1, P2`` basis at the points;
    ``phiL1, dphiL1, phiL2, dphiL2`` basis and slope at the tips; ``m_tip1, J_tip1, m_tip2,
    J_tip2, J_hub1, J_hub2`` payloads/hubs [kg, kg m^2]; ``K`` stiffness matrix [N m or N/m];
    ``slope_coupling`` whether link 2's base rotates with link 1's tip slope.
    """

    L1: float
    L2: float
    n1: int
    n2: int
    x1: np.ndarray
    m1k: np.ndarray
    P1: np.ndarray
    x2: np.ndarray
    m2k: np.ndarray
    P2: np.ndarray
    phiL1: np.ndarray
    dphiL1: np.ndarray
    phiL2: np.ndarray
    dphiL2: np.ndarray
    m_tip1: float
    J_tip1: float
    m_tip2: float
    J_tip2: float
    J_hub1: float
    J_hub2: float
    K: np.ndarray
    slope_coupling: bool = True

    @property
    def nq(self) -> int:
        return 2 + self.n1 + self.n2


def build_arm(L, m_link, EI, m_tip1, J_tip1, m_tip2, J_tip2, J_hub1=0.0, J_hub2=0.0, n_modes=(2, 2),
              n_quad=16, slope_coupling=True, payload_scale=1.0) -> Arm:
    """Build the discretized arm from Table 3 quantities.

    Parameters
    ----------
    L, m_link, EI : float or pair
        Link length [m], mass [kg], flexural rigidity [N m^2] (one value for both links or a pair).
    m_tip1, J_tip1, m_tip2, J_tip2 : float
        Payload masses [kg] and inertias [kg m^2] at the tips of links 1 and 2 (Table 3).
    J_hub1, J_hub2 : float
        Hub inertias [kg m^2] (not in Table 3; see data/forbes2011/twolink.yaml).
    n_modes : (int, int)
        Elastic coordinates per link.
    n_quad : int
        Gauss-Legendre points per link.
    payload_scale : float
        Multiplier on the link-2 payload mass and inertia (robustness runs).
    """
    L1, L2 = np.broadcast_to(np.asarray(L, dtype=float), (2,))
    ml1, ml2 = np.broadcast_to(np.asarray(m_link, dtype=float), (2,))
    EI1, EI2 = np.broadcast_to(np.asarray(EI, dtype=float), (2,))
    n1, n2 = (int(v) for v in n_modes)
    xg, wg = np.polynomial.legendre.leggauss(int(n_quad))
    out = {}
    for i, (Li, mli, EIi, ni) in enumerate(((L1, ml1, EI1, n1), (L2, ml2, EI2, n2)), start=1):
        x = 0.5 * Li * (xg + 1.0)
        mk = 0.5 * Li * wg * (mli / Li)
        P, _, ddP = basis(x, Li, ni) if ni else (np.zeros((x.size, 0)),) * 3
        phiL, dphiL, _ = basis([Li], Li, ni) if ni else (np.zeros((1, 0)),) * 3
        # stiffness EI int phi'' phi'' dx (by quadrature; analytic value EI beta^4 L on the diagonal)
        Ke = EIi * (ddP.T * (0.5 * Li * wg)) @ ddP if ni else np.zeros((0, 0))
        out[i] = dict(x=x, mk=mk, P=P, phiL=phiL[0], dphiL=dphiL[0], Ke=Ke)
    nq = 2 + n1 + n2
    K = np.zeros((nq, nq))
    K[2:2 + n1, 2:2 + n1] = out[1]["Ke"]
    K[2 + n1:, 2 + n1:] = out[2]["Ke"]
    K = 0.5 * (K + K.T)
    return Arm(L1=L1, L2=L2, n1=n1, n2=n2, x1=out[1]["x"], m1k=out[1]["mk"], P1=out[1]["P"],
               x2=out[2]["x"], m2k=out[2]["mk"], P2=out[2]["P"], phiL1=out[1]["phiL"], dphiL1=out[1]["dphiL"],
               phiL2=out[2]["phiL"], dphiL2=out[2]["dphiL"], m_tip1=float(m_tip1), J_tip1=float(J_tip1),
               m_tip2=float(m_tip2) * payload_scale, J_tip2=float(J_tip2) * payload_scale,
               J_hub1=float(J_hub1), J_hub2=float(J_hub2), K=K, slope_coupling=bool(slope_coupling))


def _rot(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s], [s, c]])


def _points(arm: Arm, q, qd=None):
    """Positions, Jacobians and velocity-product accelerations of every mass point.

    Returns ``(m, r, J, a, rot_J, rot_g, alpha)``: point masses (N,), positions (N, 2),
    Jacobians (N, 2, nq), accelerations ``dJ/dt q'`` (N, 2) (zeros when ``qd`` is None),
    rotary inertias (R,), their angle gradients (R, nq) and link 2's base angle.
    """
    n1, n2, nq = arm.n1, arm.n2, arm.nq
    th1, th2 = q[0], q[1]
    qe1, qe2 = q[2:2 + n1], q[2 + n1:]
    i1, i2 = slice(2, 2 + n1), slice(2 + n1, nq)
    # link 1 points (quadrature points + tip), in link-1 frame s = [x, w1(x)]
    x1 = np.concatenate([arm.x1, [arm.L1]])
    P1 = np.vstack([arm.P1, arm.phiL1[None, :]])
    w1 = P1 @ qe1
    s1 = np.stack([x1, w1], axis=1)  # (N1, 2)
    R1 = _rot(th1)
    RS1 = R1 @ _S
    r1 = s1 @ R1.T
    J1 = np.zeros((x1.size, 2, nq))
    J1[:, :, 0] = s1 @ RS1.T
    J1[:, :, i1] = R1[:, 1][None, :, None] * P1[:, None, :]
    # link-2 base angle alpha2 = th1 + th2 (+ phi1'(L) q1)
    g2 = np.zeros(nq)
    g2[0] = g2[1] = 1.0
    if arm.slope_coupling:
        g2[i1] = arm.dphiL1
    alpha = th1 + th2 + (arm.dphiL1 @ qe1 if arm.slope_coupling else 0.0)
    R2 = _rot(alpha)
    RS2 = R2 @ _S
    x2 = np.concatenate([arm.x2, [arm.L2]])
    P2 = np.vstack([arm.P2, arm.phiL2[None, :]])
    w2 = P2 @ qe2
    s2 = np.stack([x2, w2], axis=1)
    p1 = r1[-1]
    r2 = p1[None, :] + s2 @ R2.T
    J2 = np.repeat(J1[-1][None, :, :], x2.size, axis=0)
    J2 += (s2 @ RS2.T)[:, :, None] * g2[None, None, :]
    J2[:, :, i2] += R2[:, 1][None, :, None] * P2[:, None, :]
    m = np.concatenate([arm.m1k, [arm.m_tip1], arm.m2k, [arm.m_tip2]])
    r = np.vstack([r1, r2])
    J = np.concatenate([J1, J2], axis=0)
    if qd is None:
        a = np.zeros_like(r)
    else:
        thd1 = qd[0]
        wd1 = P1 @ qd[i1]
        # -th1'^2 R1 s1 + 2 th1' R1 S [0, w1']
        a1 = -thd1**2 * r1 + 2.0 * thd1 * (np.stack([np.zeros_like(wd1), wd1], axis=1) @ RS1.T)
        ad = g2 @ qd
        wd2 = P2 @ qd[i2]
        a2 = a1[-1][None, :] - ad**2 * (s2 @ R2.T) + 2.0 * ad * (np.stack([np.zeros_like(wd2), wd2], axis=1) @ RS2.T)
        a = np.vstack([a1, a2])
    # rotary inertias: hub 1 (th1), J_tip1 (link-1 tip slope), hub 2 rotor (alpha2), J_tip2 (link-2 tip slope)
    gh1 = np.zeros(nq)
    gh1[0] = 1.0
    gt1 = gh1.copy()
    gt1[i1] = arm.dphiL1
    gt2 = g2.copy()
    gt2[i2] = arm.dphiL2
    rot_J = np.array([arm.J_hub1, arm.J_tip1, arm.J_hub2, arm.J_tip2])
    rot_g = np.stack([gh1, gt1, g2, gt2])
    return m, r, J, a, rot_J, rot_g, alpha


def mass_matrix(arm: Arm, q) -> np.ndarray:
    """M(theta, q_e) [kg m^2, kg m, kg], eq. of Sec. 3.1."""
    m, _, J, _, rJ, rg, _ = _points(arm, np.asarray(q, dtype=float))
    M = np.einsum("k,kij,kil->jl", m, J, J) + (rg.T * rJ) @ rg
    return 0.5 * (M + M.T)


def stiffness(arm: Arm) -> np.ndarray:
    """K (constant; zero on the joint angles) [N m, N/m]."""
    return arm.K


def f_non(arm: Arm, q, qd) -> np.ndarray:
    """Centrifugal/Coriolis generalized forces f_non = -sum m_k J_k^T (J_k' q')."""
    m, _, J, a, _, _, _ = _points(arm, np.asarray(q, dtype=float), np.asarray(qd, dtype=float))
    return -np.einsum("k,kij,ki->j", m, J, a)


def _mass_and_fnon(arm, q, qd):
    m, _, J, a, rJ, rg, _ = _points(arm, q, qd)
    mJ = J * m[:, None, None]
    M = np.einsum("kij,kil->jl", mJ, J) + (rg.T * rJ) @ rg
    f = -np.einsum("kij,ki->j", mJ, a)
    return M, f


def dynamics(arm: Arm, q, qd, tau) -> np.ndarray:
    """q'' from M q'' + K q = B_hat tau + f_non (``tau`` [N m], shape (2,))."""
    M, f = _mass_and_fnon(arm, q, qd)
    rhs = f - arm.K @ q
    rhs[:2] += tau
    return np.linalg.solve(M, rhs)


def kinetic_energy(arm: Arm, q, qd) -> float:
    """T = 1/2 q'^T M q' [J]."""
    return 0.5 * float(qd @ mass_matrix(arm, q) @ qd)


def potential_energy(arm: Arm, q) -> float:
    """V = 1/2 q^T K q [J] (no gravity)."""
    return 0.5 * float(q @ arm.K @ q)


def tip(arm: Arm, q) -> np.ndarray:
    """True tip position rho_{mu=1} [m] (tip of link 2)."""
    _, r, _, _, _, _, _ = _points(arm, np.asarray(q, dtype=float))
    return r[-1]


def forward_rigid(arm: Arm, theta) -> np.ndarray:
    """Rigid forward kinematics F_r(theta) [m] (relative joint angles)."""
    t1, t2 = theta[0], theta[1]
    return np.array([arm.L1 * np.cos(t1) + arm.L2 * np.cos(t1 + t2),
                     arm.L1 * np.sin(t1) + arm.L2 * np.sin(t1 + t2)])


def jacobians(arm: Arm, q):
    """Tip Jacobians ``(J_theta, J_e)``: rho_{mu=1}' = J_theta theta' + J_e q_e' (eq. 2)."""
    _, _, J, _, _, _, _ = _points(arm, np.asarray(q, dtype=float))
    Jt = J[-1]
    return Jt[:, :2].copy(), Jt[:, 2:].copy()


def payload_jacobian(arm: Arm, q) -> np.ndarray:
    """``T`` (3 x nq): the link-2 payload's translation rates (rows 1-2, the tip Jacobian
    ``[J_theta, J_e]``) and its rotation rate (row 3) per q', so that the payload's kinetic
    energy is ``1/2 q'^T T^T diag(m_tip2, m_tip2, J_tip2) T q'`` (the terms of :func:`mass_matrix`)."""
    _, _, J, _, _, rg, _ = _points(arm, np.asarray(q, dtype=float))
    return np.vstack([J[-1], rg[-1][None, :]])


def linearize(arm: Arm, theta_b, mu: float):
    """Linear model about (theta_b, q_e = 0, rates 0).

    Returns a dict with ``M, K`` (linear mass and stiffness), ``A, B`` (state
    ``x = [q, q']``, input ``u = J_theta^{-T} tau`` so ``B = [0; M^{-1} B_hat J_theta^T]``),
    ``Bw`` (joint disturbance torques w_1), ``C_mu_pos, C_mu_rate`` (mu-tip position and rate,
    eq. 2: ``J_theta dtheta + mu J_e dq_e``), ``C_tip_pos, C_tip_rate`` (mu = 1), ``J_theta, J_e``.
    f_non is quadratic in the rates, so it does not enter the linearization; there is no
    gravity, so the equilibrium has no geometric stiffness.
    """
    nq = arm.nq
    q0 = np.zeros(nq)
    q0[:2] = theta_b
    M = mass_matrix(arm, q0)
    K = arm.K
    Jt, Je = jacobians(arm, q0)
    Minv = np.linalg.inv(M)
    Bhat = np.zeros((nq, 2))
    Bhat[:2, :2] = np.eye(2)
    A = np.block([[np.zeros((nq, nq)), np.eye(nq)], [-Minv @ K, np.zeros((nq, nq))]])
    B = np.vstack([np.zeros((nq, 2)), Minv @ Bhat @ Jt.T])
    Bw = np.vstack([np.zeros((nq, 2)), Minv @ Bhat])
    Jq1 = np.hstack([Jt, Je])
    Jqmu = np.hstack([Jt, mu * Je])
    Z = np.zeros((2, nq))
    return dict(M=M, K=K, A=A, B=B, Bw=Bw, J_theta=Jt, J_e=Je,
                C_mu_pos=np.hstack([Jqmu, Z]), C_mu_rate=np.hstack([Z, Jqmu]),
                C_tip_pos=np.hstack([Jq1, Z]), C_tip_rate=np.hstack([Z, Jq1]))
