"""Forbes 2011 single-link controllers for the robustness sweep: the third-order SPR
controller (Sec. 5.1), the full-order SPR controller (Sec. 5.3) and the unconstrained H2
(LQG) controller, exactly as the paper's results designed them: read from
``results/forbes2011/<design>/systems.json`` (the controller ``{A, B, C, D}``, D = 0, and
the proportional gain ``parameters.Kp`` of the plant), so the sweep never re-runs an
optimization and always tests the controllers the replication reports.

Plant: the Euler-Bernoulli link on a hub with a tip mass (Table 1,
:func:`replicate.forbes2011.model.generalized_plant` with the Kp loop closed, the generalized
plant of eq. (4)); perturbed: link mass m [kg], Young's modulus E [Pa] (EI), hub inertia
J_hub [kg m^2] and tip mass m_tip [kg]. As in the paper's robustness map, the perturbed
plant keeps the nominal assumed modes (only M and K change).

Loop ``u = -G y`` (Forbes 2011, Sec. 4); cost ``J2`` [-]: the closed-loop H2 norm of
eq. (4) (:func:`replicate.core.h2.h2_norm`), None when unstable.
"""
from __future__ import annotations

import functools
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from replicate.params import ParameterError
from replicate.robustness.adapters import Evaluation

__all__ = ["PARAMETERS", "DATA", "COST", "COST_UNIT", "DESIGNS", "Context", "check_settings", "needs", "setup",
           "nominal", "evaluate"]

PARAMETERS = ("m", "E", "J_hub", "m_tip")
DATA = ("forbes2011/parameters.yaml",)
COST = "J2"
COST_UNIT = "-"
DESIGNS = ("third_order", "full_order", "h2_optimal")


@dataclass(frozen=True)
class Context:
    """Nominal parameters ``P`` (forbes2011.params.Params), Kp [N/m] and the controller."""

    P: object
    Kp: float
    Ac: np.ndarray
    Bc: np.ndarray
    Cc: np.ndarray


def check_settings(settings: dict) -> None:
    """``design`` in {third_order, full_order, h2_optimal}."""
    for key in settings:
        if key != "design":
            raise ParameterError(f"unknown key '{key}' (allowed: design)")
    if settings.get("design") not in DESIGNS:
        raise ParameterError(f"'design' must be one of {DESIGNS}, got {settings.get('design')!r}")


def needs(settings: dict) -> tuple:
    """Result files (under ``results/``) that :func:`setup` reads."""
    return (f"forbes2011/{settings['design']}/systems.json",)


@functools.lru_cache(maxsize=2)
def _load(data_dir: str):
    from replicate.forbes2011.params import load

    return load(Path(data_dir))


def setup(data_root, settings: dict, results_root=None) -> Context:
    from replicate.core.result import ComputeError

    check_settings(settings)
    if results_root is None:
        raise ComputeError("forbes2011 controllers are read from results/forbes2011/*/systems.json: "
                           "no results directory given")
    from replicate.io.schemas import SummaryError
    from replicate.io.systems import matrices, read_systems

    path = Path(results_root) / needs(settings)[0]
    try:
        doc = read_systems(path)
        Ac, Bc, Cc, Dc = matrices(doc["controller"])
        Kp = float(doc["plant"]["parameters"]["Kp"])
    except (OSError, SummaryError, ValueError, KeyError, TypeError) as exc:  # a missing or malformed design
        raise ComputeError(f"{path}: no usable controller ({type(exc).__name__}: {exc})") from None
    if np.any(Dc != 0):
        raise ComputeError(f"{path}: controller.D is not zero (the loop of eq. (4) takes a strictly proper controller)")
    return Context(P=_load(str(Path(data_root) / "forbes2011")), Kp=Kp, Ac=Ac, Bc=Bc, Cc=Cc)


def nominal(ctx: Context) -> dict:
    k = ctx.P.link
    return {"m": k.m, "E": k.E, "J_hub": k.J_hub, "m_tip": k.m_tip}


def evaluate(ctx: Context, plant: dict) -> Evaluation:
    """alpha [1/s] of the closed loop of eq. (4) and its H2 norm J2 (None when unstable)."""
    from replicate.core.h2 import UnstableError, closed_loop, h2_norm
    from replicate.forbes2011 import model as mdl

    P = ctx.P
    link = replace(P.link, m=plant["m"], E=plant["E"], J_hub=plant["J_hub"], m_tip=plant["m_tip"])
    G = mdl.generalized_plant(link, P.disc, P.mu, ctx.Kp, P.weights, basis_link=P.link)
    cl = closed_loop(G, ctx.Ac, ctx.Bc, ctx.Cc)
    alpha = float(np.max(np.linalg.eigvals(cl.A).real))
    if not alpha < 0:
        return Evaluation(alpha=alpha, cost=None)
    try:
        return Evaluation(alpha=alpha, cost=h2_norm(cl.A, cl.B, cl.C))
    except UnstableError:  # within STABILITY_MARGIN of the axis
        return Evaluation(alpha=alpha, cost=None)
