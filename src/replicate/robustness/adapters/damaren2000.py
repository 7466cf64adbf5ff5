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

The plant, the law and the trajectory are the paper's own, not copies: the closed loops are
:func:`replicate.damaren2000.model.tracking_loop` and
:func:`~replicate.damaren2000.model.sampled_tracking_loop` of the perturbed
:class:`~replicate.damaren2000.params.Apparatus` (:func:`apparatus`), and rho_d is
:func:`replicate.core.trajectories.periodic_quintic`, the reference of
:mod:`replicate.damaren2000.tracking`. What is the adapter's own is the cost.
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from replicate.params import ParameterError
from replicate.robustness.adapters import Evaluation

if TYPE_CHECKING:
    from replicate.damaren2000.params import Apparatus, Controller, Trajectory

__all__ = ["PARAMETERS", "DATA", "COST", "COST_UNIT", "Context", "check_settings", "setup", "nominal", "apparatus",
           "loop", "tip_rms_continuous", "tip_rms_sampled", "evaluate"]

PARAMETERS = ("J1", "J2", "J3", "k1", "k2", "zeta")
DATA = ("damaren2000/parameters.yaml",)
COST = "tip_rms"
COST_UNIT = "rad"
_SETTINGS = {"law": ("pd", "adaptive"), "sampled": (True, False)}


@dataclass(frozen=True)
class Context:
    """The nominal plant and the fixed controller of one swept loop.

    Attributes
    ----------
    apparatus : Apparatus
        Nominal apparatus of ``parameters.yaml`` (Table 1); a sample replaces its
        :data:`PARAMETERS` (:func:`apparatus`). Its friction b1, b3 is not in the loop.
    controller : Controller
        Kd [N m s/rad], Lambda [1/s], Ts [s] and the computational delay [samples].
    trajectory : Trajectory
        Quintic amplitude [rad] and half-period T [s].
    law : {"pd", "adaptive"}
    sampled : bool
        Sampled at Ts (ZOH, differenced rate) or continuous.
    mu : float
        mu of the controlled output rho_mu [-].
    """

    apparatus: Apparatus
    controller: Controller
    trajectory: Trajectory
    law: str
    sampled: bool
    mu: float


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
    return Context(apparatus=p.apparatus, controller=p.controller, trajectory=p.trajectory, law=settings["law"],
                   sampled=settings["sampled"], mu=float(settings["mu"]))


@functools.lru_cache(maxsize=4)
def _load(data_dir: str):
    from replicate.damaren2000 import params as dparams

    return dparams.load(Path(data_dir))


def nominal(ctx: Context) -> dict:
    """The nominal :data:`PARAMETERS`: J1, J2, J3 [kg m^2], k1, k2 [N m/rad], zeta [-]."""
    return {k: getattr(ctx.apparatus, k) for k in PARAMETERS}


def apparatus(ctx: Context, plant: dict) -> Apparatus:
    """The nominal :class:`~replicate.damaren2000.params.Apparatus` with the sampled
    :data:`PARAMETERS` of ``plant`` (validated by its constructor)."""
    return replace(ctx.apparatus, **{k: plant[k] for k in PARAMETERS})


def loop(ctx: Context, a: Apparatus):
    """The paper model's closed loop of apparatus ``a`` under the fixed controller.

    Continuous: (A_cl, G, c_nc) of :func:`replicate.damaren2000.model.tracking_loop`;
    sampled: (Z, G, c) of :func:`replicate.damaren2000.model.sampled_tracking_loop` with the
    computational delay of ``parameters.yaml``. a_hat = 0 (PD) or the sampled plant's M_t
    (the estimate law (41) converges to).
    """
    from replicate.damaren2000 import model

    c = ctx.controller
    a_hat = a.M_t if ctx.law == "adaptive" else 0.0
    if ctx.sampled:
        return model.sampled_tracking_loop(a, ctx.mu, c.Kd, c.Lambda, c.Ts, a_hat, c.delay_samples, damped=True)
    return model.tracking_loop(a, ctx.mu, c.Kd, c.Lambda, a_hat, damped=True)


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
    from replicate.core.trajectories import periodic_quintic

    k = np.arange(int(math.ceil(2 * T / Ts - 1e-9)))
    R = np.column_stack(periodic_quintic(k * Ts, T, amplitude))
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
    Z, G, c = loop(ctx, apparatus(ctx, plant))
    tr = ctx.trajectory
    if ctx.sampled:
        Ts = ctx.controller.Ts
        with np.errstate(divide="ignore"):
            alpha = float(np.max(np.log(np.abs(np.linalg.eigvals(Z))))) / Ts
        cost = tip_rms_sampled(Z, G, c, Ts, tr.T, tr.amplitude) if alpha < 0 else None
    else:
        alpha = float(np.max(np.linalg.eigvals(Z).real))
        cost = tip_rms_continuous(Z, G, c, tr.T, tr.amplitude) if alpha < 0 else None
    return Evaluation(alpha=alpha, cost=cost)
