"""Forbes 2011 single-link controllers for the robustness sweep: every SPR design -- the
third-order controller (Sec. 5.1), a Ritz controller of Table 2 (Sec. 5.2), the full-order
controller (Sec. 5.3) -- and the unconstrained H2 (LQG) controller, under the primary
weights, exactly as the paper's results designed them: read from
``results/forbes2011/<design>/systems.json`` (the controller ``{A, B, C, D}``, D = 0, and
the proportional gain ``parameters.Kp`` of the plant; for ``table2`` the printed row
``n`` of ``designs``), so the sweep never re-runs an optimization and always tests the
controllers the replication reports.

Plant: the Euler-Bernoulli link on a hub with a tip mass (Table 1,
:func:`replicate.forbes2011.model.generalized_plant` with the Kp loop closed, the generalized
plant of eq. (4)); perturbed: link mass m [kg], Young's modulus E [Pa] (EI), hub inertia
J_hub [kg m^2] and tip mass m_tip [kg]. As in the paper's robustness map, the perturbed
plant keeps the nominal assumed modes (only M and K change).

Loop ``u = -G y`` (Forbes 2011, Sec. 4); cost ``J2`` [-]: the closed-loop H2 norm of
eq. (4) (the modal :func:`replicate.robustness.batch.h2_norm`: the loops mix stiffness
~1e4 with coordinates ~1e-3, where the unbalanced Gramian formula errs by up to 2e-7),
None when unstable. :func:`evaluate` builds one sample with the paper's model;
:func:`evaluate_batch` stacks the plant affine in m, E, J_hub, m_tip in the form
:func:`replicate.robustness.batch.lift` fits to
:func:`~replicate.forbes2011.model.generalized_plant` itself.
"""
from __future__ import annotations

import functools
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from replicate.params import ParameterError
from replicate.robustness import adapters as _a
from replicate.robustness.adapters import Batch, Evaluation

__all__ = ["PARAMETERS", "DATA", "COST", "COST_UNIT", "DESIGNS", "Context", "check_settings", "needs",
           "check_systems", "setup", "nominal", "loop_matrices", "evaluate", "plant_key", "plant_batch",
           "loop_stack", "evaluate_batch", "spread_members", "SPREAD"]

PARAMETERS = ("m", "E", "J_hub", "m_tip")
DATA = ("forbes2011/parameters.yaml",)
COST = "J2"
COST_UNIT = "-"
DESIGNS = ("third_order", "full_order", "h2_optimal", "table2")
#: printed Table 2 rows (orders n of the Ritz controller, eq. (6))
TABLE2_ORDERS = (1, 2, 3, 4, 5)
#: a member of a design's near-optimal set (results/forbes2011/design_spread, issue 24):
#: settings ``{design: design_spread, of: <design>, member: k}``, k = 0 the reported design
SPREAD = "design_spread"
#: the sweep designs that have a set, and the design_spread name of each
SPREAD_OF = {"third_order": "third_order", "full_order": "full_order"}


@dataclass(frozen=True)
class Context:
    """``data_dir`` of parameters.yaml (``P``: forbes2011.params.Params), Kp [N/m] and the controller."""

    data_dir: str
    Kp: float
    Ac: np.ndarray
    Bc: np.ndarray
    Cc: np.ndarray

    @property
    def P(self):
        return _load(self.data_dir)


def check_settings(settings: dict) -> None:
    """``design`` in {third_order, full_order, h2_optimal, table2}; ``n`` (1..5) with table2 only;
    or a set member ``{design: design_spread, of: third_order | full_order, member: k >= 0}``."""
    if settings.get("design") == SPREAD:
        for key in settings:
            if key not in ("design", "of", "member"):
                raise ParameterError(f"unknown key '{key}' (allowed: design, of, member)")
        if settings.get("of") not in SPREAD_OF:
            raise ParameterError(f"'of' must be one of {tuple(SPREAD_OF)}, got {settings.get('of')!r}")
        k = settings.get("member")
        if type(k) is not int or k < 0:
            raise ParameterError(f"'member' must be a non-negative integer, got {k!r}")
        return
    _a.check_design_settings(settings, DESIGNS, "table2", TABLE2_ORDERS)


def spread_members(data_root, settings: dict) -> list[dict]:
    """Settings of every member of the design's near-optimal set (``montecarlo.yaml``
    ``design_spread: true``): slots 0..members of data/forbes2011/parameters.yaml
    ``design_spread``; ParameterError when the design has none."""
    design = settings.get("design")
    P = _load(str(Path(data_root) / "forbes2011"))
    if design not in SPREAD_OF or SPREAD_OF[design] not in P.design_spread.designs:
        have = [d for d, s in SPREAD_OF.items() if s in P.design_spread.designs]
        raise ParameterError(f"design {design!r} has no design spread (data/forbes2011/parameters.yaml "
                             f"design_spread.designs; sweep designs with one: {', '.join(have) or 'none'})")
    return [{"design": SPREAD, "of": SPREAD_OF[design], "member": k} for k in range(P.design_spread.members + 1)]


def needs(settings: dict) -> tuple:
    """Result files (under ``results/``) that :func:`setup` reads."""
    return (f"forbes2011/{settings['design']}/systems.json",)


def check_systems(doc, settings: dict):
    """``(Kp, Ac, Bc, Cc, plant entry)`` of the design, or a one-line ParameterError naming the key."""
    if settings["design"] == SPREAD:
        of, k = settings["of"], settings["member"]
        slots = doc.get(of) if isinstance(doc, dict) else None
        if not isinstance(slots, list) or len(slots) <= k:
            raise ParameterError(f"key '{of}' must list the set's members 0..{k}")
        pre, node = f"{of}[{k}].", slots[k]
        if not isinstance(node, dict) or not isinstance(node.get("controller"), dict) \
                or not isinstance(node.get("plant"), dict):
            raise ParameterError(f"key '{pre}controller' or '{pre}plant' missing")
    else:
        pre, node = _a.design_entry(doc, settings, "table2", "Table 2")
    Ac, Bc, Cc = _a.strictly_proper(node["controller"], pre, 1)
    pars = node["plant"].get("parameters")
    Kp = pars.get("Kp") if isinstance(pars, dict) else None
    if isinstance(Kp, bool) or not isinstance(Kp, (int, float)) or not Kp > 0:
        raise ParameterError(f"key '{pre}plant.parameters.Kp' must be a positive number, got {Kp!r}")
    return float(Kp), Ac, Bc, Cc, node["plant"]


@functools.lru_cache(maxsize=2)
def _load(data_dir: str):
    from replicate.forbes2011.params import load

    return load(Path(data_dir))


def _plant(P, Kp: float, plant: dict):
    from replicate.forbes2011 import model as mdl

    link = replace(P.link, **{k: plant[k] for k in PARAMETERS})
    return mdl.generalized_plant(link, P.disc, P.mu, Kp, P.weights, basis_link=P.link)


def setup(data_root, settings: dict, results_root=None) -> Context:
    """The design from ``results_root/forbes2011/<design>/systems.json``; its stored plant
    must be the nominal plant of ``data_root/forbes2011/parameters.yaml`` (else stale)."""
    from replicate.runtime.result import ComputeError

    check_settings(settings)
    _, path, (Kp, Ac, Bc, Cc, stored) = _a.read_checked(results_root, needs(settings)[0], check_systems, settings)
    ctx = Context(data_dir=str(Path(data_root) / "forbes2011"), Kp=Kp, Ac=Ac, Bc=Bc, Cc=Cc)
    A = _plant(ctx.P, Kp, nominal(ctx)).A
    if np.shape(stored.get("A")) != A.shape or not np.allclose(stored["A"], A, rtol=1e-9, atol=1e-9 * np.abs(A).max()):
        raise ComputeError(f"{path}: the stored plant is not the nominal plant of data/forbes2011/parameters.yaml "
                           f"at its Kp (stale: rebuild results/forbes2011/{settings['design']})")
    return ctx


def nominal(ctx: Context) -> dict:
    """m [kg], E [Pa], J_hub [kg m^2], m_tip [kg] of Table 1."""
    k = ctx.P.link
    return {q: getattr(k, q) for q in PARAMETERS}


def loop_matrices(ctx: Context, plant: dict):
    """(A, B, C) of the closed loop w -> z of one sample, through the paper's model."""
    from replicate.core.h2 import closed_loop

    cl = closed_loop(_plant(ctx.P, ctx.Kp, plant), ctx.Ac, ctx.Bc, ctx.Cc)
    return cl.A, cl.B, cl.C


def evaluate(ctx: Context, plant: dict) -> Evaluation:
    """alpha [1/s] of the closed loop of eq. (4) and its H2 norm J2 (None when unstable)."""
    return _a.h2_evaluate(*loop_matrices(ctx, plant))


# ----- the batched path -------------------------------------------------------------


def plant_key(ctx: Context):
    """Designs with the same Kp share the stacked plants."""
    return ("forbes2011", ctx.data_dir, ctx.Kp)


@functools.lru_cache(maxsize=16)
def _fit(data_dir: str, Kp: float):
    """eq. (4)'s generalized plant, lifted by M (:func:`replicate.robustness.batch.lift`), as
    affine functions of m, E, J_hub, m_tip (the paper's model at the nominal point and one
    point per parameter)."""
    from replicate.forbes2011 import model as mdl
    from replicate.robustness.batch import affine, lift

    P = _load(data_dir)

    def mats(p):
        G = _plant(P, Kp, p)
        M = mdl.mass_stiffness(replace(P.link, **p), P.disc, P.link)[0]
        return lift(M, {k: getattr(G, k) for k in ("A", "B1", "B2", "C1", "C2", "D12", "D21")})

    p0 = {q: getattr(P.link, q) for q in PARAMETERS}
    return affine(mats, p0, PARAMETERS, "forbes2011 generalized_plant")


def plant_batch(ctx: Context, P: dict) -> dict:
    """The stacked generalized plants ``{A, B1, B2, C1, C2, D12, D21}`` of the samples."""
    from replicate.robustness.batch import unlift

    return unlift(_fit(ctx.data_dir, ctx.Kp)(P))


def loop_stack(ctx: Context, pb: dict):
    """(A, B, C) of the stacked closed loops w -> z (:func:`loop_matrices` of each sample)."""
    return _a.h2_loop_stack(ctx, pb)


def evaluate_batch(ctx: Context, pb: dict, P: dict) -> Batch:
    """alpha [1/s] and J2 [-] (NaN when not Hurwitz) of the stacked loops."""
    return _a.h2_evaluate_batch(loop_stack(ctx, pb))
