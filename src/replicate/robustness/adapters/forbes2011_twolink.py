"""Forbes 2011 two-link controllers for the robustness sweep (Sec. 6): the decoupled
third-order SPR controllers (Sec. 6.1), a Ritz controller of Table 4 (Sec. 6.2) and the
full-order SPR controller (Sec. 6.3), read from ``results/forbes2011/<design>/systems.json``
(the controller ``{A, B, C, D}``, D = 0, and the 2 x 2 proportional gain
``plant.parameters.Kp``; for ``table4`` the printed row ``n`` of ``designs``).

Plant: the two-link arm linearized about theta_b (:func:`replicate.forbes2011.twolink.model.linearize`
of the arm of Table 3, :func:`replicate.forbes2011.twolink.plant.generalized_plant` with
the Kp loop closed: eq. (4)); perturbed: the link mass m_link [kg] and Young's modulus E
[Pa] (both links alike, as Table 3 prints one value), the link-1 payload (motor 2) m_tip1
[kg], J_tip1 [kg m^2] and the link-2 payload m_tip2 [kg], J_tip2 [kg m^2] (the paper's
robustness runs scale the link-2 payload by 0.5 and 1.5). The assumed modes stay those of
the nominal links (clamped-free, which do not depend on the masses).

Loop ``u = -G y``; cost ``J2`` [-]: the closed-loop H2 norm of eq. (4) (the modal
:func:`replicate.robustness.batch.h2_norm`; on these loops :func:`replicate.core.h2.h2_balanced`
errs by up to 2e-6 and the unbalanced formula by up to 65 %), None when unstable.
:func:`evaluate` builds one sample with the paper's model; :func:`evaluate_batch` stacks the
plant in the lifted form (:func:`replicate.robustness.batch.lift`) affine in the Table 3 values.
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
           "loop_stack", "evaluate_batch"]

PARAMETERS = ("m_link", "E", "m_tip1", "J_tip1", "m_tip2", "J_tip2")
DATA = ("forbes2011/twolink.yaml",)
COST = "J2"
COST_UNIT = "-"
DESIGNS = ("twolink_decoupled", "twolink_full_order", "table4")
#: printed Table 4 rows (orders n of the MIMO Ritz controller)
TABLE4_ORDERS = (1, 2, 3, 4, 5)


@dataclass(frozen=True)
class Context:
    """``data_dir`` of twolink.yaml, Kp (2 x 2) [N/m] and the controller."""

    data_dir: str
    Kp: np.ndarray
    Ac: np.ndarray
    Bc: np.ndarray
    Cc: np.ndarray

    @property
    def P(self):
        return _load(self.data_dir)


def check_settings(settings: dict) -> None:
    """``design`` in {twolink_decoupled, twolink_full_order, table4}; ``n`` (1..5) with table4 only."""
    _a.check_design_settings(settings, DESIGNS, "table4", TABLE4_ORDERS)


def needs(settings: dict) -> tuple:
    """Result files (under ``results/``) that :func:`setup` reads."""
    return (f"forbes2011/{settings['design']}/systems.json",)


def check_systems(doc, settings: dict):
    """``(Kp, Ac, Bc, Cc, plant entry)`` of the design, or a one-line ParameterError naming the key."""
    pre, node = _a.design_entry(doc, settings, "table4", "Table 4")
    Ac, Bc, Cc = _a.strictly_proper(node["controller"], pre, 2)
    pars = node["plant"].get("parameters")
    Kp = np.asarray(pars.get("Kp") if isinstance(pars, dict) else None, dtype=object)
    if Kp.shape != (2, 2) or not all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in Kp.ravel()):
        raise ParameterError(f"key '{pre}plant.parameters.Kp' must be a 2 x 2 matrix of numbers")
    return Kp.astype(float), Ac, Bc, Cc, node["plant"]


@functools.lru_cache(maxsize=2)
def _load(data_dir: str):
    from replicate.forbes2011.twolink.params import load

    return load(Path(data_dir))


def _plant(P, Kp, plant: dict):
    """(generalized plant, linear model) of the arm with the sampled Table 3 values."""
    from replicate.forbes2011.twolink import model
    from replicate.forbes2011.twolink.plant import generalized_plant

    Q = replace(P, table3=replace(P.table3, **{k: plant[k] for k in PARAMETERS}))
    lin = model.linearize(Q.arm(), np.array(P.manoeuvre.theta_b), P.manoeuvre.mu)
    return generalized_plant(lin, P.W(), Kp), lin


def setup(data_root, settings: dict, results_root=None) -> Context:
    """The design from ``results_root/forbes2011/<design>/systems.json``; its stored plant
    must be the nominal linearized plant of ``data_root/forbes2011/twolink.yaml`` (else stale)."""
    from replicate.runtime.result import ComputeError
    from replicate.io.systems import split_plant

    check_settings(settings)
    _, path, (Kp, Ac, Bc, Cc, stored) = _a.read_checked(results_root, needs(settings)[0], check_systems, settings)
    ctx = Context(data_dir=str(Path(data_root) / "forbes2011"), Kp=Kp, Ac=Ac, Bc=Bc, Cc=Cc)
    G = _plant(ctx.P, Kp, nominal(ctx))[0]
    try:
        S = split_plant(stored)
    except (KeyError, TypeError, ValueError) as exc:
        raise ComputeError(f"{path}: the stored plant is not a generalized plant ({exc})") from None
    for k in ("A", "B1", "B2"):
        mine, theirs = getattr(G, k), getattr(S, k)
        if theirs.shape != mine.shape or not np.allclose(theirs, mine, rtol=1e-9, atol=1e-9 * np.abs(mine).max()):
            raise ComputeError(f"{path}: the stored plant's {k} is not that of data/forbes2011/twolink.yaml at its Kp "
                               f"(stale, or designed under other weights: rebuild results/forbes2011/"
                               f"{settings['design']})")
    return ctx


def nominal(ctx: Context) -> dict:
    """m_link [kg], E [Pa], m_tip1 [kg], J_tip1 [kg m^2], m_tip2 [kg], J_tip2 [kg m^2] of Table 3."""
    t = ctx.P.table3
    return {q: getattr(t, q) for q in PARAMETERS}


def loop_matrices(ctx: Context, plant: dict):
    """(A, B, C) of the closed loop w -> z of one sample, through the paper's model."""
    from replicate.core.h2 import closed_loop

    cl = closed_loop(_plant(ctx.P, ctx.Kp, plant)[0], ctx.Ac, ctx.Bc, ctx.Cc)
    return cl.A, cl.B, cl.C


def evaluate(ctx: Context, plant: dict) -> Evaluation:
    """alpha [1/s] of the linearized closed loop and its H2 norm J2 (None when unstable)."""
    return _a.h2_evaluate(*loop_matrices(ctx, plant))


# ----- the batched path -------------------------------------------------------------


def plant_key(ctx: Context):
    """Designs with the same Kp share the stacked plants."""
    return ("forbes2011_twolink", ctx.data_dir, ctx.Kp.tobytes())


@functools.lru_cache(maxsize=16)
def _fit(data_dir: str, kp: bytes):
    """The linearized generalized plant, lifted by the linear mass matrix
    (:func:`replicate.robustness.batch.lift`), affine in the Table 3 values."""
    from replicate.robustness.batch import affine, lift

    P = _load(data_dir)
    Kp = np.frombuffer(kp).reshape(2, 2)

    def mats(p):
        G, lin = _plant(P, Kp, p)
        return lift(lin["M"], {k: getattr(G, k) for k in ("A", "B1", "B2", "C1", "C2", "D12", "D21")})

    return affine(mats, {q: getattr(P.table3, q) for q in PARAMETERS}, PARAMETERS, "forbes2011 two-link plant")


def plant_batch(ctx: Context, P: dict) -> dict:
    """The stacked generalized plants ``{A, B1, B2, C1, C2, D12, D21}`` of the samples."""
    from replicate.robustness.batch import unlift

    return unlift(_fit(ctx.data_dir, ctx.Kp.tobytes())(P))


def loop_stack(ctx: Context, pb: dict):
    """(A, B, C) of the stacked closed loops w -> z (:func:`loop_matrices` of each sample)."""
    return _a.h2_loop_stack(ctx, pb)


def evaluate_batch(ctx: Context, pb: dict, P: dict) -> Batch:
    """alpha [1/s] and J2 [-] (NaN when not Hurwitz) of the stacked loops."""
    return _a.h2_evaluate_batch(loop_stack(ctx, pb))
