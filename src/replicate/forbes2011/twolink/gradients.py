"""Analytic gradients of J2 (Forbes & Damaren 2011, Sec. 4) in the optimizer's coordinates of
the two-link controllers of Sec. 6 (:mod:`replicate.forbes2011.twolink.controllers`): the
``partial_grad`` of :func:`replicate.core.j2opt.minimize_j2`.

Each maps the closed-loop gradients ``G_A, G_B, G_C`` of J2 (adjoint Lyapunov equations,
:mod:`replicate.core.h2`) onto the controller ``(Ac, Bc, Cc)`` and ``Kp`` of the generalized
plant of eq. (4) (:func:`gradient_blocks`; ``A = A_lin - B2 Kp C_mu_pos``), then through the
parameterization: the Ritz expansion of eq. (6) and its derivatives
(:func:`replicate.forbes2011.controllers.ritz`), ``Bc = Bc_g (x) Z``, or the full-order
chain of eqs. (1a)-(1b) and the LQR Riccati equation; the 2x2 SPD factors ``Kp`` and ``Z``
by forward differences of their Cholesky maps (:func:`chol_dirs`: cheap, no closed loop).
:func:`replicate.forbes2011.twolink.kyp.partial_grad` uses the same two. Reference: central
differences of J2 and the adjoint gradient with forward differences of the closed-loop
matrices (core.j2opt without ``partial_grad``), which tests/forbes2011/twolink/test_twolink_designs.py
and test_twolink_weights_family.py hold these to.
"""
from __future__ import annotations

import numpy as np

from replicate.core import h2
from replicate.forbes2011.controllers import ritz
from replicate.forbes2011.twolink.controllers import (H_SCALE, chol2, full_order_params, kp_from_x, kron, ritz_params,
                                                      ritz_siso, z_from_x)
from replicate.forbes2011.twolink.plant import generalized_plant

__all__ = ["gradient_blocks", "chol_dirs", "full_order_partial_grad", "ritz_partial_grad", "ritz_fixed_partial_grad"]


def gradient_blocks(lin, W, Kp, gA, gB, gC):
    """Gradients of J2 with respect to (Ac, Bc, Cc, Kp) from the closed-loop gradients."""
    P = generalized_plant(lin, W, Kp)
    nx = P.A.shape[0]
    GA11, GA12, GA21, GA22 = gA[:nx, :nx], gA[:nx, nx:], gA[nx:, :nx], gA[nx:, nx:]
    G_Ac = GA22
    G_Bc = GA21 @ P.C2.T + gB[nx:, :] @ P.D21.T
    G_Cc = -P.B2.T @ GA12 - P.D12.T @ gC[:, nx:]
    G_Kp = -P.B2.T @ GA11 @ lin["C_mu_pos"].T
    if W.sigma_p > 0:  # B1's position-noise block -sigma_p B2 Kp
        G_Kp = G_Kp - W.sigma_p * P.B2.T @ gB[:nx, 4:6]
    return G_Ac, G_Bc, G_Cc, G_Kp


def chol_dirs(f, x3, step=1e-7):
    """Forward-difference derivatives of a 2x2 map (cheap: no closed loop involved)."""
    S0 = f(x3)
    out = []
    for j in range(len(x3)):
        xp = np.array(x3, dtype=float)
        xp[j] += step
        out.append((f(xp) - S0) / step)
    return out


def full_order_partial_grad(lin, W):
    """Analytic dJ2/d(log diag Q, log diag R, log diag Qc) of the full-order parameterization by
    adjoint Lyapunov equations through eqs. (1a)-(1b) and the LQR Riccati equation
    (Kp's three entries are left to forward differences).

    With the closed-loop gradients G_A, G_B, G_C (core.h2): G_Kc = -B2^T (G_A12 + G_A22)
    - D12^T G_C2 and G_Bc = G_A21 C2^T + G_B2 D21^T; through Bc = Pc^-1 Kc^T:
    G_Pc = -sym(Pc^-1 G_Bc Bc^T), G_Kc += G_Bc^T Pc^-1; through Pc Ac + Ac^T Pc = -Qc:
    Ac L + L Ac^T = G_Pc, dJ/dQc = -L, G_Kc += 2 B2^T Pc L; through Kc = R^-1 B2^T X and the
    Riccati equation: Ac M + M Ac^T = sym(B2 R^-1 G_Kc), dJ/dQ = -M,
    dJ/dR = -R^-1 G_Kc Kc^T - Kc M Kc^T (diagonals).
    """
    from replicate.core.lti import lyap

    nx = lin["A"].shape[0]

    def pg(x, cl, gA, gB, gC):
        q, r, qc, Kp = full_order_params(x, nx)
        P = generalized_plant(lin, W, Kp)
        B2 = P.B2
        R = np.diag(r)
        Kc, X = h2.lqr(P.A, B2, np.diag(q), R, method="schur")  # solved already by full_order_ss at this x
        Ac = P.A - B2 @ Kc
        Pc = lyap(Ac.T, -np.diag(qc))
        Pc = 0.5 * (Pc + Pc.T)
        Bc = np.linalg.solve(Pc, Kc.T)
        n = nx
        GA12, GA21, GA22 = gA[:n, n:], gA[n:, :n], gA[n:, n:]
        GB2 = gB[n:, :]
        GC2 = gC[:, n:]
        G_Kc = -B2.T @ (GA12 + GA22) - P.D12.T @ GC2
        G_Bc = GA21 @ P.C2.T + GB2 @ P.D21.T
        Pci = np.linalg.inv(Pc)
        G_Pc = -Pci @ G_Bc @ Bc.T
        G_Pc = 0.5 * (G_Pc + G_Pc.T)
        G_Kc = G_Kc + G_Bc.T @ Pci
        Lam = lyap(Ac, G_Pc)
        g_qc = -np.diag(Lam)
        G_Kc = G_Kc + 2.0 * B2.T @ Pc @ Lam
        GX = B2 @ np.linalg.solve(R, G_Kc)
        GX = 0.5 * (GX + GX.T)
        Mm = lyap(Ac, GX)
        g_q = -np.diag(Mm)
        g_r = np.diag(-np.linalg.solve(R, G_Kc @ Kc.T) - Kc @ Mm @ Kc.T)
        # Kp enters A = A_lin - B2 Kp C_mu_pos: directly (closed-loop A11 and the controller's
        # Ac = A - B2 Kc), through the Lyapunov equation of Pc and through the Riccati equation
        G_A = gA[:n, :n] + GA22 - 2.0 * Pc @ Lam - 2.0 * X @ Mm
        G_Kp = -B2.T @ G_A @ lin["C_mu_pos"].T
        if W.sigma_p > 0:  # B1's position-noise block -sigma_p B2 Kp
            G_Kp = G_Kp - W.sigma_p * B2.T @ gB[:n, 4:6]
        g_kp = [np.sum(G_Kp * dK) for dK in chol_dirs(kp_from_x, x[2 * nx + 2:2 * nx + 5])]
        return np.arange(x.size), np.concatenate([q * g_q, r * g_r, qc * g_qc, g_kp])

    return pg


def ritz_partial_grad(lin, W, n):
    """Analytic dJ2/dx for :func:`ritz_build` (x = [log a, h/H_SCALE, Z (2), Kp (3)]):
    Ac_g, Bc_g, Cc_g of eq. (6) and their derivatives with respect to ``[h_1..h_n, a]``
    (:func:`replicate.forbes2011.controllers.ritz`), ``Ac = Ac_g (x) I_2``, ``Bc = Bc_g (x) Z``,
    ``Cc = Cc_g (x) I_2``; A = A_lin - B2 Kp C_mu_pos."""
    def pg(x, cl, gA, gB, gC):
        a, h, Z, Kp = ritz_params(x, n)
        G_Ac, G_Bc, G_Cc, G_Kp = gradient_blocks(lin, W, Kp, gA, gB, gC)
        I2 = np.eye(2)
        c = ritz(a, h)
        g = np.zeros(x.size)
        g[0] = a * (np.sum(G_Ac * kron(c.dAc[n], I2)) + np.sum(G_Cc * kron(c.dCc[n], I2)))
        for k in range(n):
            g[1 + k] = H_SCALE * np.sum(G_Cc * kron(c.dCc[k], I2))
        for j, dZ in enumerate(chol_dirs(z_from_x, x[1 + n:3 + n])):
            g[1 + n + j] = np.sum(G_Bc * kron(c.Bc, dZ))
        for j, dK in enumerate(chol_dirs(kp_from_x, x[3 + n:6 + n])):
            g[3 + n + j] = np.sum(G_Kp * dK)
        return np.arange(x.size), g
    return pg


def ritz_fixed_partial_grad(lin, W, a, h):
    """Analytic dJ2/dx for :func:`ritz_fixed_build` (x = [Z (3), Kp (3)]): ``Bc = Bc_g (x) Z``."""
    _, Bg, _ = ritz_siso(a, h)

    def pg(x, cl, gA, gB, gC):
        Kp = kp_from_x(x[3:6])
        _, G_Bc, _, G_Kp = gradient_blocks(lin, W, Kp, gA, gB, gC)
        g = np.zeros(6)
        for j, dZ in enumerate(chol_dirs(lambda v: chol2(*v), x[:3])):
            g[j] = np.sum(G_Bc * kron(Bg, dZ))
        for j, dK in enumerate(chol_dirs(kp_from_x, x[3:6])):
            g[3 + j] = np.sum(G_Kp * dK)
        return np.arange(6), g
    return pg
