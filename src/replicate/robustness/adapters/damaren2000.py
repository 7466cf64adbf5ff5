"""Damaren 2000 controllers for the robustness sweep: the PD law and the adaptive law
(41) linearized about its converged estimate, in continuous time and as sampled (Sec. 5).

Plant: the three-disk apparatus of eq. (40) (:mod:`replicate.damaren2000.model`) with
inertias J1, J2, J3 [kg m^2], wire stiffnesses k1, k2 [N m/rad] and modal damping zeta
[-] (no friction: the wires' damping is the perturbed quantity). Control of
rho_mu = mu rho_nc + (1 - mu) rho_co (eq. 3) toward the quintic rho_d of Sec. 5::

    f = a_hat (rho_d'' - Lambda (rho_mu' - rho_d')) - Kd s_mu,
    s_mu = (rho_mu' - rho_d') + Lambda (rho_mu - rho_d)

with a_hat = 0 (PD law, Fig. 4) or a_hat = M_t of the sampled plant (law (41) with
W = rho_d'' linearized about the estimate the adaptation converges to; the adaptation
term itself is second order about that equilibrium). The sampled loops hold f for Ts
(zero-order hold, exact discretization) and difference rho_mu for its rate, as the
experiment did (Sec. 5), with the computational delay of ``parameters.yaml``.

Cost ``tip_rms`` [rad]: the RMS of the tip tracking error theta3 - rho_d over one period
0 <= t < 2T of the maneuver from rest (continuous: the exact integral, through the
quintic's exosystem and Van Loan's formula; sampled: the samples k Ts).
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from replicate.params import ParameterError
from replicate.robustness.adapters import Evaluation

__all__ = ["PARAMETERS", "DATA", "COST", "COST_UNIT", "Context", "check_settings", "setup", "nominal", "apparatus",
           "continuous_loop", "sampled_loop", "tip_rms_continuous", "tip_rms_sampled", "evaluate",
           "quintic_reference"]

PARAMETERS = ("J1", "J2", "J3", "k1", "k2", "zeta")
DATA = ("damaren2000/parameters.yaml",)
COST = "tip_rms"
COST_UNIT = "rad"
_SETTINGS = {"law": ("pd", "adaptive"), "sampled": (True, False)}


@dataclass(frozen=True)
class Context:
    """Nominal plant and the fixed controller: gains Kd [N m s/rad], Lambda [1/s], Ts [s],
    delay [samples], mu [-], maneuver amplitude [rad] and half-period T [s]."""

    nominal: dict
    law: str
    sampled: bool
    mu: float
    Kd: float
    Lambda: float
    Ts: float
    delay: int
    amplitude: float
    T: float


def check_settings(settings: dict) -> None:
    """``law`` in {pd, adaptive}, ``sampled`` bool, ``mu`` in (0, 1]."""
    allowed = ("law", "sampled", "mu")
    for key in settings:
        if key not in allowed:
            raise ParameterError(f"unknown key '{key}' (allowed: {', '.join(allowed)})")
    for key, choices in _SETTINGS.items():
        if settings.get(key) not in choices or type(settings.get(key)) is not type(choices[0]):
            raise ParameterError(f"'{key}' must be one of {choices}, got {settings.get(key)!r}")
    mu = settings.get("mu")
    if isinstance(mu, bool) or not isinstance(mu, (int, float)) or not 0 < mu <= 1:
        raise ParameterError(f"'mu' must be a number in (0, 1], got {mu!r}")


def setup(data_root, settings: dict, results_root=None) -> Context:
    """Nominal parameters from ``data_root/damaren2000/parameters.yaml``."""
    check_settings(settings)
    p = _load(str(Path(data_root) / "damaren2000"))
    a, c = p.apparatus, p.controller
    nominal = {"J1": a.J1, "J2": a.J2, "J3": a.J3, "k1": a.k1, "k2": a.k2, "zeta": a.zeta}
    return Context(nominal=nominal, law=settings["law"], sampled=settings["sampled"], mu=float(settings["mu"]),
                   Kd=c.Kd, Lambda=c.Lambda, Ts=c.Ts, delay=c.delay_samples, amplitude=p.trajectory.amplitude,
                   T=p.trajectory.T)


@functools.lru_cache(maxsize=4)
def _load(data_dir: str):
    from replicate.damaren2000 import params as dparams

    return dparams.load(Path(data_dir))


def nominal(ctx: Context) -> dict:
    return dict(ctx.nominal)


def apparatus(plant: dict):
    """The :class:`~replicate.damaren2000.params.Apparatus` of a parameter dict (no friction)."""
    from replicate.damaren2000.params import Apparatus

    return Apparatus(J1=plant["J1"], J2=plant["J2"], J3=plant["J3"], k1=plant["k1"], k2=plant["k2"],
                     b1=0.0, b3=0.0, zeta=plant["zeta"])


def _plant(a):
    """x = [q, q'] model of eq. (40) with modal damping: A, B (input f)."""
    from replicate.damaren2000 import model

    M, K, B = model.mass_matrix(a), model.stiffness_matrix(a), model.input_matrix()
    D = model.damping_matrix(a)  # b1 = b3 = 0: modal damping only
    Minv = np.linalg.inv(M)
    A = np.block([[np.zeros((3, 3)), np.eye(3)], [-Minv @ K, -Minv @ D]])
    return A, np.vstack([np.zeros((3, 1)), Minv @ B])


def _gains(ctx: Context, a):
    """kp = Kd Lambda, kv = Kd + a_hat Lambda, and g on [rho_d, rho_d', rho_d'']."""
    a_hat = a.M_t if ctx.law == "adaptive" else 0.0
    kp, kv = ctx.Kd * ctx.Lambda, ctx.Kd + a_hat * ctx.Lambda
    return kp, kv, np.array([kp, kv, a_hat])


def _rows(mu: float):
    from replicate.damaren2000 import model

    rows = model.output_rows(mu)
    return rows["rho_mu"], rows["rho_nc"]


def continuous_loop(ctx: Context, a):
    """Closed loop x' = A_cl x + G [rho_d, rho_d', rho_d'']; returns A_cl, G and the tip
    row c_nc (theta3 = c_nc x)."""
    A, B = _plant(a)
    r, nc = _rows(ctx.mu)
    kp, kv, g = _gains(ctx, a)
    A_cl = A - B @ np.concatenate([kp * r, kv * r])[None, :]
    return A_cl, B @ g[None, :], np.concatenate([nc, np.zeros(3)])


def sampled_loop(ctx: Context, a):
    """Sampled closed loop z[k+1] = Z z[k] + G R[k], R[k] = [rho_d, rho_d', rho_d''](k Ts):
    ZOH plant at Ts, rho_mu'[k] ~ (rho_mu[k] - rho_mu[k-1]) / Ts, ``delay`` samples.

    State z = [x, rho_mu[k-1], f[k-1], ..., f[k-delay]]; returns Z, G and the tip row on z.
    """
    from scipy.linalg import expm

    A, B = _plant(a)
    n = A.shape[0]
    E = expm(np.block([[A, B], [np.zeros((1, n + 1))]]) * ctx.Ts)
    Ad, Bd = E[:n, :n], E[:n, n:]
    r, nc = _rows(ctx.mu)
    r = np.concatenate([r, np.zeros(3)])
    kp, kv, g = _gains(ctx, a)
    Fx, Fp = -(kp + kv / ctx.Ts) * r, kv / ctx.Ts  # f_cmd = Fx x + Fp p + g R
    d = ctx.delay
    N = n + 1 + d
    Z, G = np.zeros((N, N)), np.zeros((N, 3))
    if d == 0:
        Z[:n, :n] = Ad + Bd @ Fx[None, :]
        Z[:n, n] = Bd[:, 0] * Fp
        G[:n] = Bd @ g[None, :]
    else:
        Z[:n, :n] = Ad
        Z[:n, n + d] = Bd[:, 0]  # the oldest command acts now
        Z[n + 1, :n], Z[n + 1, n] = Fx, Fp
        G[n + 1] = g
        for j in range(1, d):
            Z[n + 1 + j, n + j] = 1.0
    Z[n, :n] = r  # p[k+1] = rho_mu[k]
    c = np.zeros(N)
    c[:3] = nc
    return Z, G, c


def quintic_reference(t, T: float, amplitude: float):
    """rho_d, rho_d', rho_d'' of Sec. 5: quintic 0 -> amplitude in T, back in T, period 2T."""
    t = np.asarray(t, dtype=float)
    ph = np.mod(t, 2 * T)
    up = ph < T
    tau = np.where(up, ph, ph - T) / T
    p = amplitude * (10 * tau**3 - 15 * tau**4 + 6 * tau**5)
    v = amplitude / T * (30 * tau**2 - 60 * tau**3 + 30 * tau**4)
    acc = amplitude / T**2 * (60 * tau - 180 * tau**2 + 120 * tau**3)
    return np.where(up, p, amplitude - p), np.where(up, v, -v), np.where(up, acc, -acc)


def _gramian(F, Q, T: float):
    """exp(F T) and W = int_0^T exp(F^T t) Q exp(F t) dt.

    Van Loan's block exponential on a step h = T / 2^s short enough that the exponential
    is well conditioned (||F h||_1 <= 1/2: over the whole T, exp(-F^T T) would overflow
    for the fast modes of this plant), then s doublings W(2h) = W(h) + Phi^T W(h) Phi.
    """
    from scipy.linalg import expm

    m = F.shape[0]
    s = max(0, int(math.ceil(math.log2(max(np.linalg.norm(F, 1) * T / 0.5, 1.0)))))
    step = T / 2**s
    Em = expm(np.block([[-F.T, Q], [np.zeros((m, m)), F]]) * step)
    Phi = Em[m:, m:]
    W = Phi.T @ Em[:m, m:]
    for _ in range(s):
        W = W + Phi.T @ W @ Phi
        W = 0.5 * (W + W.T)
        Phi = Phi @ Phi
    return Phi, W


def tip_rms_continuous(A_cl, G, c_nc, T: float, amplitude: float) -> float:
    """Exact RMS of theta3 - rho_d over [0, 2T) from rest [rad].

    The quintic is the output of the exosystem w' = S w, w = (rho_d, ..., rho_d^(5)),
    restarted at T for the return leg; with z = [x, w] and e = h z, each leg contributes
    z0^T W z0, W = int_0^T exp(F^T t) h^T h exp(F t) dt from one matrix exponential
    (Van Loan 1978; see :func:`_gramian`).
    """
    n = A_cl.shape[0]
    S = np.diag(np.ones(5), 1)
    F = np.block([[A_cl, np.hstack([G, np.zeros((n, 3))])], [np.zeros((6, n)), S]])
    h = np.concatenate([c_nc, [-1.0], np.zeros(5)])
    Phi, W = _gramian(F, np.outer(h, h), T)
    A_, T3, T4, T5 = amplitude, amplitude / T**3, amplitude / T**4, amplitude / T**5
    w_up = np.array([0.0, 0.0, 0.0, 60 * T3, -360 * T4, 720 * T5])
    w_down = np.array([A_, 0.0, 0.0, -60 * T3, 360 * T4, -720 * T5])
    z0 = np.concatenate([np.zeros(n), w_up])
    zT = Phi @ z0
    z1 = np.concatenate([zT[:n], w_down])
    J = float(z0 @ W @ z0 + z1 @ W @ z1)
    return math.sqrt(max(J, 0.0) / (2 * T))


def tip_rms_sampled(Z, G, c, Ts: float, T: float, amplitude: float) -> float:
    """RMS of theta3 - rho_d over the samples k Ts in [0, 2T) from rest [rad]."""
    k = np.arange(int(math.ceil(2 * T / Ts - 1e-9)))
    R = np.column_stack(quintic_reference(k * Ts, T, amplitude))
    GR = R @ G.T
    z = np.zeros(Z.shape[0])
    tip = np.empty(k.size)
    for i in range(k.size):
        tip[i] = c @ z
        z = Z @ z + GR[i]
    e = tip - R[:, 0]
    return float(np.sqrt(np.mean(e**2)))


def evaluate(ctx: Context, plant: dict) -> Evaluation:
    """alpha [1/s] and tip_rms [rad] (None when unstable) of one sampled plant."""
    a = apparatus(plant)
    if ctx.sampled:
        Z, G, c = sampled_loop(ctx, a)
        with np.errstate(divide="ignore"):
            alpha = float(np.max(np.log(np.abs(np.linalg.eigvals(Z))))) / ctx.Ts
        cost = tip_rms_sampled(Z, G, c, ctx.Ts, ctx.T, ctx.amplitude) if alpha < 0 else None
    else:
        A_cl, G, c = continuous_loop(ctx, a)
        alpha = float(np.max(np.linalg.eigvals(A_cl).real))
        cost = tip_rms_continuous(A_cl, G, c, ctx.T, ctx.amplitude) if alpha < 0 else None
    return Evaluation(alpha=alpha, cost=cost)
