"""The frozen objects a result's ``compute()`` returns.

A result module (``replicate.<paper>.<result>``) exposes ``compute(config) -> Result``.
It does no I/O: :mod:`replicate.cli` writes ``Result.values`` to ``summary.json``, each
:class:`Series` to ``<name>.mcap`` and ``Result.systems`` to ``systems.json``.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Mapping

import numpy as np

from replicate.io.systems import system

__all__ = ["Series", "Result", "ComputeError", "system_dict"]


class ComputeError(RuntimeError):
    """A computation that failed (solver status, non-convergence, unstable loop).

    ``cli compute`` turns it into a summary with ``status: failed`` and its message.
    """


@dataclass(frozen=True)
class Series:
    """One simulated run, written to one MCAP file.

    Parameters
    ----------
    name : str
        File stem: ``results/<paper>/<result>/<name>.mcap``.
    t : ndarray, shape (N,)
        Simulation time [s], non-decreasing.
    channels : mapping
        ``{topic: {field: array}}``; each array has length N (scalars per sample) or
        shape (N, k) (a small vector per sample).
    units : mapping
        ``{field: unit}`` for the fields (SI).
    solver : mapping
        Integrator or discretization and its tolerances (written to MCAP metadata).
    """

    name: str
    t: np.ndarray
    channels: Mapping[str, Mapping[str, np.ndarray]]
    units: Mapping[str, str] = field(default_factory=dict)
    solver: Mapping[str, Any] = field(default_factory=dict)

    def __post_init__(self):
        t = np.asarray(self.t, dtype=float)
        if t.ndim != 1:
            raise ValueError(f"series {self.name}: t must be one-dimensional")
        if t.size and (not np.all(np.isfinite(t)) or np.any(np.diff(t) < 0)):
            raise ValueError(f"series {self.name}: t must be finite and non-decreasing")
        for topic, fields in self.channels.items():
            for key, arr in fields.items():
                if np.shape(arr)[:1] != (t.size,):
                    raise ValueError(
                        f"series {self.name}: {topic}.{key} has {np.shape(arr)[:1]} samples, t has {t.size}"
                    )


@dataclass(frozen=True)
class Result:
    """What ``compute()`` returns.

    Parameters
    ----------
    values : mapping
        Scalar results (numbers, lists, booleans, None), SI units unless the key says
        otherwise (``_deg``, ``_db``, ``_hz``). No timings, dates or paths.
    units : mapping
        ``{key: unit}`` for ``values``.
    status : {"ok", "failed"}
    message : str
        Human-readable status detail (the solver's message on failure).
    series : tuple of Series
        Time series to log (one MCAP file each).
    systems : mapping or None
        Named linear systems for ``systems.json``, each ``{A, B, C, D}`` (plain nested lists,
        built with :mod:`replicate.io.systems`; format and loop convention:
        ``workflow/schemas/systems.schema.json``), or lists / groups of them.
    provenance : mapping
        Solver names, iteration counts, timings: anything that may differ between runs
        without the result differing.
    """

    values: Mapping[str, Any]
    units: Mapping[str, str] = field(default_factory=dict)
    status: str = "ok"
    message: str = ""
    series: tuple = ()
    systems: Mapping[str, Any] | None = None
    provenance: Mapping[str, Any] = field(default_factory=dict)


def system_dict(A, B, C, D) -> dict:
    """A state-space system as plain nested lists ``{"A", "B", "C", "D"}``
    (:func:`replicate.io.systems.system`, the one format of ``systems.json``)."""
    return system(A, B, C, D)
