"""The two-link arm's M(theta, q_e) and f_non(theta, q_e, theta', q_e') for the integrator
(Forbes & Damaren 2011, Sec. 3.1): :class:`FastDynamics`, the same quantities as the
reference model :mod:`replicate.forbes2011.twolink.model` in far fewer numpy calls.

Equations of motion (Sec. 3.1)::

    M(theta, q_e) q'' + K q = B_hat (tau + w_1) + f_non(theta, q_e, theta', q_e')

Reference: :func:`~replicate.forbes2011.twolink.model.mass_matrix`,
:func:`~replicate.forbes2011.twolink.model.f_non`,
:func:`~replicate.forbes2011.twolink.model.dynamics`,
:func:`~replicate.forbes2011.twolink.model.tip`,
:func:`~replicate.forbes2011.twolink.model.jacobians` and
:func:`~replicate.forbes2011.twolink.model.forward_rigid`, which sum over every mass point
in the world frame (``M = sum m_k J_k^T J_k + sum J_k g_k^T g_k``,
``f_non = -sum m_k J_k^T (dJ_k/dt q')``). Here the sums are taken in link 1's body frame
(``M`` and ``J^T a`` are invariant under a common rotation), the rotary inertias and
link 1's modal integrals are constant matrices, and link 2 enters through its modal
integrals (``S2 = sum m x``, ``I2 = sum m x^2``, ``c2 = sum m phi``, ...; closed form) or,
as a check, through its mass points (:meth:`FastDynamics.mass_and_fnon_points`).
tests/forbes2011/twolink/test_twolink_fast_dynamics.py holds it to the reference;
benchmarks/bench_forbes2011_twolink.py times the two side by side.
"""
from __future__ import annotations

import math
from operator import mul

import numpy as np

from replicate.forbes2011.twolink.model import Arm

__all__ = ["FastDynamics"]


class FastDynamics:
    """The same M(q) and f_non(q, q') as :func:`~replicate.forbes2011.twolink.model.mass_matrix`
    / :func:`~replicate.forbes2011.twolink.model.f_non`, evaluated in link 1's body frame (M
    and J^T a are invariant under a common rotation) with every constant part precomputed:
    the rotary inertias give a constant matrix, link 1 reduces to its modal integrals, link 2
    keeps its mass points (module docstring).
    """

    def __init__(self, arm: Arm):
        self.arm = arm
        n1, n2, nq = arm.n1, arm.n2, arm.nq
        self.i1 = slice(2, 2 + n1)
        self.i2 = slice(2 + n1, nq)
        m1 = np.concatenate([arm.m1k, [arm.m_tip1]])
        x1 = np.concatenate([arm.x1, [arm.L1]])
        P1 = np.vstack([arm.P1, arm.phiL1[None, :]])
        # link 1 (and payload 1) modal integrals
        self.I1 = float(m1 @ x1**2)
        self.c1x = (m1 * x1) @ P1
        self.Mp1 = (P1.T * m1) @ P1
        # link 2 mass points
        self.x2 = np.concatenate([arm.x2, [arm.L2]])
        self.P2 = np.vstack([arm.P2, arm.phiL2[None, :]])
        self.m2 = np.concatenate([arm.m2k, [arm.m_tip2]])
        self.sm2 = np.sqrt(self.m2)
        g2 = np.zeros(nq)
        g2[0] = g2[1] = 1.0
        if arm.slope_coupling:
            g2[self.i1] = arm.dphiL1
        self.g2 = g2
        gh1 = np.zeros(nq)
        gh1[0] = 1.0
        gt1 = gh1.copy()
        gt1[self.i1] = arm.dphiL1
        gt2 = g2.copy()
        gt2[self.i2] = arm.dphiL2
        rg = np.stack([gh1, gt1, g2, gt2])
        rJ = np.array([arm.J_hub1, arm.J_tip1, arm.J_hub2, arm.J_tip2])
        M0 = (rg.T * rJ) @ rg
        M0[0, 0] += self.I1
        M0[0, self.i1] += self.c1x
        M0[self.i1, 0] += self.c1x
        M0[self.i1, self.i1] += self.Mp1
        self.M0 = M0
        self.M0_points = M0.copy()
        N2 = self.x2.size
        self._J2 = np.zeros((N2, 2, nq))
        self._J2[:, 1, self.i2] = self.P2 * self.sm2[:, None]
        # link 2 (and payload 2) modal integrals
        self.m2tot = float(self.m2.sum())
        self.S2 = float(self.m2 @ self.x2)
        self.I2 = float(self.m2 @ self.x2**2)
        self.c2 = self.m2 @ self.P2
        self.c2x = (self.m2 * self.x2) @ self.P2
        self.Mp2 = (self.P2.T * self.m2) @ self.P2
        E2 = np.zeros((n2, nq))
        E2[:, self.i2] = np.eye(n2)
        self.E2 = E2
        self.G2 = np.outer(self.g2, self.g2)
        self.M0 = self.M0 + self.E2.T @ self.Mp2 @ self.E2 + np.outer(self.g2, self.c2x @ E2) \
            + np.outer(self.c2x @ E2, self.g2) + self.I2 * self.G2
        jp1 = np.zeros(nq)
        jp1[0] = arm.L1
        jp1[self.i1] = arm.phiL1
        self.jp1 = jp1
        self.e0 = np.eye(nq)[0]
        self.c2E = self.c2 @ E2
        self.ph2E = arm.phiL2 @ E2
        self.M0_fast = self.M0 + self.m2tot * np.outer(jp1, jp1)
        self._build_terms()

    def _build_terms(self):
        """Constants of :meth:`terms`: M(q) and f_non(q, q') - K q as linear combinations of
        constant matrices and vectors whose coefficients are scalar functions of a few linear
        functionals of (q, q') (every product with link 1's tip Jacobian expanded)."""
        arm, nq, i1, i2 = self.arm, self.arm.nq, self.i1, self.i2
        n1, n2 = arm.n1, arm.n2
        jp1, e0, g2, c2E = self.jp1, self.e0, self.g2, self.c2E
        # M = M0_fast + sig1 sym(jp1 g2^T) - w1L sig0 sym(e0 g2^T) + c sym(jp1 c2E^T)
        #     + w1L s sym(e0 c2E^T) + (q2.Mp2 q2) g2 g2^T + (q1.Mp1 q1 + m2tot w1L^2) e0 e0^T
        def sym(a, b):
            o = np.outer(a, b)
            return o + o.T

        self._M_basis = np.stack([self.M0_fast, sym(jp1, g2), sym(e0, g2), sym(jp1, c2E), sym(e0, c2E), self.G2,
                                  np.outer(e0, e0)]).reshape(7, nq * nq)
        # f_non - K q = a jp1 + b e0 - c g2 - d c2E + th1'^2 Mp1 q1 (on i1) + a_d^2 Mp2 q2 (on i2) - K q
        eye = np.eye(nq)
        self._F_basis = np.vstack([jp1, e0, g2, c2E, eye[i1], eye[i2], -arm.K])
        # linear functionals of x = [q, q']: w1(L), phi_1'(L) q1, c2.q2, w2(L), Mp1 q1, Mp2 q2 and
        # the same four of q'
        L = np.zeros((8 + n1 + n2, 2 * nq))
        for off, r0 in ((0, 0), (nq, 4 + n1 + n2)):
            L[r0, off + 2:off + 2 + n1] = arm.phiL1
            L[r0 + 1, off + 2:off + 2 + n1] = arm.dphiL1 if arm.slope_coupling else 0.0
            L[r0 + 2, off + 2 + n1:off + nq] = self.c2
            L[r0 + 3, off + 2 + n1:off + nq] = arm.phiL2
        L[4:4 + n1, 2:2 + n1] = self.Mp1
        L[4 + n1:4 + n1 + n2, 2 + n1:nq] = self.Mp2
        self._L = L

    def terms(self, x, mu: float):
        """Everything the tracking loop needs from the arm at the state ``x = [q, q']``.

        Returns ``(M, F, rho, r_F, J_theta, rho_mu_dot)``: M(q) [kg m^2, kg m, kg], ``F =
        f_non(q, q') - K q`` (a new array: the caller adds ``B_hat tau``), the true tip
        position rho_{mu=1} and the rigid forward kinematics F_r(theta) [m] (pairs of floats),
        the tip Jacobian J_theta as ``(J00, J01, J10, J11)`` and ``rho_mu' = J_theta theta' +
        mu J_e q_e'`` (eq. 2) [m/s] (a pair). The same quantities as :meth:`mass_and_fnon`,
        :meth:`tip_and_jacobian` and :func:`~replicate.forbes2011.twolink.model.forward_rigid`
        (to 1e-13 of each quantity's largest entry, tests), in scalar
        arithmetic around three small matrix products: the integrator's cost driver.
        """
        arm = self.arm
        n1, n2, nq = arm.n1, arm.n2, arm.nq
        v = (self._L @ x).tolist()
        xl = x.tolist()
        q1, q2 = xl[2:2 + n1], xl[2 + n1:nq]
        qd1, qd2 = xl[nq + 2:nq + 2 + n1], xl[nq + 2 + n1:]
        w1L, sl1, c2q, w2L = v[0], v[1], v[2], v[3]
        Mq1, Mq2 = v[4:4 + n1], v[4 + n1:4 + n1 + n2]
        k = 4 + n1 + n2
        wd1L, sld1, c2qd, wd2L = v[k], v[k + 1], v[k + 2], v[k + 3]
        th1, th2, th1d, th2d = xl[0], xl[1], xl[nq], xl[nq + 1]
        qMq1, qMq2 = sum(map(mul, q1, Mq1)), sum(map(mul, q2, Mq2))
        qdMq1, qdMq2 = sum(map(mul, qd1, Mq1)), sum(map(mul, qd2, Mq2))
        beta = th2 + sl1
        c, s = math.cos(beta), math.sin(beta)
        S2, m2 = self.S2, self.m2tot
        sig0, sig1 = -c * c2q - s * S2, -s * c2q + c * S2
        M = (np.dot((1.0, sig1, -w1L * sig0, c, w1L * s, qMq2, qMq1 + m2 * w1L * w1L), self._M_basis)
             .reshape(nq, nq))
        L1, L2 = arm.L1, arm.L2
        ap0 = -th1d * th1d * L1 - 2.0 * th1d * wd1L
        ap1 = -th1d * th1d * w1L
        ad = th1d + th2d + sld1
        Rs0, Rs1 = c * S2 - s * c2q, s * S2 + c * c2q
        sa0 = m2 * ap0 - ad * ad * Rs0 - 2.0 * ad * c2qd * c
        sa1 = m2 * ap1 - ad * ad * Rs1 - 2.0 * ad * c2qd * s
        RTap0, RTap1 = c * ap0 + s * ap1, -s * ap0 + c * ap1
        sum_ua = -c2q * RTap0 + S2 * RTap1 + 2.0 * ad * qdMq2
        t1, a2 = th1d * th1d, ad * ad
        F = np.dot([-sa1, w1L * sa0 - 2.0 * th1d * qdMq1, -sum_ua, -RTap1] + [t1 * m for m in Mq1]
                   + [a2 * m for m in Mq2] + xl[:nq], self._F_basis)
        # tip (world frame) and its Jacobian columns for theta
        c1, s1 = math.cos(th1), math.sin(th1)
        T0, T1 = c * L2 - s * w2L, s * L2 + c * w2L
        r0, r1 = L1 + T0, w1L + T1
        rho = (c1 * r0 - s1 * r1, s1 * r0 + c1 * r1)
        c12, s12 = math.cos(th1 + th2), math.sin(th1 + th2)
        r_F = (L1 * c1 + L2 * c12, L1 * s1 + L2 * s12)
        J00, J10 = -c1 * r1 - s1 * r0, -s1 * r1 + c1 * r0
        J01, J11 = -c1 * T1 - s1 * T0, -s1 * T1 + c1 * T0
        # rho_mu' = J_theta theta' + mu J_e q_e': the link-1-frame rows on [0, theta_2', mu q_e']
        gv = th2d + mu * sld1
        pv = mu * wd2L
        A0 = -T1 * gv - s * pv
        A1 = mu * wd1L + T0 * gv + c * pv
        rmd = (c1 * A0 - s1 * A1 + J00 * th1d, s1 * A0 + c1 * A1 + J10 * th1d)
        return M, F, rho, r_F, (J00, J01, J10, J11), rmd

    def mass_and_fnon(self, q, qd):
        """``(M, f_non)`` at (q, q'): link 2 by its modal integrals (closed form).

        Link 1's tip Jacobian in its own frame is ``Jp = Jp0 - w1(L) e_0 e_0^T`` with the
        constant ``Jp0`` (row 1: [L1, 0, phi_1(L), 0]); every product with it is expanded so
        that a call costs a few dozen small numpy operations (the integrator's cost driver).
        """
        arm = self.arm
        i1, i2 = self.i1, self.i2
        q1, q2 = q[i1], q[i2]
        qd1, qd2 = qd[i1], qd[i2]
        th1d = float(qd[0])
        Mq1 = self.Mp1 @ q1
        Mq2 = self.Mp2 @ q2
        w1L = float(arm.phiL1 @ q1)
        wd1L = float(arm.phiL1 @ qd1)
        beta = float(q[1] + (arm.dphiL1 @ q1 if arm.slope_coupling else 0.0))
        c, s = math.cos(beta), math.sin(beta)
        c2q = float(self.c2 @ q2)
        S2 = self.S2
        # sig = R(beta) S [S2, c2q] = R [-c2q, S2]; R e_y = [-s, c]
        sig0, sig1 = -c * c2q - s * S2, -s * c2q + c * S2
        jp1 = self.jp1
        e0 = self.e0
        JpT_sig = sig1 * jp1 - (w1L * sig0) * e0
        JpT_Rey = c * jp1 + (w1L * s) * e0
        AB = np.empty((arm.nq, 4))
        AB[:, 0] = JpT_sig
        AB[:, 1] = JpT_Rey
        AB[:, 2] = self.g2
        AB[:, 3] = self.c2E
        ABs = AB[:, :2] @ AB[:, 2:].T
        M = self.M0_fast + ABs + ABs.T + float(q2 @ Mq2) * self.G2
        M[0, 0] += float(q1 @ Mq1) + self.m2tot * w1L * w1L
        # accelerations (velocity products)
        ap0 = -th1d * th1d * arm.L1 - 2.0 * th1d * wd1L
        ap1 = -th1d * th1d * w1L
        ad = float(self.g2 @ qd)
        c2qd = float(self.c2 @ qd2)
        # sum_a = m2tot ap - ad^2 R [S2, c2q] + 2 ad c2qd S R e_y, with S R e_y = [-c, -s]
        Rs0, Rs1 = c * S2 - s * c2q, s * S2 + c * c2q
        sa0 = self.m2tot * ap0 - ad * ad * Rs0 - 2.0 * ad * c2qd * c
        sa1 = self.m2tot * ap1 - ad * ad * Rs1 - 2.0 * ad * c2qd * s
        # R^T ap, S[S2, c2q] = [-c2q, S2]
        RTap0, RTap1 = c * ap0 + s * ap1, -s * ap0 + c * ap1
        sum_ua = -c2q * RTap0 + S2 * RTap1 + 2.0 * ad * float(qd2 @ Mq2)
        f = -(sa1 * jp1 - (w1L * sa0) * e0) - sum_ua * self.g2
        f[i2] -= self.c2 * RTap1 - ad * ad * Mq2
        f[0] -= 2.0 * th1d * float(Mq1 @ qd1)
        f[i1] += th1d * th1d * Mq1
        return M, f

    def mass_and_fnon_points(self, q, qd):
        """``(M, f_non)`` at (q, q'), link 2 by its mass points (check of the closed form)."""
        arm = self.arm
        i1, i2 = self.i1, self.i2
        q1, q2 = q[i1], q[i2]
        qd1, qd2 = qd[i1], qd[i2]
        th1d = qd[0]
        M = self.M0_points.copy()
        Mq1 = self.Mp1 @ q1
        M[0, 0] += q1 @ Mq1
        f = np.zeros(arm.nq)
        f[0] = -2.0 * th1d * (Mq1 @ qd1)
        f[i1] = th1d**2 * Mq1
        # tip of link 1 in link-1 frame: p = [L1, w1L]; Jacobian Jp (2, nq); acceleration ap
        w1L = arm.phiL1 @ q1
        wd1L = arm.phiL1 @ qd1
        Jp = np.zeros((2, arm.nq))
        Jp[0, 0] = -w1L
        Jp[1, 0] = arm.L1
        Jp[1, i1] = arm.phiL1
        ap = np.array([-th1d**2 * arm.L1 - 2.0 * th1d * wd1L, -th1d**2 * w1L])
        # link 2 points: r = p + R(beta) s2, beta = alpha2 - theta1
        beta = q[1] + (arm.dphiL1 @ q1 if arm.slope_coupling else 0.0)
        c, s = np.cos(beta), np.sin(beta)
        Rb = np.array([[c, -s], [s, c]])
        w2 = self.P2 @ q2
        wd2 = self.P2 @ qd2
        s2 = np.stack([self.x2, w2], axis=1)
        Rs2 = s2 @ Rb.T
        RSs2 = np.stack([-Rs2[:, 1], Rs2[:, 0]], axis=1)  # R S s2 = S R s2
        sm = self.sm2
        J = self._J2.copy()
        J[:, 1, i2] = 0.0
        J[:, :, i2] = (Rb[:, 1][None, :, None] * self.P2[:, None, :])
        J += Jp[None]
        J += RSs2[:, :, None] * self.g2[None, None, :]
        J *= sm[:, None, None]
        ad = self.g2 @ qd
        v = np.stack([np.zeros_like(wd2), wd2], axis=1) @ Rb.T  # R [0, w2']
        Sv = np.stack([-v[:, 1], v[:, 0]], axis=1)
        a = ap[None, :] - ad**2 * Rs2 + 2.0 * ad * Sv
        Jr = J.reshape(-1, arm.nq)
        M += Jr.T @ Jr
        f -= Jr.T @ (a * sm[:, None]).ravel()
        return M, f

    def tip_and_jacobian(self, q):
        """True tip position in the world frame and its Jacobian (2, nq)."""
        arm = self.arm
        q1, q2 = q[self.i1], q[self.i2]
        c1, s1 = math.cos(q[0]), math.sin(q[0])
        w1L = float(arm.phiL1 @ q1)
        w2L = float(arm.phiL2 @ q2)
        beta = float(q[1] + (arm.dphiL1 @ q1 if arm.slope_coupling else 0.0))
        c, s = math.cos(beta), math.sin(beta)
        L2 = arm.L2
        Rs0, Rs1 = c * L2 - s * w2L, s * L2 + c * w2L
        r0, r1 = arm.L1 + Rs0, w1L + Rs1
        J = np.empty((2, arm.nq))
        J[0] = (-Rs1) * self.g2 - s * self.ph2E
        J[0, 0] -= w1L
        J[1] = self.jp1 + Rs0 * self.g2 + c * self.ph2E
        Jw = np.empty_like(J)
        Jw[0] = c1 * J[0] - s1 * J[1]
        Jw[1] = s1 * J[0] + c1 * J[1]
        # d/dtheta_1 of the world position: R1 S r
        Jw[0, 0] = -c1 * r1 - s1 * r0
        Jw[1, 0] = -s1 * r1 + c1 * r0
        return np.array([c1 * r0 - s1 * r1, s1 * r0 + c1 * r1]), Jw
