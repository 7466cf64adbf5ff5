"""Forbes 2012 controllers for the robustness sweep: the H2 controller g2* and the hybrid
passivity/finite-gain controller g2 (Sec. IV-V), as ``results/forbes2012/margins/systems.json``
holds them (``h2_controller``, ``hybrid_controller``: designed once on the nominal
calibrated model by that result, never redesigned here) and held fixed while the plant
varies.

Plant: the Quanser flexible link (:func:`replicate.forbes2012.model.plant`) with the
proportional loop Kp closed and the mu-tip rate either measured through the derivative
filter f(s) of eq. (6) (``rate: filtered``, g1 = f g_p, the plant of the experiment and
of the hybrid theorem) or exact (``rate: ideal``, g1* = s g_p, the H2 design plant). Perturbed:
bending stiffness EI [N m^2], mass per length rhoA [kg/m], hub inertia J_h [kg m^2],
payload mass m_p [kg] and rotary inertia J_p [kg m^2], modal damping [-], hub damping
[N m s/rad], and the sensor filter's omega_f [rad/s] and zeta_f [-].

Loop ``u = -g2 y1`` (eq. (12)); alpha from :func:`replicate.forbes2012.design.closed_loop_poles`.
Cost ``J2`` [-]: the closed-loop H2 norm w -> z with the weights of Sec. V-C
(:func:`replicate.forbes2012.design.h2_generalized_plant`; for the filtered rate extended
by the filter states as in :func:`replicate.forbes2012.hybrid_design.claims`), on the perturbed
plant. Sec. V-E: g2* on the filtered plant g1 is unstable, g2 stable.

:func:`evaluate` builds one sample with the paper's :func:`~replicate.forbes2012.design.plants`;
:func:`evaluate_batch` builds the stack the same way: the finite-element M and K as the
affine functions of EI, rhoA, J_h, m_p, J_p that :func:`~replicate.forbes2012.model.fe_matrices`
is (:func:`replicate.robustness.batch.affine`), the modes of
:func:`~replicate.forbes2012.model.modes` by :func:`replicate.robustness.batch.generalized_eigh`,
and the modal model of :func:`~replicate.forbes2012.model.plant` and the filter of
:func:`~replicate.forbes2012.model.filter_ss` written out on the stack (the paper's
functions take one Beam; tests/robustness/test_batched.py holds the two against each other).
"""
from __future__ import annotations

import functools
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from replicate.params import ParameterError
from replicate.robustness.adapters import Batch, Evaluation, read_checked

__all__ = ["PARAMETERS", "DATA", "COST", "COST_UNIT", "Context", "check_settings", "needs", "check_systems", "setup",
           "nominal", "plants", "loop_matrices", "evaluate", "plant_key", "plant_batch", "loop_stack", "evaluate_batch"]

PARAMETERS = ("EI", "rhoA", "J_h", "m_p", "J_p", "modal_damping", "hub_damping", "omega_f", "zeta_f")
_BEAM = ("EI", "rhoA", "J_h", "m_p", "J_p")
DATA = ("forbes2012/parameters.yaml",)
COST = "J2"
COST_UNIT = "-"
CONTROLLERS = {"h2": "h2_controller", "hybrid": "hybrid_controller"}
RATES = ("filtered", "ideal")


@dataclass(frozen=True)
class Context:
    """``data_dir`` of parameters.yaml (``P``: forbes2012.params.Params) and the fixed controller (System)."""

    data_dir: str
    controller: str
    rate: str
    ctrl: object

    @property
    def P(self):
        return _load(self.data_dir)


def check_settings(settings: dict) -> None:
    """``controller`` in {h2, hybrid}, ``rate`` in {filtered, ideal}."""
    for key in settings:
        if key not in ("controller", "rate"):
            raise ParameterError(f"unknown key '{key}' (allowed: controller, rate)")
    if settings.get("controller") not in CONTROLLERS:
        raise ParameterError(f"'controller' must be one of {tuple(CONTROLLERS)}, got {settings.get('controller')!r}")
    if settings.get("rate") not in RATES:
        raise ParameterError(f"'rate' must be one of {RATES}, got {settings.get('rate')!r}")


def needs(settings: dict) -> tuple:
    """Result files (under ``results/``) that :func:`setup` reads."""
    return ("forbes2012/margins/systems.json",)


def check_systems(doc, settings: dict):
    """The controller (:class:`~replicate.core.lti.System`) of ``settings`` in ``margins/systems.json``, or a one-line
    ParameterError naming the key."""
    from replicate.io.systems import read_system

    key = CONTROLLERS[settings["controller"]]
    node = doc.get(key) if isinstance(doc, dict) else None
    try:
        sys = read_system(node)
        A, B, C, D = sys.A, sys.B, sys.C, sys.D
    except (KeyError, TypeError, ValueError) as exc:
        raise ParameterError(f"key '{key}' missing or not a system ({type(exc).__name__}: {exc})") from None
    n = A.shape[0]
    if A.shape != (n, n) or B.shape != (n, 1) or C.shape != (1, n) or D.shape != (1, 1) or np.any(D != 0):
        raise ParameterError(f"key '{key}' must be SISO and strictly proper (A n x n, B n x 1, C 1 x n, D = 0)")
    for k in ("g1", "g1star"):
        if not isinstance(doc.get(k), dict):
            raise ParameterError(f"key '{k}' missing (the nominal plants the controllers were designed on)")
    return sys


@functools.lru_cache(maxsize=2)
def _load(data_dir: str):
    from replicate.forbes2012.params import load

    return load(Path(data_dir))


def setup(data_root, settings: dict, results_root=None) -> Context:
    """The controller from ``results_root/forbes2012/margins/systems.json``; its stored g1 and
    g1* must be the nominal plants of ``data_root/forbes2012/parameters.yaml`` (else stale)."""
    from replicate.runtime.result import ComputeError
    from replicate.io.systems import matrices

    check_settings(settings)
    doc, path, ctrl = read_checked(results_root, needs(settings)[0], check_systems, settings)
    ctx = Context(data_dir=str(Path(data_root) / "forbes2012"), controller=settings["controller"],
                  rate=settings["rate"], ctrl=ctrl)
    _, pl = plants(ctx, nominal(ctx))
    for k, sys in (("g1", pl.g1), ("g1star", pl.g1star)):
        for name, mine, theirs in zip("ABC", (sys.A, sys.B, sys.C), matrices(doc[k])[:3]):
            if theirs.shape != mine.shape or not np.allclose(theirs, mine, rtol=1e-9, atol=1e-9 * np.abs(mine).max()):
                raise ComputeError(f"{path}: {k}.{name} is not the nominal plant of data/forbes2012/parameters.yaml "
                                   f"(stale: rebuild results/forbes2012/margins)")
    return ctx


def nominal(ctx: Context) -> dict:
    """The nominal :data:`PARAMETERS` (the calibrated beam, damping and filter)."""
    P = ctx.P
    b, c, lp = P.beam(), P.calibrated, P.loop
    return {"EI": b.EI, "rhoA": b.rhoA, "J_h": b.J_h, "m_p": b.m_p, "J_p": b.J_p,
            "modal_damping": c.modal_damping, "hub_damping": c.hub_damping,
            "omega_f": lp.omega_f, "zeta_f": lp.zeta_f}


def plants(ctx: Context, plant: dict):
    """(P with the sampled filter, forbes2012.design.Plants of the sampled link)."""
    from replicate.forbes2012 import design as D

    P = replace(ctx.P, loop=replace(ctx.P.loop, omega_f=plant["omega_f"], zeta_f=plant["zeta_f"]))
    beam = replace(ctx.P.beam(), **{k: plant[k] for k in _BEAM})
    return P, D.plants(P, beam=beam, modal_damping=plant["modal_damping"], hub_damping=plant["hub_damping"])


def _generalized(P, pl, rate: str):
    """The H2 generalized plant of Sec. V-C on g1* (ideal) or extended by the filter states (filtered)."""
    from replicate.core.h2 import GeneralizedPlant
    from replicate.forbes2012 import design as D

    G = D.h2_generalized_plant(P, pl)
    if rate == "filtered":
        nf = pl.g1.n_states - pl.g1star.n_states
        G = GeneralizedPlant(pl.g1.A, np.vstack([G.B1, np.zeros((nf, G.B1.shape[1]))]), pl.g1.B,
                             np.hstack([G.C1, np.zeros((G.C1.shape[0], nf))]), pl.g1.C, G.D12, G.D21)
    return G


def loop_matrices(ctx: Context, plant: dict):
    """(A, B, C) of the closed loop w -> z of one sample, through the paper's model (its A is
    that of :func:`replicate.forbes2012.design.closed_loop_poles` of g1 or g1* with g2)."""
    from replicate.core.h2 import closed_loop

    P, pl = plants(ctx, plant)
    cl = closed_loop(_generalized(P, pl, ctx.rate), ctx.ctrl.A, ctx.ctrl.B, ctx.ctrl.C)
    return cl.A, cl.B, cl.C


def evaluate(ctx: Context, plant: dict) -> Evaluation:
    """alpha [1/s] of the loop g1 / g2 and its H2 norm J2 (None when unstable)."""
    from replicate.forbes2012 import design as D
    from replicate.robustness.batch import h2_norm_one

    P, pl = plants(ctx, plant)
    g = pl.g1 if ctx.rate == "filtered" else pl.g1star
    alpha = float(np.max(D.closed_loop_poles(g, ctx.ctrl).real))
    if not alpha < 0:
        return Evaluation(alpha=alpha, cost=None)
    A, B, C = loop_matrices(ctx, plant)
    return Evaluation(alpha=alpha, cost=h2_norm_one(A, B, C, alpha))


# ----- the batched path -------------------------------------------------------------


def plant_key(ctx: Context):
    """Every controller of this adapter shares the stacked plants (both rates)."""
    return ("forbes2012", ctx.data_dir)


@functools.lru_cache(maxsize=2)
def _fit(data_dir: str):
    """The finite-element M, K of eq. (1) as affine functions of EI, rhoA, J_h, m_p, J_p
    (:func:`replicate.forbes2012.model.fe_matrices` at the nominal point and one per parameter)."""
    from replicate.forbes2012.model import fe_matrices
    from replicate.robustness.batch import affine

    base = _load(data_dir).beam()

    def mats(p):
        M, K, _, _ = fe_matrices(replace(base, **p))
        return {"M": M, "K": K}

    return affine(mats, {k: getattr(base, k) for k in _BEAM}, _BEAM, "forbes2012 fe_matrices")


def plant_batch(ctx: Context, P: dict) -> dict:
    """Stacked g1* and g1 = f g_p (:func:`replicate.forbes2012.design.plants`) and the H2
    weights' C1 rows: ``{"ideal": generalized plant on g1*, "filtered": ... on g1, "M": the
    finite-element mass matrices}``."""
    from replicate.forbes2012.model import fe_matrices
    from replicate.robustness.batch import generalized_eigh

    Pp = ctx.P
    lp, w = Pp.loop, Pp.h2
    X = _fit(ctx.data_dir)(P)
    N = X["M"].shape[0]
    _, _, Jt, Je = fe_matrices(Pp.beam())  # J_theta = L and J_e (tip deflection) do not depend on the masses
    # modes (model.modes): ascending, the rigid w2 set to 0, mass-normalized, theta component >= 0
    w2, Q = generalized_eigh(X["K"], X["M"])
    w2[:, 0] = np.where(np.abs(w2[:, 0]) < 1e-6 * np.abs(w2[:, 1]), 0.0, w2[:, 0])
    Q = Q * np.where(Q[:, :1, :] < 0, -1.0, 1.0)
    omega = np.sqrt(np.clip(w2, 0.0, None))
    # model.plant: rigid + n_modes flexible modes, Kp loop closed, modal and hub damping
    m = 1 + int(lp.n_modes)
    Phi, Om = Q[:, :, :m], omega[:, :m]
    z = np.zeros((N, m))
    z[:, 1:] = np.asarray(P["modal_damping"], dtype=float)[:, None]
    lever = Jt if lp.input_lever is None else float(lp.input_lever)
    Bm = Phi[:, 0] * lever
    c_rho = Jt * Phi[:, 0] + (Phi[:, 1:].transpose(0, 2, 1) @ Je)
    c_mu = (1 - lp.mu) * Jt * Phi[:, 0] + lp.mu * c_rho
    eye = np.eye(m)
    damp = eye * (2 * z * Om)[:, None, :] + np.asarray(P["hub_damping"], dtype=float)[:, None, None] \
        * (Phi[:, 0][:, :, None] * Phi[:, 0][:, None, :])
    low = np.concatenate([-eye * (Om**2)[:, None, :] - lp.Kp * (Bm[:, :, None] * c_mu[:, None, :]), -damp], axis=-1)
    A = np.concatenate([np.broadcast_to(np.concatenate([np.zeros((m, m)), eye], axis=-1), (N, m, 2 * m)), low], axis=-2)
    B = np.concatenate([np.zeros((N, m)), Bm], axis=-1)[:, :, None]
    Zm = np.zeros((N, m))
    rho_mu, rho_mu_dot = np.concatenate([c_mu, Zm], axis=-1), np.concatenate([Zm, c_mu], axis=-1)
    # design.h2_generalized_plant on g1* (y = rho_mu')
    n = 2 * m
    B1 = np.concatenate([w.sigma_d * B, np.zeros((N, n, 1))], axis=-1)
    C1 = np.stack([w.q_p * rho_mu, w.q_v * rho_mu_dot, np.zeros((N, n))], axis=1)
    D12 = np.broadcast_to(np.array([[0.0], [0.0], [w.D12]]), (N, 3, 1))
    D21 = np.broadcast_to(np.array([[0.0, w.D21]]), (N, 1, 2))
    ideal = {"A": A, "B1": B1, "B2": B, "C1": C1, "C2": rho_mu_dot[:, None, :], "D12": D12, "D21": D21}
    # g1 = series(g_p, f): states [plant, filter], f(s) = s wf^2 / (s^2 + 2 zf wf s + wf^2), eq. (6)
    wf, zf = (np.asarray(P[k], dtype=float) for k in ("omega_f", "zeta_f"))
    Af = np.zeros((N, 2, 2))
    Af[:, 0, 1] = 1.0
    Af[:, 1, 0], Af[:, 1, 1] = -wf**2, -2 * zf * wf
    Bf_C = np.zeros((N, 2, n))
    Bf_C[:, 1] = rho_mu  # filter input: g_p's output rho_mu
    A1 = np.concatenate([np.concatenate([A, np.zeros((N, n, 2))], axis=-1), np.concatenate([Bf_C, Af], axis=-1)],
                        axis=-2)
    C2 = np.zeros((N, 1, n + 2))
    C2[:, 0, n + 1] = wf**2
    filtered = {"A": A1, "B1": np.concatenate([B1, np.zeros((N, 2, 2))], axis=-2),
                "B2": np.concatenate([B, np.zeros((N, 2, 1))], axis=-2),
                "C1": np.concatenate([C1, np.zeros((N, 3, 2))], axis=-1), "C2": C2, "D12": D12, "D21": D21}
    return {"ideal": ideal, "filtered": filtered, "M": X["M"]}


def loop_stack(ctx: Context, pb: dict):
    """(A, B, C) of the stacked closed loops w -> z (:func:`loop_matrices` of each sample)."""
    from replicate.robustness.batch import closed_loop

    return closed_loop(pb[ctx.rate], ctx.ctrl.A, ctx.ctrl.B, ctx.ctrl.C)


def evaluate_batch(ctx: Context, pb: dict, P: dict) -> Batch:
    """alpha [1/s] and J2 [-] (NaN when not Hurwitz) of the stacked loops."""
    from replicate.robustness.adapters import h2_evaluate_batch

    return h2_evaluate_batch(loop_stack(ctx, pb))
