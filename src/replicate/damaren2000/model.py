"""Pure dynamics of the three-disk torsional apparatus (Damaren 2000, Sec. 5).

Generalized coordinates q = [q_r, q_e1, q_e2] = [theta1, theta2 - theta1, theta3 - theta2],
input f = motor torque, so that eq. (1) M q'' + K q = B f holds with the matrices of
eq. (40). Outputs: rho_co = theta1, rho_nc = theta3 = [1 1 1] q, and
rho_mu = mu rho_nc + (1 - mu) rho_co (eq. 3 with C_r = 1, C_e = [1 1]).

Arrays in, arrays out; no I/O.
"""
from __future__ import annotations

import numpy as np

from replicate.damaren2000.params import Apparatus

__all__ = [
    "mass_matrix", "stiffness_matrix", "input_matrix", "damping_matrix", "C_r", "C_e",
    "output_rows", "natural_frequencies", "modes", "modal_residues", "mu_passive_limits",
    "state_space", "pd_gains", "tracking_loop", "pd_closed_loop", "discretize", "sampled_loop_matrix",
    "sampled_reference_input", "sampled_tracking_loop", "sampled_pd_closed_loop",
    "inertia_loop_polynomial", "inertia_loop_rate_limit", "low_mu_lower_bound", "zeros_undamped",
]

C_r = np.array([1.0])
C_e = np.array([1.0, 1.0])


def mass_matrix(a: Apparatus) -> np.ndarray:
    """M of eq. (40) [kg m^2]."""
    J1, J2, J3 = a.J1, a.J2, a.J3
    return np.array([[J1 + J2 + J3, J2 + J3, J3], [J2 + J3, J2 + J3, J3], [J3, J3, J3]])


def stiffness_matrix(a: Apparatus) -> np.ndarray:
    """K of eq. (40) [N m/rad]."""
    return np.diag([0.0, a.k1, a.k2])


def input_matrix() -> np.ndarray:
    """B of eq. (40)."""
    return np.array([[1.0], [0.0], [0.0]])


def output_rows(mu: float) -> dict:
    """Rows mapping q to rho_co, rho_nc and rho_mu."""
    co = np.array([1.0, 0.0, 0.0])
    nc = np.concatenate([C_r, C_e])
    return {"rho_co": co, "rho_nc": nc, "rho_mu": mu * nc + (1 - mu) * co}


def modes(a: Apparatus):
    """Unconstrained vibration frequencies omega_alpha [rad/s] and mass-normalized mode
    shapes q_alpha (eq. 4), flexible modes only, ascending."""
    from scipy.linalg import eigh

    w2, Q = eigh(stiffness_matrix(a), mass_matrix(a))
    idx = np.argsort(w2)[1:]  # drop the rigid mode (w = 0)
    Q = Q[:, idx]
    Q = Q * np.sign(Q[0, :])  # sign convention: q_r,alpha > 0
    return np.sqrt(np.clip(w2[idx], 0, None)), Q


def natural_frequencies(a: Apparatus) -> np.ndarray:
    """Flexible natural frequencies omega_alpha [rad/s]."""
    return modes(a)[0]


def damping_matrix(a: Apparatus, *, friction: bool = True, modal: bool = True) -> np.ndarray:
    """Viscous damping [N m s/rad]: friction b1 on disk 1 and b3 on disk 3 (in coordinates
    q), and modal damping zeta on the flexible modes (mass-normalized modes, so the rigid
    mode is untouched)."""
    T1 = np.array([1.0, 0.0, 0.0])  # theta1 = T1 q
    T3 = np.array([1.0, 1.0, 1.0])  # theta3 = T3 q
    D = np.zeros((3, 3))
    if friction:
        D = D + a.b1 * np.outer(T1, T1) + a.b3 * np.outer(T3, T3)
    if modal and a.zeta > 0:
        w, Q = modes(a)
        M = mass_matrix(a)
        # D_modal = M Q diag(2 zeta w) Q^T M (mass-normalized modes)
        D = D + M @ Q @ np.diag(2 * a.zeta * w) @ Q.T @ M
    return D


def modal_residues(a: Apparatus, mu: float) -> np.ndarray:
    """c_alpha b_alpha of eqs. (9)-(10) for each flexible mode (SISO)."""
    _, Q = modes(a)
    b = C_r @ Q[:1, :]
    c = b + mu * (C_e @ Q[1:, :])
    return (c * b).ravel()


def mu_passive_limits(a: Apparatus) -> np.ndarray:
    """For each flexible mode, the mu at which its residue c_alpha b_alpha changes sign:
    the mode is passive (residue >= 0) for mu below it (inf if it never changes sign)."""
    _, Q = modes(a)
    b = (C_r @ Q[:1, :]).ravel()
    e = (C_e @ Q[1:, :]).ravel()
    with np.errstate(divide="ignore"):
        lim = np.where(b * e < 0, -b / e, np.inf)
    return lim


def state_space(a: Apparatus, mu: float, *, friction: bool = True, modal: bool = True):
    """x = [q, q'] continuous-time model with input f and outputs [rho_mu, rho_nc, rho_co].

    ``friction`` includes b1, b3; ``modal`` includes the modal damping zeta.
    Returns A, B, C (C rows: rho_mu, rho_nc, rho_co, acting on x)."""
    M, K, B = mass_matrix(a), stiffness_matrix(a), input_matrix()
    D = damping_matrix(a, friction=friction, modal=modal)
    Minv = np.linalg.inv(M)
    A = np.block([[np.zeros((3, 3)), np.eye(3)], [-Minv @ K, -Minv @ D]])
    Bx = np.vstack([np.zeros((3, 1)), Minv @ B])
    rows = output_rows(mu)
    C = np.vstack([np.concatenate([rows[k], np.zeros(3)]) for k in ("rho_mu", "rho_nc", "rho_co")])
    return A, Bx, C


def pd_gains(Kd: float, Lambda: float, a_hat: float = 0.0):
    """Gains of eq. (41) linearized about a constant estimate a_hat (the adaptation term is
    second order in the error), written out on rho_mu and on the reference:

        f = a_hat (rho_d'' - Lambda rho~_mu') - Kd (rho~_mu' + Lambda rho~_mu)
          = -kv rho_mu' - kp rho_mu + g . [rho_d, rho_d', rho_d'']

    with rho~_mu = rho_mu - rho_d; a_hat = 0 is the PD law of Sec. 5.

    Parameters
    ----------
    Kd : float
        Derivative gain [N m s/rad].
    Lambda : float
        Filter gain of s_mu [1/s].
    a_hat : float
        Constant estimate of M_t [kg m^2].

    Returns
    -------
    kp : float
        Kd Lambda [N m/rad].
    kv : float
        Kd + a_hat Lambda [N m s/rad].
    g : numpy.ndarray
        (3,) reference gains [kp, kv, a_hat] on [rho_d, rho_d', rho_d''].
    """
    kp, kv = Kd * Lambda, Kd + a_hat * Lambda
    return kp, kv, np.array([kp, kv, a_hat])


def tracking_loop(a: Apparatus, mu: float, Kd: float, Lambda: float, a_hat: float = 0.0,
                  damped: bool = False):
    """Continuous-time closed loop of :func:`pd_gains`' law tracking rho_d.

    x' = A_cl x + G [rho_d, rho_d', rho_d''], theta3 = rho_nc = c_nc x, on x = [q, q'] of
    :func:`state_space` (no friction; ``damped`` includes the modal damping zeta).

    Parameters
    ----------
    a : Apparatus
        The apparatus (b1, b3 are not used).
    mu : float
        mu of the output rho_mu [-].
    Kd, Lambda, a_hat : float
        As in :func:`pd_gains` [N m s/rad], [1/s], [kg m^2].
    damped : bool
        Include the modal damping zeta.

    Returns
    -------
    A_cl : numpy.ndarray
        (6, 6) closed-loop matrix [1/s].
    G : numpy.ndarray
        (6, 3) reference input matrix.
    c_nc : numpy.ndarray
        (6,) row of the tip angle theta3 on x.
    """
    A, B, C = state_space(a, mu, friction=False, modal=damped)
    kp, kv, g = pd_gains(Kd, Lambda, a_hat)
    r = C[0, :3]
    A_cl = A - B @ np.concatenate([kp * r, kv * r])[None, :]
    return A_cl, B @ g[None, :], C[1]


def pd_closed_loop(a: Apparatus, mu: float, Kd: float, Lambda: float, a_hat: float = 0.0,
                   damped: bool = False) -> np.ndarray:
    """Continuous-time closed loop of f = -(Kd + a_hat Lambda) rho_mu' - Kd Lambda rho_mu.

    This is eq. (41) with rho_d = 0 linearized about a constant estimate a_hat (the
    adaptation term is second order in the state); a_hat = 0 is the PD law of Sec. 5.
    ``damped`` includes the modal damping zeta (never the friction). The A_cl of
    :func:`tracking_loop`.
    """
    return tracking_loop(a, mu, Kd, Lambda, a_hat, damped)[0]


def discretize(a: Apparatus, mu: float, Ts: float, *, damped: bool = False, friction: bool = False,
               current_loop_hz: float | None = None):
    """Zero-order-hold discretization of :func:`state_space` at Ts: exact for
    piecewise-constant torque. Returns Ad, Bd, C. Ad and Bd do not depend on mu.

    ``current_loop_hz``: the torque reaches the plant through a first-order lag of that
    bandwidth [Hz] (the PI current loop of Sec. 5), one more state after x = [q, q'];
    None applies the commanded torque exactly (the ideal torque loop of parameters.yaml).
    """
    from scipy.linalg import expm

    A, B, C = state_space(a, mu, friction=friction, modal=damped)
    if current_loop_hz is not None:
        wc = 2 * np.pi * current_loop_hz
        A = np.block([[A, B], [np.zeros((1, A.shape[0])), -wc * np.ones((1, 1))]])
        B = np.vstack([np.zeros((A.shape[0] - 1, 1)), [[wc]]])
        C = np.hstack([C, np.zeros((C.shape[0], 1))])
    n = A.shape[0]
    G = np.block([[A, B], [np.zeros((1, n + 1))]]) * Ts
    # entries below eps of the largest are the roundoff of exact zeros (the modal damping of the
    # rigid mode): flushed, since expm's squaring turns them into subnormals (30x slower)
    G[np.abs(G) < np.finfo(float).eps * np.abs(G).max()] = 0.0
    E = expm(G)
    return E[:n, :n], E[:n, n:], C


def sampled_loop_matrix(Ad, Bd, r, kp: float, kv: float, Ts: float, delay: int = 0) -> np.ndarray:
    """Closed-loop transition matrix of f[k] = -kp rho[k] - kv (rho[k] - rho[k-1]) / Ts with
    rho = r x, ``delay`` samples of computation, state z = [x, rho[k-1], f[k-1..k-delay]]."""
    n = Ad.shape[0]
    Fx = -(kp + kv / Ts) * r
    Fp = kv / Ts
    N = n + 1 + delay
    Z = np.zeros((N, N))
    if delay == 0:
        Z[:n, :n] = Ad + Bd @ Fx[None, :]
        Z[:n, n] = Bd[:, 0] * Fp
    else:
        Z[:n, :n] = Ad
        Z[:n, n + delay] = Bd[:, 0]  # the oldest command acts now
        Z[n + 1, :n] = Fx
        Z[n + 1, n] = Fp
        for j in range(1, delay):
            Z[n + 1 + j, n + j] = 1.0
    Z[n, :n] = r  # rho[k] becomes rho[k-1]
    return Z


def sampled_reference_input(Bd, g, delay: int = 0) -> np.ndarray:
    """Input matrix G of the reference in z[k+1] = Z z[k] + G R[k] for the state z of
    :func:`sampled_loop_matrix`, when the command is f[k] = (feedback) + g . R[k].

    Parameters
    ----------
    Bd : numpy.ndarray
        (n, 1) ZOH input matrix of the plant.
    g : numpy.ndarray
        (m,) gains on the reference R[k] (:func:`pd_gains`: [kp, kv, a_hat]).
    delay : int
        Samples of computation [-]: with a delay the command enters the first delay state.

    Returns
    -------
    numpy.ndarray
        (n + 1 + delay, m) G.
    """
    n = Bd.shape[0]
    G = np.zeros((n + 1 + delay, g.size))
    if delay == 0:
        G[:n] = Bd @ g[None, :]
    else:
        G[n + 1] = g
    return G


def sampled_tracking_loop(a: Apparatus, mu: float, Kd: float, Lambda: float, Ts: float,
                          a_hat: float = 0.0, delay: int = 0, damped: bool = False):
    """Discrete closed loop of the sampled law of Sec. 5 tracking rho_d.

    Plant under zero-order hold at Ts (:func:`discretize`, no friction), rate by simple
    differencing rho_mu'[k] ~ (rho_mu[k] - rho_mu[k-1]) / Ts, the law of :func:`pd_gains`
    and ``delay`` samples of computation (:func:`sampled_loop_matrix`):
    z[k+1] = Z z[k] + G R[k], R[k] = [rho_d, rho_d', rho_d''](k Ts), theta3[k] = c z[k].

    Parameters
    ----------
    a, mu, Kd, Lambda, a_hat, damped
        As in :func:`tracking_loop`.
    Ts : float
        Sample period [s].
    delay : int
        Samples of computation [-].

    Returns
    -------
    Z : numpy.ndarray
        (7 + delay, 7 + delay) transition matrix.
    G : numpy.ndarray
        (7 + delay, 3) reference input matrix (:func:`sampled_reference_input`).
    c : numpy.ndarray
        (7 + delay,) row of the tip angle theta3 on z.
    """
    Ad, Bd, C = discretize(a, mu, Ts, damped=damped)
    kp, kv, g = pd_gains(Kd, Lambda, a_hat)
    Z = sampled_loop_matrix(Ad, Bd, C[0], kp, kv, Ts, delay)
    c = np.zeros(Z.shape[0])
    c[:C.shape[1]] = C[1]
    return Z, sampled_reference_input(Bd, g, delay), c


def sampled_pd_closed_loop(a: Apparatus, mu: float, Kd: float, Lambda: float, Ts: float,
                           a_hat: float = 0.0, delay: int = 0, damped: bool = False) -> np.ndarray:
    """Discrete closed loop of the sampled law of Sec. 5: plant under zero-order hold at
    Ts (exact discretization), rate by simple differencing
    rho_mu'[k] ~ (rho_mu[k] - rho_mu[k-1]) / Ts, f = -(Kd + a_hat Lambda) rho_mu' - Kd Lambda
    rho_mu (eq. 41 with rho_d = 0 linearized about a_hat), and ``delay`` samples of
    computation. ``damped`` includes the modal damping zeta (never the friction). The Z of
    :func:`sampled_tracking_loop`.
    """
    return sampled_tracking_loop(a, mu, Kd, Lambda, Ts, a_hat, delay, damped)[0]


def inertia_loop_polynomial(B: float, r: float, delay: int = 0) -> np.ndarray:
    """Characteristic polynomial (coefficients, highest power first) of a free inertia J under
    zero-order hold at Ts with the sampled law of :func:`sampled_loop_matrix` on g theta:

        z^(d+1) (z - 1)^2 + (z + 1) ((A + B) z - B) = 0,

    with B = g kv Ts / (2 J), A = g kp Ts^2 / (2 J) = r B, r = kp Ts / kv and d = ``delay``
    (from 1 + g z^-d P(z) C(z) = 0, P(z) = Ts^2 (z + 1) / (2 J (z - 1)^2), C(z) = kp + kv (z - 1) /
    (Ts z)). It is the collocated loop at low mu: above the first mode disk 1 (J1) moves
    against springs much softer than J1 w^2 at the loop's frequency, and theta3 hardly
    moves, so rho_mu ~ (1 - mu) theta1 on a free J1 (g = 1 - mu)."""
    A = r * B
    p = np.zeros(delay + 4)
    p[:3] = [1.0, -2.0, 1.0]  # z^(d+1) (z - 1)^2
    p[-3:] += [A + B, A, -B]  # (z + 1) ((A + B) z - B)
    return p


def inertia_loop_rate_limit(r: float, delay: int = 0) -> float:
    """The largest B = g kv Ts / (2 J) for which :func:`inertia_loop_polynomial` is stable.

    With no delay it is the closed form of Jury's test on the cubic z^3 + (A + B - 2) z^2 +
    (1 + A) z - B: P(1) = 2A > 0 always, |B| < 1, and 1 - B^2 > (1 - B)^2 + A (1 + B), i.e.
    B < (2 - r) / (2 + r). With a delay the threshold is found by bisection on the roots (for
    r -> 0 and one sample it is sqrt(2) - 1, from the cubic z^3 - z^2 + B z + B)."""
    if delay == 0:
        return (2.0 - r) / (2.0 + r)

    def stable(B):
        return float(np.max(np.abs(np.roots(inertia_loop_polynomial(B, r, delay))))) < 1.0

    lo, hi = 1e-6, 1.0
    if not stable(lo) or stable(hi):
        raise ValueError(f"no stability threshold of B in ({lo}, {hi}) for r = {r}, delay = {delay}")
    while hi - lo > 1e-10:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if stable(mid) else (lo, mid)
    return 0.5 * (lo + hi)


def low_mu_lower_bound(J1: float, kp: float, kv: float, Ts: float, delay: int = 0):
    """The closed-form lower end of the stable mu interval of the collocated sampled loop:
    with g = 1 - mu the loop on a free J1 (:func:`inertia_loop_polynomial`) is stable while
    (1 - mu) B0 < B_max, B0 = kv Ts / (2 J1), B_max = :func:`inertia_loop_rate_limit`, so
    mu_lower = 1 - B_max / B0; None when B0 <= B_max (stable down to mu = 0). kv is the rate
    gain: Kd + a_hat Lambda (a_hat = M_t, converged) or Kd (a_hat = 0)."""
    B0 = kv * Ts / (2.0 * J1)
    Bmax = inertia_loop_rate_limit(kp * Ts / kv, delay)
    return None if B0 <= Bmax else float(1.0 - Bmax / B0)


def zeros_undamped(a: Apparatus, mu: float) -> np.ndarray:
    """Transmission zeros [rad/s] of the undamped G(s) = rho_mu(s) / f(s) (eqs. 9-10, full M
    of eq. 40), from its modal expansion G = r_0 / s^2 + sum_alpha c_alpha b_alpha / (s^2 +
    omega_alpha^2): with lambda = s^2 the numerator r_0 (lambda + w1^2)(lambda + w2^2) +
    r_1 lambda (lambda + w2^2) + r_2 lambda (lambda + w1^2) is a quadratic in lambda; a
    negative real lambda gives a pair of imaginary zeros, a positive one a pair +-sqrt(lambda)
    with one zero in the right half plane (non-minimum phase)."""
    w, _ = modes(a)
    r0 = 1.0 / a.M_t  # rigid mode q = [1, 0, 0] / sqrt(M_t): rho_mu and f both see 1 / sqrt(M_t)
    r1, r2 = modal_residues(a, mu)
    w1, w2 = w ** 2
    quad = r0 * np.array([1.0, w1 + w2, w1 * w2]) + r1 * np.array([1.0, w2, 0.0]) + r2 * np.array([1.0, w1, 0.0])
    lam = np.roots(quad).astype(complex)
    return np.concatenate([np.sqrt(lam), -np.sqrt(lam)])
