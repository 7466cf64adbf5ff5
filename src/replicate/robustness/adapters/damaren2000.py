"""Damaren 2000 controllers for the robustness sweep: the PD law and the adaptive law
(41) linearized about its converged estimate, in continuous time and as sampled (Sec. 5),
read from ``results/damaren2000/fig4/systems.json`` (:func:`replicate.damaren2000.results.fig4.systems`:
mu, Kd, Lambda, Ts and the computational delay of each law, with its nominal closed loop).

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
experiment did (Sec. 5), with the law's computational delay.

Cost ``tip_rms`` [rad]: the RMS of the tip tracking error theta3 - rho_d over one period
0 <= t < 2T of the maneuver from rest (continuous: the exact integral, through the
quintic's exosystem and Van Loan's formula; sampled: the samples k Ts).

:func:`evaluate` closes one loop with the paper's own functions
(:func:`replicate.damaren2000.model.tracking_loop`,
:func:`~replicate.damaren2000.model.sampled_tracking_loop` of the perturbed
:class:`~replicate.damaren2000.params.Apparatus`): the per-sample reference of the batched
model :mod:`replicate.robustness.adapters.damaren2000_batch`, whose ``plant_batch``,
``loop_stack`` and ``evaluate_batch`` this module imports (it is the adapter interface).
The quintic's exosystem, Van Loan's Gramian and the sampled reference of the cost are
:mod:`replicate.robustness.adapters.damaren2000_maneuver`, which both use.
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from replicate.params import ParameterError
from replicate.robustness.adapters import Evaluation, read_checked
from replicate.robustness.adapters.damaren2000_batch import evaluate_batch, loop_stack, plant_batch
from replicate.robustness.adapters.damaren2000_maneuver import exosystem, gramian, reference_samples

if TYPE_CHECKING:
    from replicate.damaren2000.params import Apparatus, Trajectory

__all__ = ["PARAMETERS", "DATA", "COST", "COST_UNIT", "Context", "Law", "check_settings", "needs", "check_systems",
           "setup", "nominal", "apparatus", "loop", "tip_rms_continuous", "tip_rms_sampled", "loop_matrices", "evaluate",
           "plant_key", "plant_batch", "loop_stack", "evaluate_batch"]

PARAMETERS = ("J1", "J2", "J3", "k1", "k2", "zeta")
DATA = ("damaren2000/parameters.yaml",)
COST = "tip_rms"
COST_UNIT = "rad"
_SETTINGS = {"law": ("pd", "adaptive"), "sampled": (True, False)}
_LAW_KEYS = ("mu", "Kd", "Lambda", "a_hat")
_SAMPLED_KEYS = ("Ts", "delay_samples")


@dataclass(frozen=True)
class Law:
    """The law of one systems.json entry: mu [-], Kd [N m s/rad], Lambda [1/s], the nominal
    a_hat [kg m^2] (0: PD), Ts [s] and the computational delay [samples] (sampled laws)."""

    mu: float
    Kd: float
    Lambda: float
    a_hat: float
    Ts: float = 0.0
    delay_samples: int = 0


@dataclass(frozen=True)
class Context:
    """The nominal plant and the fixed controller of one swept loop.

    Attributes
    ----------
    apparatus : Apparatus
        Nominal apparatus of ``parameters.yaml`` (Table 1); a sample replaces its
        :data:`PARAMETERS` (:func:`apparatus`). Its friction b1, b3 is not in the loop.
    trajectory : Trajectory
        Quintic amplitude [rad] and half-period T [s].
    law : {"pd", "adaptive"}
    sampled : bool
        Sampled at Ts (ZOH, differenced rate) or continuous.
    gains : Law
        mu, Kd, Lambda, Ts, delay of the law, from systems.json.
    """

    apparatus: Apparatus
    trajectory: Trajectory
    law: str
    sampled: bool
    gains: Law

    @property
    def mu(self) -> float:
        return self.gains.mu


def check_settings(settings: dict) -> None:
    """``law`` in {pd, adaptive}, ``sampled`` bool."""
    allowed = tuple(_SETTINGS)
    for key in settings:
        if key not in allowed:
            raise ParameterError(f"unknown key '{key}' (allowed: {', '.join(allowed)})")
    for key, choices in _SETTINGS.items():
        if settings.get(key) not in choices or type(settings.get(key)) is not type(choices[0]):
            raise ParameterError(f"'{key}' must be one of {choices}, got {settings.get(key)!r}")


def _entry(settings: dict) -> str:
    return settings["law"] + ("_sampled" if settings["sampled"] else "")


def needs(settings: dict) -> tuple:
    """Result files (under ``results/``) that :func:`setup` reads."""
    return ("damaren2000/fig4/systems.json",)


def check_systems(doc: dict, settings: dict) -> Law:
    """The law of ``settings`` in a ``fig4/systems.json`` document, or a one-line
    ParameterError naming the missing or malformed key."""
    name = _entry(settings)
    node = doc.get(name) if isinstance(doc, dict) else None
    cl = node.get("closed_loop") if isinstance(node, dict) else None
    if not isinstance(cl, dict):
        raise ParameterError(f"key '{name}.closed_loop' missing")
    pars = cl.get("parameters")
    keys = _LAW_KEYS + (_SAMPLED_KEYS if settings["sampled"] else ())
    if not isinstance(pars, dict):
        raise ParameterError(f"key '{name}.closed_loop.parameters' missing")
    for k in keys:
        v = pars.get(k)
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise ParameterError(f"key '{name}.closed_loop.parameters.{k}' must be a finite number, got {v!r}")
    law = Law(**{k: float(pars[k]) for k in _LAW_KEYS},
              **({"Ts": float(pars["Ts"]), "delay_samples": int(pars["delay_samples"])} if settings["sampled"] else {}))
    if not (0 < law.mu <= 1 and law.Kd > 0 and law.Lambda > 0 and law.a_hat >= 0):
        raise ParameterError(f"key '{name}.closed_loop.parameters': need 0 < mu <= 1, Kd > 0, Lambda > 0, a_hat >= 0")
    if settings["sampled"] and not (law.Ts > 0 and law.delay_samples >= 0 and law.delay_samples == pars["delay_samples"]):
        raise ParameterError(f"key '{name}.closed_loop.parameters': need Ts > 0 and an integer delay_samples >= 0")
    n = 7 + law.delay_samples if settings["sampled"] else 6
    for k, shape in (("A", (n, n)), ("B", (n, 3)), ("C", (1, n))):
        if np.shape(cl.get(k)) != shape:
            raise ParameterError(f"key '{name}.closed_loop.{k}' must be {shape[0]} x {shape[1]}, "
                                 f"got {np.shape(cl.get(k))}")
    return law


@functools.lru_cache(maxsize=4)
def _load(data_dir: str):
    from replicate.damaren2000 import params as dparams

    return dparams.load(Path(data_dir))


def setup(data_root, settings: dict, results_root=None) -> Context:
    """Nominal parameters from ``data_root/damaren2000/parameters.yaml``, the law from
    ``results_root/damaren2000/fig4/systems.json``; its stored closed loop must be the one
    the paper's model builds for the nominal apparatus (else the file is stale)."""
    from replicate.runtime.result import ComputeError

    check_settings(settings)
    doc, path, law = read_checked(results_root, needs(settings)[0], check_systems, settings)
    p = _load(str(Path(data_root) / "damaren2000"))
    ctx = Context(apparatus=p.apparatus, trajectory=p.trajectory, law=settings["law"], sampled=settings["sampled"],
                  gains=law)
    stored = np.asarray(doc[_entry(settings)]["closed_loop"]["A"], dtype=float)
    built = loop(ctx, ctx.apparatus, a_hat=law.a_hat)[0]
    if not np.allclose(stored, built, rtol=1e-12, atol=1e-12 * np.abs(built).max()):
        raise ComputeError(f"{path}: {_entry(settings)}.closed_loop is not the loop of data/damaren2000/parameters.yaml "
                           f"(stale: rebuild results/damaren2000/fig4)")
    return ctx


def nominal(ctx: Context) -> dict:
    """The nominal :data:`PARAMETERS`: J1, J2, J3 [kg m^2], k1, k2 [N m/rad], zeta [-]."""
    return {k: getattr(ctx.apparatus, k) for k in PARAMETERS}


def apparatus(ctx: Context, plant: dict) -> Apparatus:
    """The nominal :class:`~replicate.damaren2000.params.Apparatus` with the sampled
    :data:`PARAMETERS` of ``plant`` (validated by its constructor)."""
    return replace(ctx.apparatus, **{k: plant[k] for k in PARAMETERS})


def loop(ctx: Context, a: Apparatus, a_hat: float | None = None):
    """The paper model's closed loop of apparatus ``a`` under the fixed controller.

    Continuous: (A_cl, G, c_nc) of :func:`replicate.damaren2000.model.tracking_loop`;
    sampled: (Z, G, c) of :func:`replicate.damaren2000.model.sampled_tracking_loop` with the
    law's computational delay. a_hat = 0 (PD) or the sampled plant's M_t (the estimate
    law (41) converges to), unless given.
    """
    from replicate.damaren2000 import model

    g = ctx.gains
    if a_hat is None:
        a_hat = a.M_t if ctx.law == "adaptive" else 0.0
    if ctx.sampled:
        return model.sampled_tracking_loop(a, g.mu, g.Kd, g.Lambda, g.Ts, a_hat, g.delay_samples, damped=True)
    return model.tracking_loop(a, g.mu, g.Kd, g.Lambda, a_hat, damped=True)


def tip_rms_continuous(A_cl, G, c_nc, T: float, amplitude: float) -> float:
    """Exact RMS of theta3 - rho_d over [0, 2T) from rest [rad].

    The quintic is the output of the exosystem w' = S w, w = (rho_d, ..., rho_d^(5)),
    restarted at T for the return leg; with z = [x, w] and e = h z, each leg contributes
    z0^T W z0, W = int_0^T exp(F^T t) h^T h exp(F t) dt from one matrix exponential
    (Van Loan 1978; see :func:`~replicate.robustness.adapters.damaren2000_maneuver.gramian`).
    """
    n = A_cl.shape[0]
    F, h, w_up, w_down = exosystem(A_cl, G, c_nc, T, amplitude)
    Phi, W = gramian(F, np.outer(h, h), T)
    z0 = np.concatenate([np.zeros(n), w_up])
    zT = Phi @ z0
    z1 = np.concatenate([zT[:n], w_down])
    J = float(z0 @ W @ z0 + z1 @ W @ z1)
    return math.sqrt(max(J, 0.0) / (2 * T))


def tip_rms_sampled(Z, G, c, Ts: float, T: float, amplitude: float) -> float:
    """RMS of theta3 - rho_d over the samples k Ts in [0, 2T) from rest [rad]."""
    R = reference_samples(Ts, T, amplitude)
    GR = R @ G.T
    z = np.zeros(Z.shape[0])
    tip = np.empty(R.shape[0])
    for i in range(R.shape[0]):
        tip[i] = c @ z
        z = Z @ z + GR[i]
    e = tip - R[:, 0]
    return float(np.sqrt(np.mean(e**2)))


def loop_matrices(ctx: Context, plant: dict):
    """(A_cl or Z, G, c) of one sample: :func:`loop` of the sampled apparatus."""
    return loop(ctx, apparatus(ctx, plant))


def evaluate(ctx: Context, plant: dict) -> Evaluation:
    """alpha [1/s] and tip_rms [rad] (None when unstable) of one sampled plant (the
    per-sample reference of :func:`evaluate_batch`)."""
    Z, G, c = loop_matrices(ctx, plant)
    tr = ctx.trajectory
    if ctx.sampled:
        Ts = ctx.gains.Ts
        with np.errstate(divide="ignore"):
            alpha = float(np.max(np.log(np.abs(np.linalg.eigvals(Z))))) / Ts
        cost = tip_rms_sampled(Z, G, c, Ts, tr.T, tr.amplitude) if alpha < 0 else None
    else:
        alpha = float(np.max(np.linalg.eigvals(Z).real))
        cost = tip_rms_continuous(Z, G, c, tr.T, tr.amplitude) if alpha < 0 else None
    return Evaluation(alpha=alpha, cost=cost)


def plant_key(ctx: Context):
    """Controllers with equal keys share :func:`plant_batch` (the apparatus, not the law)."""
    return ("damaren2000", ctx.apparatus)
