"""Controllers the robustness Monte Carlo can sweep: one adapter module per paper.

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
``needs(settings: dict) -> tuple of str`` (optional)
    Result files under ``results/`` that ``setup`` reads, e.g. the designed controller in
    ``forbes2011/third_order/systems.json`` (inputs of the shard rules: the sweep then
    tests exactly the controllers the paper's results designed, without re-optimizing).
``setup(data_root: Path, settings: dict, results_root: Path | None) -> ctx``
    Everything that does not depend on the sampled plant, computed once per process (and
    so once per shard): the nominal parameters from ``data_root/<paper>/``, the
    controller (designed here on the *nominal* plant, or read from ``results_root``, and
    then held fixed while the plant varies). Must be deterministic.
``nominal(ctx) -> dict[str, float]``
    The nominal plant parameters, SI.
``evaluate(ctx, plant: dict[str, float]) -> Evaluation``
    Build the perturbed plant from ``plant`` (nominal values with some replaced by the
    sampler), close the loop with the fixed controller, and return the largest real
    part of the closed-loop poles ``alpha`` [1/s] (for a sampled loop ln|z|/Ts of its
    largest eigenvalue, so both are in 1/s and stable means alpha < 0) and the cost
    (``None`` if the loop is unstable or the cost undefined).

Each evaluation is a pure function of (ctx, plant): the sweep relies on this to give
the same result for any number of shards. Adapters import heavy libraries inside their
functions (DESIGN.md, Startup cost).

Adding a controller of another paper (Forbes 2011 SPR / Ritz designs, Forbes 2012 H2 and
hybrid) is a new module here plus a ``plants:`` and ``controllers:`` entry in
``data/robustness/montecarlo.yaml``; nothing in the sweep, the rules or the figure changes.
"""
from __future__ import annotations

from dataclasses import dataclass

__all__ = ["Evaluation", "NAMES", "adapter"]

#: the adapter modules (``controllers.<c>.adapter`` in montecarlo.yaml names one)
NAMES = ("damaren2000", "forbes2011", "forbes2012")


def adapter(name: str):
    """The adapter module ``name`` (one of :data:`NAMES`). Imported by a plain import
    statement, not by a computed module name, so the DAG's import walk sees every adapter as
    a code input of the Monte Carlo (an edit to one reruns it); KeyError for another name."""
    from replicate.robustness.adapters import damaren2000, forbes2011, forbes2012

    return {"damaren2000": damaren2000, "forbes2011": forbes2011, "forbes2012": forbes2012}[name]


@dataclass(frozen=True)
class Evaluation:
    """What ``evaluate`` returns: ``alpha`` [1/s] and ``cost`` (unit ``COST_UNIT``, or None)."""

    alpha: float
    cost: float | None
