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

__all__ = ["Evaluation", "Batch", "NAMES", "adapter", "read_design"]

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
    from replicate.core.result import ComputeError
    from replicate.errors import InputError
    from replicate.io.systems import read_systems

    if results_root is None:
        raise ComputeError(f"the controller is read from results/{relpath}: no results directory given")
    path = Path(results_root) / relpath
    try:
        return read_systems(path), path
    except (OSError, InputError, ValueError) as exc:
        raise ComputeError(f"{path}: no usable controller ({type(exc).__name__}: {exc})") from None
