"""Nonlinear tracking of the quintic slew (eq. 3) by feedforward + Kp + SPR feedback
(Forbes & Damaren 2011, Sec. 3.1), integrated by LSODA (``scipy.integrate.odeint``, the
default) or a ``scipy.integrate.solve_ivp`` method.

Control law (Sec. 3.1)::

    tau    = tau_ff + tau_fb
    tau_ff = M_thth(theta_d, 0) theta_d'' - f_non,theta(theta_d, 0, theta_d', 0)
    tau_fb = -J_theta^T [Kp (rho_mu - rho_d) + G (rho_mu' - rho_d')]

with ``rho_mu = mu rho_{mu=1} + (1 - mu) F_r(theta)`` (the approximation of Sec. 3.1),
``rho_mu' = J_theta theta' + mu J_e q_e'`` (eq. 2), ``rho_d = F_r(theta_d)``, ``Kp`` [N/m]
(2 x 2) and ``G`` the SPR controller ``x_c' = Ac x_c + Bc (rho_mu' - rho_d')``, output
``Cc x_c`` (a :class:`~replicate.core.lti.System` ``{Ac, Bc, Cc}``).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from replicate.core.lti import System
from replicate.forbes2011.twolink import model as mdl
from replicate.forbes2011.twolink.fast_dynamics import FastDynamics

__all__ = ["quintic", "simulate", "closed_loop_rhs", "SimResult", "energy_drift", "rigid_coefficients",
           "feedforward"]


def quintic(t, ta: float, tb: float, theta_a, theta_b):
    """Desired joint trajectory of eq. (3) and its first two derivatives [rad, rad/s, rad/s^2]."""
    T = tb - ta
    s = np.clip((np.asarray(t, dtype=float) - ta) / T, 0.0, 1.0)
    p = 10 * s**3 - 15 * s**4 + 6 * s**5
    dp = (30 * s**2 - 60 * s**3 + 30 * s**4) / T
    ddp = (60 * s - 180 * s**2 + 120 * s**3) / T**2
    d = np.asarray(theta_b, dtype=float) - np.asarray(theta_a, dtype=float)
    return np.asarray(theta_a, dtype=float) + np.multiply.outer(p, d), np.multiply.outer(dp, d), np.multiply.outer(ddp, d)


@dataclass(frozen=True)
class SimResult:
    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    xc: np.ndarray
    tau: np.ndarray
    tau_ff: np.ndarray
    rho: np.ndarray
    rho_dot: np.ndarray
    rho_d: np.ndarray
    rho_d_dot: np.ndarray
    rho_mu: np.ndarray
    theta_d: np.ndarray
    nfev: int
    success: bool
    message: str


def _rigid_jacobian(arm, th):
    t1, t12 = th[0], th[0] + th[1]
    return np.array([[-arm.L1 * np.sin(t1) - arm.L2 * np.sin(t12), -arm.L2 * np.sin(t12)],
                     [arm.L1 * np.cos(t1) + arm.L2 * np.cos(t12), arm.L2 * np.cos(t12)]])


def rigid_coefficients(arm):
    """``(alpha, beta, delta)`` of the rigid (q_e = 0) joint inertia
    ``M_thth = [[alpha + 2 beta cos th2, delta + beta cos th2], [delta + beta cos th2, delta]]``
    [kg m^2], read off the flexible model's mass matrix at th2 = pi/2 and 0."""
    q = np.zeros(arm.nq)
    q[1] = np.pi / 2
    Mh = mdl.mass_matrix(arm, q)
    q[1] = 0.0
    M0 = mdl.mass_matrix(arm, q)
    return float(Mh[0, 0]), float(0.5 * (M0[0, 0] - Mh[0, 0])), float(Mh[1, 1])


def feedforward(coef, thd, thd_dot, thd_ddot):
    """Rigid inverse dynamics tau_ff = M_thth(theta_d, 0) theta_d'' - f_non,theta (Sec. 3.1) [N m],
    with ``f_non,theta = beta sin th2 [2 th1' th2' + th2'^2, -th1'^2]``."""
    al, be, de = coef
    c2, s2 = np.cos(thd[1]), np.sin(thd[1])
    M = np.array([[al + 2 * be * c2, de + be * c2], [de + be * c2, de]])
    f = be * s2 * np.array([2 * thd_dot[0] * thd_dot[1] + thd_dot[1] ** 2, -thd_dot[0] ** 2])
    return M @ thd_ddot - f


def closed_loop_rhs(arm, Kp, G: System, *, mu: float, theta_a, theta_b, ta: float, tb: float,
                    feedback: bool = True, feedforward: bool = True):
    """The closed loop of the module docstring as ``(rhs, parts)``.

    ``rhs(t, X)`` is X' for the state ``X = [q, q', x_c]``: ``q'' = M^-1 (f_non - K q + B_hat
    tau)``, ``x_c' = Ac x_c + Bc (rho_mu' - rho_d')``. ``parts(t, X)`` returns ``(M, F, tau,
    tau_ff, y, CAx, rho, rho_mu, rho_mu', rho_d, rho_d', theta_d)`` with ``F = f_non - K q +
    B_hat tau`` [N m, N], ``y = rho_mu' - rho_d'`` [m/s] and ``CAx = [Cc x_c; Ac x_c]``
    (pairs of floats for the 2-vectors).

    The integrator calls ``rhs`` ~1e4 times per simulated second (twolink.yaml 'integrator'),
    so it is written for the per-call cost: the arm through :meth:`FastDynamics.terms` (three
    small matrix products), everything else in scalar arithmetic, the mass matrix solved by
    LAPACK's Cholesky ``dposv`` (M is symmetric positive definite). Tests check it against
    :func:`model.dynamics`, :func:`model.tip` and :func:`feedforward`.
    """
    from scipy.linalg.lapack import dposv

    nq = arm.nq
    Kp, Ac, Bc, Cc = np.asarray(Kp, dtype=float), G.A, G.B, G.C
    CcAc = np.vstack([Cc, Ac])  # one product gives Cc x_c (the feedback) and Ac x_c
    (k00, k01), (k10, k11) = Kp.tolist()

    terms = FastDynamics(arm).terms
    al, be, de = rigid_coefficients(arm)
    tha, thb = np.asarray(theta_a, dtype=float), np.asarray(theta_b, dtype=float)
    dth = thb - tha
    T = tb - ta
    L1, L2 = arm.L1, arm.L2
    a0, a1 = float(tha[0]), float(tha[1])
    d0, d1 = float(dth[0]), float(dth[1])
    n2q = 2 * nq

    def desired(t):
        """theta_d, theta_d', rho_d, rho_d' and tau_ff at t, in scalar arithmetic (eq. 3,
        F_r, the rigid inverse dynamics of feedforward())."""
        s = min(max((t - ta) / T, 0.0), 1.0)
        p = 10 * s**3 - 15 * s**4 + 6 * s**5
        dp = (30 * s**2 - 60 * s**3 + 30 * s**4) / T
        ddp = (60 * s - 180 * s**2 + 120 * s**3) / T**2
        t0, t1 = a0 + p * d0, a1 + p * d1
        w0, w1 = dp * d0, dp * d1
        z0, z1 = ddp * d0, ddp * d1
        c1, s1 = math.cos(t0), math.sin(t0)
        c12, s12 = math.cos(t0 + t1), math.sin(t0 + t1)
        r_d = (L1 * c1 + L2 * c12, L1 * s1 + L2 * s12)
        v_d = ((-L1 * s1 - L2 * s12) * w0 - L2 * s12 * w1, (L1 * c1 + L2 * c12) * w0 + L2 * c12 * w1)
        c2, s2 = math.cos(t1), math.sin(t1)
        m12 = de + be * c2
        tff = ((al + 2 * be * c2) * z0 + m12 * z1 - be * s2 * (2 * w0 * w1 + w1 * w1),
               m12 * z0 + de * z1 + be * s2 * w0 * w0)
        return (t0, t1), r_d, v_d, tff

    def parts(t, X):
        thd, r_d, v_d, tff = desired(t)
        M, F, rho, r_F, (J00, J01, J10, J11), rmd = terms(X[:n2q], mu)
        rm = (mu * rho[0] + (1 - mu) * r_F[0], mu * rho[1] + (1 - mu) * r_F[1])
        CAx = CcAc @ X[n2q:]
        if feedback:
            # tau_fb = -J_theta^T [Kp (rho_mu - rho_d) + Cc x_c]
            e0, e1 = rm[0] - r_d[0], rm[1] - r_d[1]
            u0 = k00 * e0 + k01 * e1 + float(CAx[0])
            u1 = k10 * e0 + k11 * e1 + float(CAx[1])
            f0, f1 = tff if feedforward else (0.0, 0.0)
            tau = (f0 - (J00 * u0 + J10 * u1), f1 - (J01 * u0 + J11 * u1))
        else:
            tau = tff if feedforward else (0.0, 0.0)
        F[0] += tau[0]
        F[1] += tau[1]
        y = (rmd[0] - v_d[0], rmd[1] - v_d[1])
        return M, F, tau, tff, y, CAx, rho, rm, rmd, r_d, v_d, thd

    def rhs(t, X):
        M, F, _, _, y, CAx, *_ = parts(t, X)
        _, qdd, info = dposv(M, F)
        if info:
            qdd = np.linalg.solve(M, F)  # not positive definite: LU, or LinAlgError with the reason
        return np.concatenate((X[nq:n2q], qdd, CAx[2:] + Bc @ y))

    return rhs, parts


def simulate(arm, Kp, G: System, *, mu: float, theta_a, theta_b, ta: float, tb: float, horizon: float,
             method: str = "LSODA", rtol: float = 1e-6, atol: float = 1e-8, n_out: int = 601,
             feedback: bool = True, feedforward: bool = True, jac=None) -> SimResult:
    """Integrate the closed loop (:func:`closed_loop_rhs`) from rest at theta_a (q_e = 0,
    x_c = 0) over [0, horizon] [s]; ``jac``: a constant Jacobian for the implicit methods."""
    from scipy.integrate import solve_ivp

    nq, nc = arm.nq, G.n_states
    n2q = 2 * nq
    rhs, parts = closed_loop_rhs(arm, Kp, G, mu=mu, theta_a=theta_a, theta_b=theta_b, ta=ta, tb=tb,
                                 feedback=feedback, feedforward=feedforward)
    X0 = np.zeros(2 * nq + nc)
    X0[:2] = theta_a
    t_eval = np.linspace(0.0, horizon, n_out)
    if jac is None or method in ("RK45", "RK23", "DOP853"):
        kw = {}
    else:
        J_const = np.asarray(jac, dtype=float)
        kw = {"jac": lambda t, X: J_const}
    if method == "LSODA":
        sol = _lsoda(rhs, X0, t_eval, rtol, atol, kw.get("jac"))
    else:
        sol = solve_ivp(rhs, (0.0, horizon), X0, method=method, t_eval=t_eval, rtol=rtol, atol=atol, **kw)
    n = sol.t.size
    keys = ("tau", "tau_ff", "rho", "rho_dot", "rho_d", "rho_d_dot", "rho_mu", "theta_d")
    out = {k: np.zeros((n, 2)) for k in keys}
    fast = FastDynamics(arm)
    for i in range(n):
        X = sol.y[:, i]
        _, _, tau, tau_ff, _, _, rho, rho_mu, _, rho_d, rho_d_dot, thd = parts(sol.t[i], X)
        rho_dot = fast.tip_and_jacobian(X[:nq])[1] @ X[nq:n2q]
        for k, v in zip(keys, (tau, tau_ff, rho, rho_dot, rho_d, rho_d_dot, rho_mu, thd)):
            out[k][i] = v
    Y = sol.y.T
    return SimResult(t=sol.t, q=Y[:, :nq], qd=Y[:, nq:2 * nq], xc=Y[:, 2 * nq:], nfev=int(sol.nfev),
                     success=bool(sol.success) and n == n_out, message=str(sol.message), **out)


def _lsoda(rhs, X0, t_eval, rtol, atol, jac):
    """LSODA through ``scipy.integrate.odeint`` (the same ODEPACK solver as ``solve_ivp(method=
    "LSODA")``, without its per-step Python loop): ~15 % less wall time on the two-link slews.
    Its internal steps differ (dense output against t_eval), so the tip positions move by up to
    8e-8 m against the ``solve_ivp`` path: the size of the rtol = 1e-5 integration error itself
    (1e-7 m against an rtol = 1e-9 run, twolink.yaml 'integrator'). Returns a ``solve_ivp``-like result."""
    from types import SimpleNamespace

    from scipy.integrate import odeint

    # tfirst: odeint calls rhs(t, X) itself (no wrapper per call); it counts the calls (nfe)
    Y, info = odeint(rhs, X0, t_eval, Dfun=jac, rtol=rtol, atol=atol, full_output=True, mxstep=10 ** 6,
                     tfirst=True)
    ok = info["message"].startswith("Integration successful")
    nfev = int(np.max(info["nfe"])) if len(info["nfe"]) else 0
    return SimpleNamespace(t=np.asarray(t_eval), y=Y.T, nfev=nfev, success=ok, message=str(info["message"]))


def energy_drift(arm, q0, qd0, horizon: float, *, method="LSODA", rtol=1e-6, atol=1e-8, n_out=201):
    """Unforced, undamped motion from (q0, qd0): time, total energy T + V [J] and nfev."""
    from scipy.integrate import solve_ivp

    nq = arm.nq
    fast = FastDynamics(arm)
    K = arm.K

    def rhs(t, X):
        q, qd = X[:nq], X[nq:]
        M, f = fast.mass_and_fnon(q, qd)
        return np.concatenate([qd, np.linalg.solve(M, f - K @ q)])

    sol = solve_ivp(rhs, (0.0, horizon), np.concatenate([q0, qd0]), method=method, rtol=rtol, atol=atol,
                    t_eval=np.linspace(0.0, horizon, n_out))
    E = np.array([mdl.kinetic_energy(arm, y[:nq], y[nq:]) + mdl.potential_energy(arm, y[:nq]) for y in sol.y.T])
    return sol.t, E, int(sol.nfev), bool(sol.success)
