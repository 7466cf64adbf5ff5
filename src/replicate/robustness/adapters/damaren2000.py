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
:class:`~replicate.damaren2000.params.Apparatus`); :func:`evaluate_batch` builds the same
loops for a stack of samples: M, K and M_t as the affine functions of the parameters that
:func:`~replicate.damaren2000.model.mass_matrix` and
:func:`~replicate.damaren2000.model.stiffness_matrix` are (:func:`replicate.robustness.batch.affine`),
the modal damping of :func:`~replicate.damaren2000.model.damping_matrix` on the stack, and
per sample the paper's :func:`~replicate.damaren2000.model.pd_gains`,
:func:`~replicate.damaren2000.model.sampled_loop_matrix` and
:func:`~replicate.damaren2000.model.sampled_reference_input`. tests/robustness/test_batched.py
holds the two against each other.
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from replicate.params import ParameterError
from replicate.robustness.adapters import Batch, Evaluation, read_checked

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


def _steps(F, T: float):
    """Doublings s of :func:`_gramian` for each (stacked) F: ||F h||_1 <= 1/2 on h = T / 2^s."""
    norm1 = np.abs(F).sum(axis=-2).max(axis=-1)
    return np.maximum(0, np.ceil(np.log2(np.maximum(norm1 * T / 0.5, 1.0)))).astype(int)


def _gramian(F, Q, T: float):
    """exp(F T) and W = int_0^T exp(F^T t) Q exp(F t) dt, for F (m, m) or a stack (N, m, m)
    sharing Q and needing the same number of doublings.

    Van Loan's block exponential on a step h = T / 2^s short enough that the exponential
    is well conditioned (||F h||_1 <= 1/2: over the whole T, exp(-F^T T) would overflow
    for the fast modes of this plant), then s doublings W(2h) = W(h) + Phi^T W(h) Phi.
    """
    from scipy.linalg import expm

    F = np.asarray(F, dtype=float)
    stack = F.ndim == 3
    F3 = F if stack else F[None]
    m = F3.shape[-1]
    s = int(_steps(F3[:1], T)[0])
    step = T / 2**s
    Qb = np.broadcast_to(Q, F3.shape)
    blocks = np.concatenate([np.concatenate([-np.swapaxes(F3, -1, -2), Qb], axis=-1),
                             np.concatenate([np.zeros_like(F3), F3], axis=-1)], axis=-2) * step
    Em = np.stack([expm(b) for b in blocks])
    Phi = Em[:, m:, m:]
    W = np.swapaxes(Phi, -1, -2) @ Em[:, :m, m:]
    for _ in range(s):
        W = W + np.swapaxes(Phi, -1, -2) @ W @ Phi
        W = 0.5 * (W + np.swapaxes(W, -1, -2))
        Phi = Phi @ Phi
    return (Phi, W) if stack else (Phi[0], W[0])


def _exosystem(A_cl, G, c_nc, T: float, amplitude: float):
    """F, h and the two legs' initial exosystem states of :func:`tip_rms_continuous`."""
    n = A_cl.shape[-1]
    lead = A_cl.shape[:-2]
    S = np.broadcast_to(np.diag(np.ones(5), 1), lead + (6, 6))
    top = np.concatenate([A_cl, G, np.zeros(lead + (n, 3))], axis=-1)
    F = np.concatenate([top, np.concatenate([np.zeros(lead + (6, n)), S], axis=-1)], axis=-2)
    h = np.concatenate([c_nc, [-1.0], np.zeros(5)])
    A_, T3, T4, T5 = amplitude, amplitude / T**3, amplitude / T**4, amplitude / T**5
    w_up = np.array([0.0, 0.0, 0.0, 60 * T3, -360 * T4, 720 * T5])
    w_down = np.array([A_, 0.0, 0.0, -60 * T3, 360 * T4, -720 * T5])
    return F, h, w_up, w_down


def tip_rms_continuous(A_cl, G, c_nc, T: float, amplitude: float) -> float:
    """Exact RMS of theta3 - rho_d over [0, 2T) from rest [rad].

    The quintic is the output of the exosystem w' = S w, w = (rho_d, ..., rho_d^(5)),
    restarted at T for the return leg; with z = [x, w] and e = h z, each leg contributes
    z0^T W z0, W = int_0^T exp(F^T t) h^T h exp(F t) dt from one matrix exponential
    (Van Loan 1978; see :func:`_gramian`).
    """
    n = A_cl.shape[0]
    F, h, w_up, w_down = _exosystem(A_cl, G, c_nc, T, amplitude)
    Phi, W = _gramian(F, np.outer(h, h), T)
    z0 = np.concatenate([np.zeros(n), w_up])
    zT = Phi @ z0
    z1 = np.concatenate([zT[:n], w_down])
    J = float(z0 @ W @ z0 + z1 @ W @ z1)
    return math.sqrt(max(J, 0.0) / (2 * T))


def tip_rms_continuous_batch(A_cl, G, c_nc, T: float, amplitude: float) -> np.ndarray:
    """:func:`tip_rms_continuous` of each loop of the stack (A_cl (N, n, n), G (N, n, 3),
    one output row c_nc), grouped by the number of doublings [rad]."""
    N, n = A_cl.shape[0], A_cl.shape[-1]
    F, h, w_up, w_down = _exosystem(A_cl, G, c_nc, T, amplitude)
    s = _steps(F, T)
    out = np.empty(N)
    Q = np.outer(h, h)
    z0 = np.concatenate([np.zeros(n), w_up])
    for sv in np.unique(s):
        idx = np.flatnonzero(s == sv)
        Phi, W = _gramian(F[idx], Q, T)
        zT = Phi @ z0
        z1 = np.concatenate([zT[:, :n], np.broadcast_to(w_down, (idx.size, 6))], axis=-1)
        # per-sample products only: a (k, m) @ (m,) gemv's rows depend on k
        J = np.einsum("nj,j->n", W @ z0, z0) + np.einsum("nj,nj->n", (W @ z1[..., None])[..., 0], z1)
        out[idx] = np.sqrt(np.maximum(J, 0.0) / (2 * T))
    return out


def _reference(Ts: float, T: float, amplitude: float):
    from replicate.core.trajectories import periodic_quintic

    k = np.arange(int(math.ceil(2 * T / Ts - 1e-9)))
    return np.column_stack(periodic_quintic(k * Ts, T, amplitude))


def tip_rms_sampled(Z, G, c, Ts: float, T: float, amplitude: float) -> float:
    """RMS of theta3 - rho_d over the samples k Ts in [0, 2T) from rest [rad]."""
    R = _reference(Ts, T, amplitude)
    GR = R @ G.T
    z = np.zeros(Z.shape[0])
    tip = np.empty(R.shape[0])
    for i in range(R.shape[0]):
        tip[i] = c @ z
        z = Z @ z + GR[i]
    e = tip - R[:, 0]
    return float(np.sqrt(np.mean(e**2)))


def tip_rms_sampled_batch(Z, G, c, Ts: float, T: float, amplitude: float) -> np.ndarray:
    """:func:`tip_rms_sampled` of each loop of the stack (Z (N, m, m), G (N, m, 3)) [rad]."""
    R = _reference(Ts, T, amplitude)
    GR = R[None] @ np.swapaxes(G, -1, -2)            # (N, steps, m)
    z = np.zeros(Z.shape[:2])
    tip = np.empty((Z.shape[0], R.shape[0]))
    for i in range(R.shape[0]):
        tip[:, i] = np.einsum("nj,j->n", z, c)
        z = np.einsum("nij,nj->ni", Z, z) + GR[:, i]
    e = tip - R[None, :, 0]
    return np.sqrt(np.mean(e**2, axis=-1))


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


# ----- the batched path -------------------------------------------------------------


def plant_key(ctx: Context):
    """Controllers with equal keys share :func:`plant_batch` (the apparatus, not the law)."""
    return ("damaren2000", ctx.apparatus)


@functools.lru_cache(maxsize=4)
def _fit(a: Apparatus):
    """M, K [eq. (40)] and M_t as affine functions of J1, J2, J3, k1, k2 (the paper's functions)."""
    from replicate.damaren2000 import model
    from replicate.robustness.batch import affine

    def mats(p):
        b = replace(a, **p)
        return {"M": model.mass_matrix(b), "K": model.stiffness_matrix(b), "M_t": np.array([b.M_t])}

    return affine(mats, {k: getattr(a, k) for k in PARAMETERS[:5]}, PARAMETERS[:5], "damaren2000 model")


def plant_batch(ctx: Context, P: dict) -> dict:
    """The stacked apparatus: the x = [q, q'] model A, B of M, K and the modal damping zeta
    (:func:`replicate.damaren2000.model.state_space` without friction), M, M_t [kg m^2]; the
    zero-order hold of :func:`_zoh` is added on first use (``"zoh"``)."""
    from replicate.damaren2000 import model
    from replicate.robustness.batch import modal_damping, solve_lower

    X = _fit(ctx.apparatus)(P)
    M, K = X["M"], X["K"]
    zeta = np.asarray(P["zeta"], dtype=float)
    D = modal_damping(M, K, zeta)
    D[zeta == 0] = 0.0  # damping_matrix adds the modal term only for zeta > 0
    N = M.shape[0]
    rhs = np.concatenate([-K, -D, np.broadcast_to(model.input_matrix(), (N, 3, 1))], axis=-1)
    low = solve_lower(M, rhs)
    top = np.broadcast_to(np.concatenate([np.zeros((3, 3)), np.eye(3), np.zeros((3, 1))], axis=-1), (N, 3, 7))
    AB = np.concatenate([top, low], axis=-2)
    return {"A": AB[:, :, :6], "B": AB[:, :, 6:], "M_t": X["M_t"][:, 0], "M": M}


def _zoh(pb: dict, Ts: float):
    """Ad, Bd of :func:`replicate.damaren2000.model.discretize` for each sample (the same
    flush of round-off entries, one matrix exponential per sample)."""
    from scipy.linalg import expm

    key = ("zoh", Ts)
    if key not in pb:
        A, B = pb["A"], pb["B"]
        N, n = A.shape[0], A.shape[-1]
        Gm = np.concatenate([np.concatenate([A, B], axis=-1), np.zeros((N, 1, n + 1))], axis=-2) * Ts
        tiny = np.finfo(float).eps * np.abs(Gm).max(axis=(-2, -1))
        Gm[np.abs(Gm) < tiny[:, None, None]] = 0.0
        E = np.stack([expm(g) for g in Gm])
        pb[key] = (E[:, :n, :n], E[:, :n, n:])
    return pb[key]


def loop_stack(ctx: Context, pb: dict):
    """(A_cl or Z, G, c) of the stacked loops (:func:`loop_matrices` of each sample; c is
    one row for all)."""
    from replicate.damaren2000 import model

    g = ctx.gains
    N = pb["A"].shape[0]
    a_hat = pb["M_t"] if ctx.law == "adaptive" else np.zeros(N)
    gains = [model.pd_gains(g.Kd, g.Lambda, float(x)) for x in a_hat]
    kp = gains[0][0]
    kv = np.array([x[1] for x in gains])
    gref = np.array([x[2] for x in gains])
    rows = model.output_rows(g.mu)
    r, nc = rows["rho_mu"], rows["rho_nc"]
    if ctx.sampled:
        Ad, Bd = _zoh(pb, g.Ts)
        r6 = np.concatenate([r, np.zeros(3)])  # rho_mu on x = [q, q'] (the C[0] of model.state_space)
        Z = np.stack([model.sampled_loop_matrix(Ad[i], Bd[i], r6, kp, kv[i], g.Ts, g.delay_samples)
                      for i in range(N)])
        G = np.stack([model.sampled_reference_input(Bd[i], gref[i], g.delay_samples) for i in range(N)])
        c = np.zeros(Z.shape[-1])
        c[:3] = nc
        return Z, G, c
    A, B = pb["A"], pb["B"]
    F = np.concatenate([np.broadcast_to(kp * r, (N, 3)), kv[:, None] * r[None, :]], axis=-1)
    return A - B * F[:, None, :], B * gref[:, None, :], np.concatenate([nc, np.zeros(3)])


def evaluate_batch(ctx: Context, pb: dict, P: dict) -> Batch:
    """alpha [1/s] and tip_rms [rad] (NaN when unstable) of every sample of the stack."""
    from replicate.robustness.batch import abscissa, discrete_abscissa

    g, tr = ctx.gains, ctx.trajectory
    Z, G, c = loop_stack(ctx, pb)
    cost = np.full(Z.shape[0], np.nan)
    if ctx.sampled:
        alpha = discrete_abscissa(Z, g.Ts)
        ok = np.flatnonzero(alpha < 0)
        if ok.size:
            cost[ok] = tip_rms_sampled_batch(Z[ok], G[ok], c, g.Ts, tr.T, tr.amplitude)
    else:
        alpha = abscissa(Z)
        ok = np.flatnonzero(alpha < 0)
        if ok.size:
            cost[ok] = tip_rms_continuous_batch(Z[ok], G[ok], c, tr.T, tr.amplitude)
    return Batch(alpha=alpha, cost=cost)
