"""The modal residues of the two-link map u -> rho_mu' (Forbes & Damaren 2011, Sec. 3.1,
eq. (2)), and what ref. [20]'s large-payload statement asks of them (issue 29, item 4).

Derivation
----------
Linearized about theta_b (:func:`replicate.forbes2011.twolink.model.linearize`; f_non is
quadratic in the rates, there is no gravity), the equations of motion of Sec. 3.1 are

    M q'' + K q = B_hat tau,    tau = J_theta^T u    (u = J_theta^{-T} tau, Sec. 3.1)      (R1)
    y = rho_mu' = J_theta theta' + mu J_e q_e' = C_q q',    C_q = [J_theta, mu J_e]     (eq. (2))

with B_hat = [I 0]^T. Let K phi_k = omega_k^2 M phi_k, phi_k^T M phi_k = 1 (``modes``). K is
zero on the joint angles and positive definite on q_e, so there are two rigid modes
(omega = 0, phi_e = 0) and nq - 2 elastic ones. With q = sum_k phi_k eta_k,

    eta_k'' + omega_k^2 eta_k = phi_k^T B_hat J_theta^T u = b_k^T u,   b_k = J_theta phi_theta,k     (R2)
    y = sum_k c_k eta_k',   c_k = C_q phi_k = J_theta phi_theta,k + mu J_e phi_e,k                 (R3)

so that

    G(s) = sum_k R_k s / (s^2 + omega_k^2),    R_k = c_k b_k^T   (2 x 2, rank one)            (R4)

For the rigid modes c_k = b_k, so their residue sum_k b_k b_k^T is symmetric PSD. G is
lossless: on s = j omega, G(j omega) = j sum_k R_k omega / (omega_k^2 - omega^2), and
G + G^H = j sum_k (R_k - R_k^T) omega / (omega_k^2 - omega^2). A PR matrix (Definition 2.2,
non-strict) needs G + G^H >= 0 off the poles, and a Hermitian j x (real skew) matrix has
eigenvalues of both signs unless it is zero; with distinct omega_k, every R_k must be
symmetric. At the pole j omega_k the residue of G is R_k / 2, which must be Hermitian PSD.
So u -> rho_mu' is PR iff every elastic R_k = c_k b_k^T is symmetric PSD, i.e. iff

    c_k = alpha_k b_k  with  alpha_k >= 0   (c_k parallel to b_k, same direction).       (R5)

In the plane, with theta_k the signed angle from b_k to c_k, the symmetric part
S_k = (R_k + R_k^T)/2 has eigenvalues (b_k . c_k -+ |b_k| |c_k|)/2:

    lambda_min(S_k) = -|b_k| |c_k| sin^2(theta_k / 2) <= 0,
    lambda_max(S_k) =  |b_k| |c_k| cos^2(theta_k / 2),
    lambda_min / lambda_max = -tan^2(theta_k / 2)                                          (R6)

(the residue ratio of result ``twolink_model`` before issue 29), zero iff theta_k = 0: the
misalignment theta_k is the continuous residual of (R5). Writing t_k = J_theta phi_theta,k +
J_e phi_e,k (the true tip's, mu = 1, modal displacement),

    c_k = (1 - mu) b_k + mu t_k,     b_k x c_k = mu b_k x t_k,                             (R7)

so for 0 < mu < 1 the misalignment is the tip's modal motion across b_k.

Large payload. Let the link-2 payload (mass m_2, rotary inertia J_2, at the tip) be scaled by
s: M = M_0 + s T^T D T, T = [J_tip; g] (3 x nq: tip translation and tip rotation gradients),
D = diag(m_2, m_2, J_2) (or D = diag(m_2, m_2, 0) when the mass alone is scaled).

(a) Mass alone. A mode whose frequency stays finite must have s m_2 omega^2 J_tip phi_k
    finite: J_tip phi_k = t_k = O(1/s). The modes tend to those of the arm with its tip
    pinned (J_tip phi = 0: two constraints, and the two joints are then fixed, so all
    nq - 2 elastic modes do), where b_k -> b_k^0 != 0. By (R7) sin theta_k = O(1/s):

        theta_k = O(1/s),   lambda_min(S_k) = O(1/s^2),   c_k -> (1 - mu) b_k            (R8)

    passive in the limit for 0 <= mu < 1, as ref. [20] states, and at no finite s; at mu = 1,
    c_k = t_k -> 0 in no fixed direction, so not passive.
(b) Mass and inertia together (``payload_scale``, a heavier body of the same shape). The
    constraint is now T phi = 0 (three constraints), which nq - 3 elastic modes tend to, with
    theta_k = O(1/s) as in (a). The two joints position the payload's two translations, not its
    rotation: one elastic mode is the payload rotating on the arm's elasticity, with
    omega^2 = lambda* / s + O(1/s^2), where lambda*, phi* is the one finite nonzero eigenpair
    of the limit pencil

        K phi* = lambda* T^T D T phi*                                                    (R9)

    (two zero eigenvalues, the rigid modes; nq - 3 infinite, the constrained ones). Its shape
    tends to phi* / sqrt(s) (the arm's inertia no longer counts), so b, c = O(s^{-1/2}) and
    theta -> theta* = angle(J_theta phi*_theta, C_q phi*) != 0 in general: with (R6)

        theta = theta* + O(1/s),   lambda_min(S) = O(1/s) -> 0 from below,                (R10)

    while the rigid residue is O(1/s) too, so relative to it the violation does not vanish.
    Under this reading the map is passive neither at a finite payload nor in the limit.

The functions here are pure numpy/scipy on the linear model's dictionary and the
:class:`~replicate.forbes2011.twolink.model.Arm`.
"""
from __future__ import annotations

import numpy as np

__all__ = ["modal_residues", "state_space_residues", "limit_payload_mode", "misalignment",
           "RIGID_MODES"]

#: rigid modes of the free-joint arm (K = 0 on the two joint angles): the first two of ``eigh``
RIGID_MODES = 2


def misalignment(b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """Signed angle [rad] from b to c (columns, 2 x n): theta_k of (R6), atan2(b x c, b . c)."""
    return np.arctan2(b[0] * c[1] - b[1] * c[0], np.sum(b * c, axis=0))


def modal_residues(lin: dict, mu: float) -> dict:
    """Per elastic mode: omega_k [rad/s], b_k, c_k (R2, R3; 2 x n), theta_k [rad] (R6),
    lambda_min/max of S_k by the closed form (R6) and by ``eigvalsh`` (the numbers the sweep
    reports are eigvalsh's), and the largest eigenvalue of the rigid residue sum b b^T."""
    from scipy.linalg import eigh

    w2, Phi = eigh(lin["K"], lin["M"])
    Jt, Je = lin["J_theta"], lin["J_e"]
    Cq = np.hstack([Jt, mu * Je])
    B = Jt @ Phi[:2]
    C = Cq @ Phi
    r = RIGID_MODES
    b, c = B[:, r:], C[:, r:]
    th = misalignment(b, c)
    nb, nc = np.linalg.norm(b, axis=0), np.linalg.norm(c, axis=0)
    ev = np.array([np.linalg.eigvalsh(0.5 * (np.outer(c[:, k], b[:, k]) + np.outer(b[:, k], c[:, k])))
                   for k in range(b.shape[1])])
    rigid = B[:, :r] @ B[:, :r].T
    return {"omega": np.sqrt(np.clip(w2[r:], 0.0, None)), "b": b, "c": c, "theta": th,
            "lambda_min": ev[:, 0], "lambda_max": ev[:, 1],
            "lambda_min_closed": -nb * nc * np.sin(th / 2) ** 2, "lambda_max_closed": nb * nc * np.cos(th / 2) ** 2,
            "rigid_lambda_max": float(np.linalg.eigvalsh(rigid)[-1])}


def state_space_residues(lin: dict, mu: float) -> tuple[np.ndarray, np.ndarray]:
    """``(omega, R)``: the elastic poles j omega_k of the state-space model (A, B, C_mu_rate with
    mu) and 2 x residue there (R4: R_k), from the eigendecomposition of A (not the modal
    problem): residue = C v w^H B / (w^H v) at the eigenvalue of right/left vectors v, w."""
    from scipy.linalg import eig

    nq = lin["M"].shape[0]
    Cr = np.hstack([np.zeros((2, nq)), np.hstack([lin["J_theta"], mu * lin["J_e"]])])
    lam, Wl, Vr = eig(lin["A"], left=True, right=True)
    scale = np.max(np.abs(lam))
    keep = np.where((lam.imag > 1e-9 * scale))[0]
    keep = keep[np.argsort(lam.imag[keep])]
    R = []
    for k in keep:
        v, w = Vr[:, k], Wl[:, k]
        R.append(2.0 * (Cr @ v)[:, None] * (np.conj(w) @ lin["B"])[None, :] / (np.conj(w) @ v))
    return lam.imag[keep], np.array(R)


def limit_payload_mode(K: np.ndarray, T: np.ndarray, m: float, J: float, J_theta: np.ndarray, J_e: np.ndarray,
                       mu: float) -> dict:
    """The payload-rotation mode of the large-payload limit (R9), in closed form:
    ``lambda_star`` [rad^2/s^2 x payload multiplier], ``theta_star`` [rad] and ``count`` (1; 0
    when ``J`` = 0, the mass alone scaled: (R9) has no finite nonzero eigenvalue, case (a)).

    With T = [T_theta, T_e] (3 x 2, 3 x n_e; ``payload_jacobian``) and K = diag(0, K_ee), the
    joint rows of (R9) read T_theta^T D p = 0 (p = T phi*), so D p = n, the normal of range
    T_theta (its one-dimensional left null space); the elastic rows give q_e = lambda* K_ee^{-1}
    T_e^T n, and n^T p = n^T T_e q_e then gives

        lambda* = n^T D^{-1} n / (n^T T_e K_ee^{-1} T_e^T n),

    and theta* from T_theta theta = D^{-1} n - T_e q_e (consistent by the choice of lambda*).
    No eigensolver: an independent route to the limit the sweep tends to."""
    if J == 0.0:
        return {"lambda_star": None, "theta_star": None, "count": 0}
    Tt, Te = T[:, :2], T[:, 2:]
    U, _, _ = np.linalg.svd(Tt)
    nrm = U[:, 2]
    Dinv = np.diag([1.0 / m, 1.0 / m, 1.0 / J])
    g = Te.T @ nrm
    f = np.linalg.solve(K[2:, 2:], g)
    lam = float(nrm @ Dinv @ nrm / (g @ f))
    qe = lam * f
    th, *_ = np.linalg.lstsq(Tt, Dinv @ nrm - Te @ qe, rcond=None)
    b = J_theta @ th
    c = J_theta @ th + mu * J_e @ qe
    return {"lambda_star": lam, "theta_star": float(misalignment(b[:, None], c[:, None])[0]), "count": 1}
