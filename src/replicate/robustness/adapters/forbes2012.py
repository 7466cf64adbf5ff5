"""Forbes 2012 controllers for the robustness sweep: the H2 controller g2* and the hybrid
passivity/finite-gain controller g2 (Sec. IV-V), designed once on the nominal calibrated
model (:mod:`replicate.forbes2012.design`, :func:`replicate.forbes2012.hybrid_design.design_hybrid`)
and held fixed while the plant varies.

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
"""
from __future__ import annotations

import functools
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from replicate.params import ParameterError
from replicate.robustness.adapters import Evaluation

__all__ = ["PARAMETERS", "DATA", "COST", "COST_UNIT", "Context", "check_settings", "setup", "nominal",
           "plants", "evaluate"]

PARAMETERS = ("EI", "rhoA", "J_h", "m_p", "J_p", "modal_damping", "hub_damping", "omega_f", "zeta_f")
DATA = ("forbes2012/parameters.yaml",)
COST = "J2"
COST_UNIT = "-"
CONTROLLERS = ("h2", "hybrid")
RATES = ("filtered", "ideal")


@dataclass(frozen=True)
class Context:
    """Nominal parameters ``P`` (forbes2012.params.Params) and the fixed controller (StateSpace)."""

    P: object
    controller: str
    rate: str
    ctrl: object
    nominal: dict


def check_settings(settings: dict) -> None:
    """``controller`` in {h2, hybrid}, ``rate`` in {filtered, ideal}."""
    for key in settings:
        if key not in ("controller", "rate"):
            raise ParameterError(f"unknown key '{key}' (allowed: controller, rate)")
    if settings.get("controller") not in CONTROLLERS:
        raise ParameterError(f"'controller' must be one of {CONTROLLERS}, got {settings.get('controller')!r}")
    if settings.get("rate") not in RATES:
        raise ParameterError(f"'rate' must be one of {RATES}, got {settings.get('rate')!r}")


@functools.lru_cache(maxsize=2)
def _design(data_dir: str):
    """(P, {"h2": g2*, "hybrid": g2}) on the nominal plant, once per process."""
    from replicate.forbes2012 import design as D
    from replicate.forbes2012.hybrid_design import design_hybrid
    from replicate.forbes2012.params import load

    P = load(Path(data_dir))
    syn = design_hybrid(P, D.plants(P))
    return P, {"h2": syn.g2star, "hybrid": syn.g2}


def setup(data_root, settings: dict, results_root=None) -> Context:
    check_settings(settings)
    P, ctrls = _design(str(Path(data_root) / "forbes2012"))
    b, c, lp = P.beam(), P.calibrated, P.loop
    nominal = {"EI": b.EI, "rhoA": b.rhoA, "J_h": b.J_h, "m_p": b.m_p, "J_p": b.J_p,
               "modal_damping": c.modal_damping, "hub_damping": c.hub_damping,
               "omega_f": lp.omega_f, "zeta_f": lp.zeta_f}
    return Context(P=P, controller=settings["controller"], rate=settings["rate"], ctrl=ctrls[settings["controller"]], nominal=nominal)


def nominal(ctx: Context) -> dict:
    return dict(ctx.nominal)


def plants(ctx: Context, plant: dict):
    """(P with the sampled filter, forbes2012.design.Plants of the sampled link)."""
    from replicate.forbes2012 import design as D

    P = replace(ctx.P, loop=replace(ctx.P.loop, omega_f=plant["omega_f"], zeta_f=plant["zeta_f"]))
    beam = replace(ctx.P.beam(), EI=plant["EI"], rhoA=plant["rhoA"], J_h=plant["J_h"], m_p=plant["m_p"],
                   J_p=plant["J_p"])
    return P, D.plants(P, beam=beam, modal_damping=plant["modal_damping"], hub_damping=plant["hub_damping"])


def evaluate(ctx: Context, plant: dict) -> Evaluation:
    """alpha [1/s] of the loop g1 / g2 and its H2 norm J2 (None when unstable)."""
    from replicate.core.h2 import GeneralizedPlant, UnstableError, closed_loop, h2_norm
    from replicate.forbes2012 import design as D

    P, pl = plants(ctx, plant)
    g = pl.g1 if ctx.rate == "filtered" else pl.g1star
    alpha = float(np.max(D.closed_loop_poles(g, ctx.ctrl).real))
    if not alpha < 0:
        return Evaluation(alpha=alpha, cost=None)
    G = D.h2_generalized_plant(P, pl)
    if ctx.rate == "filtered":
        nf = pl.g1.n - pl.g1star.n
        G = GeneralizedPlant(pl.g1.A, np.vstack([G.B1, np.zeros((nf, G.B1.shape[1]))]), pl.g1.B,
                             np.hstack([G.C1, np.zeros((G.C1.shape[0], nf))]), pl.g1.C, G.D12, G.D21)
    cl = closed_loop(G, ctx.ctrl.A, ctx.ctrl.B, ctx.ctrl.C)
    try:
        cost = h2_norm(cl.A, cl.B, cl.C)
    except UnstableError:  # within STABILITY_MARGIN of the axis
        cost = None
    return Evaluation(alpha=alpha, cost=cost)
