"""Controllers the robustness Monte Carlo can sweep: one adapter module per paper (and plant).

An adapter is a module ``replicate.robustness.adapters.<name>`` with

``PARAMETERS`` : tuple of str
    Names of the plant parameters it understands (the keys of the dicts below); the
    distributions of ``data/robustness/montecarlo.yaml`` may perturb any of them.
``DATA`` : tuple of str
    Files under ``data/`` that ``setup`` reads (inputs of the shard rules, so editing a
    paper's parameters reruns the sweep).
``COST``, ``COST_UNIT`` : str
    Name and SI unit of the paper's cost it returns (``tip_rms`` [rad], ``J2`` [-], ...).
``check_settings(settings: dict) -> None``
    Reject bad ``settings`` (from ``montecarlo.yaml``) with a one-line ParameterError.
``needs(settings: dict) -> tuple of str``
    Result files under ``results/`` that ``setup`` reads: the ``systems.json`` of the
    result that designed (or defined) the controller. Inputs of the shard rules: the sweep
    tests exactly the controllers the papers' results report, and never redesigns one.
``check_systems(doc: dict, settings: dict)``
    Reject a ``systems.json`` document without the entries ``setup`` reads, or with the
    wrong shapes, with a one-line ParameterError naming the key (run at DAG-build time on
    the files that exist, :func:`replicate.robustness.workflow.result_files`).
``setup(data_root: Path, settings: dict, results_root: Path) -> ctx``
    Everything that does not depend on the sampled plant, once per process (and so once
    per shard): the nominal parameters from ``data_root/<paper>/``, the controller read
    from ``results_root``, then held fixed while the plant varies. Deterministic. A missing
    or malformed design is a ComputeError naming the file.
``nominal(ctx) -> dict[str, float]``
    The nominal plant parameters, SI.
``evaluate(ctx, plant: dict[str, float]) -> Evaluation``
    One sample, through the paper's own model functions (the reference): the largest
    real part of the closed-loop poles ``alpha`` [1/s] (for a sampled loop ln|z|/Ts of
    its largest eigenvalue, so both are in 1/s and stable means alpha < 0) and the cost
    (``None`` if the loop is unstable or the cost undefined).
``plant_key(ctx)``, ``plant_batch(ctx, P: dict[str, ndarray]) -> object``
    The perturbed plants of a stack of samples (``P``: one array per parameter), shared
    by the controllers whose ``plant_key`` is equal.
``evaluate_batch(ctx, plants, P) -> Batch``
    ``evaluate`` for the whole stack at once (stacked closed-loop matrices, one
    ``numpy.linalg.eigvals`` call, the cost batched); NaN cost where ``evaluate`` gives None.

Each evaluation is a function of (ctx, sample) alone, whichever samples share its stack:
the sweep relies on this to give the same result for any number of shards. Adapters
import heavy libraries inside their functions (DESIGN.md, Startup cost).

Adding a controller of a paper already here is a ``controllers:`` entry in
``data/robustness/montecarlo.yaml``; a new plant is an adapter module plus a ``plants:``
entry. Nothing in the sweep, the rules or the figure changes.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

__all__ = ["Evaluation", "Batch", "NAMES", "adapter", "read_design", "read_checked", "check_design_settings",
           "design_entry", "strictly_proper", "h2_evaluate", "h2_loop_stack", "h2_evaluate_batch"]

#: the adapter modules (``controllers.<c>.adapter`` in montecarlo.yaml names one)
NAMES = ("damaren2000", "forbes2011", "forbes2011_twolink", "forbes2012")


def adapter(name: str):
    """The adapter module ``name`` (one of :data:`NAMES`). Imported by a plain import
    statement, not by a computed module name, so the DAG's import walk sees every adapter as
    a code input of the Monte Carlo (an edit to one reruns it); KeyError for another name."""
    from replicate.robustness.adapters import damaren2000, forbes2011, forbes2011_twolink, forbes2012

    return {"damaren2000": damaren2000, "forbes2011": forbes2011, "forbes2011_twolink": forbes2011_twolink,
            "forbes2012": forbes2012}[name]


@dataclass(frozen=True)
class Evaluation:
    """What ``evaluate`` returns: ``alpha`` [1/s] and ``cost`` (unit ``COST_UNIT``, or None)."""

    alpha: float
    cost: float | None


@dataclass(frozen=True)
class Batch:
    """What ``evaluate_batch`` returns: ``alpha`` (N,) [1/s] and ``cost`` (N,) (NaN: none)."""

    alpha: np.ndarray
    cost: np.ndarray


def read_design(results_root, relpath: str):
    """``(doc, path)`` of ``results_root/relpath`` (a systems.json, schema-validated); a
    missing, unreadable or malformed file is a ComputeError naming it."""
    from replicate.runtime.result import ComputeError
    from replicate.errors import InputError
    from replicate.io.systems import read_systems

    if results_root is None:
        raise ComputeError(f"the controller is read from results/{relpath}: no results directory given")
    path = Path(results_root) / relpath
    try:
        return read_systems(path), path
    except (OSError, InputError, ValueError) as exc:
        raise ComputeError(f"{path}: no usable controller ({type(exc).__name__}: {exc})") from None


def read_checked(results_root, relpath: str, check, settings: dict):
    """``(doc, path, check(doc, settings))``: :func:`read_design` and the adapter's
    ``check_systems``; what the check rejects is a ComputeError naming the file."""
    from replicate.runtime.result import ComputeError
    from replicate.params import ParameterError

    doc, path = read_design(results_root, relpath)
    try:
        return doc, path, check(doc, settings)
    except (ParameterError, TypeError, ValueError, KeyError, AttributeError, IndexError) as exc:
        raise ComputeError(f"{path}: {exc if isinstance(exc, ParameterError) else type(exc).__name__}") from None


# ----- helpers of the adapters whose controllers are Forbes 2011 designs -----------------


def check_design_settings(settings: dict, designs: tuple, table: str, orders: tuple) -> None:
    """``design`` one of ``designs``; ``n`` (one of ``orders``) with the design ``table`` only."""
    from replicate.params import ParameterError

    allowed = ("design", "n") if settings.get("design") == table else ("design",)
    for key in settings:
        if key not in allowed:
            raise ParameterError(f"unknown key '{key}' (allowed: {', '.join(allowed)})")
    if settings.get("design") not in designs:
        raise ParameterError(f"'design' must be one of {designs}, got {settings.get('design')!r}")
    if settings["design"] == table and (type(settings.get("n")) is not int or settings["n"] not in orders):
        raise ParameterError(f"'n' must be one of {orders} for design {table}, got {settings.get('n')!r}")


def design_entry(doc, settings: dict, table: str, rows: str):
    """``(prefix, {plant, controller, ...})`` of a design in a Forbes 2011 systems.json: the
    document itself, or row ``n`` of its ``designs`` list for the design ``table``."""
    from replicate.params import ParameterError

    node, pre = doc, ""
    if settings["design"] == table:
        n = settings["n"]
        designs = doc.get("designs") if isinstance(doc, dict) else None
        if not isinstance(designs, list) or len(designs) < n:
            raise ParameterError(f"key 'designs' must list the printed {rows} rows 1..{n}")
        pre, node = f"designs[{n - 1}].", designs[n - 1]
    if not isinstance(node, dict) or not isinstance(node.get("controller"), dict) \
            or not isinstance(node.get("plant"), dict):
        raise ParameterError(f"key '{pre}controller' or '{pre}plant' missing")
    return pre, node


def strictly_proper(entry, pre: str, m: int):
    """``(Ac, Bc, Cc)`` of a controller entry with ``m`` inputs and outputs and D = 0 (the loop
    of eq. (4) of Forbes 2011), or a one-line ParameterError naming the key."""
    from replicate.io.systems import matrices
    from replicate.params import ParameterError

    try:
        Ac, Bc, Cc, Dc = matrices(entry)
    except (KeyError, TypeError, ValueError) as exc:
        raise ParameterError(f"key '{pre}controller' is not a system ({type(exc).__name__}: {exc})") from None
    nc = Ac.shape[0]
    if Ac.shape != (nc, nc) or Bc.shape != (nc, m) or Cc.shape != (m, nc) or Dc.shape != (m, m):
        raise ParameterError(f"key '{pre}controller' must map {m} input(s) to {m} output(s) "
                             f"(A n x n, B n x {m}, C {m} x n, D {m} x {m})")
    if np.any(Dc != 0):
        raise ParameterError(f"key '{pre}controller.D' is not zero (the loop of eq. (4) takes a strictly proper "
                             f"controller)")
    return Ac, Bc, Cc


def h2_evaluate(A, B, C) -> Evaluation:
    """alpha [1/s] (``eigvals``) and the H2 norm (None when unstable) of one closed loop w -> z."""
    from replicate.robustness.batch import h2_norm_one

    alpha = float(np.max(np.linalg.eigvals(A).real))
    return Evaluation(alpha=alpha, cost=h2_norm_one(A, B, C, alpha) if alpha < 0 else None)


def h2_loop_stack(ctx, pb: dict):
    """(A, B, C) of the stacked closed loops w -> z of generalized plants ``pb`` with the
    fixed controller ``ctx.Ac, ctx.Bc, ctx.Cc``."""
    from replicate.robustness.batch import closed_loop

    return closed_loop(pb, ctx.Ac, ctx.Bc, ctx.Cc)


def h2_evaluate_batch(stack) -> Batch:
    """alpha [1/s] and the H2 norm (NaN when not Hurwitz) of stacked loops (A, B, C)."""
    from replicate.robustness.batch import h2_norm

    alpha, cost = h2_norm(*stack)
    return Batch(alpha=alpha, cost=cost)
