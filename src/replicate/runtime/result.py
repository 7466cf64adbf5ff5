"""The frozen objects a result's ``compute()`` returns, and the builder of its values.

A result module (``replicate.<paper>.<result>``, :attr:`replicate.registry.Entry.module`)
exposes ``compute(options, data_dir[, needs]) -> Result``:

``options`` : dict
    The result's own options: ``options["<paper>/<result>"]`` of the config the job runs
    with (``workflow/config.yaml`` merged with Snakemake's ``--configfile``/``--config``),
    checked against ``workflow/schemas/config.schema.yaml``; empty when it has none.
``data_dir`` : Path
    ``data/<paper>/`` (``parameters.yaml`` and the files of :attr:`~replicate.registry.Entry.data`).
``needs`` : dict, only if the entry declares :attr:`~replicate.registry.Entry.needs`
    ``{result: values}``: the ``values`` of the ``summary.json`` of each needed result of
    the same paper.

It does no I/O: :mod:`replicate.cli` writes ``Result.values`` and ``Result.units`` to
``summary.json``, each :class:`Series` to ``<name>.mcap`` and ``Result.systems`` to
``systems.json``. Values and units are added together with :class:`Values`, and a
:class:`Result` refuses a value without a unit.
"""
from __future__ import annotations

import sys
from dataclasses import dataclass, field
from typing import Any, Iterator, Mapping

import numpy as np

from replicate.errors import ComputeError  # noqa: F401  (re-exported: results raise it from here)
from replicate.io.mcaplog import SIMULATION_TIME
from replicate.io.systems import system

__all__ = ["Series", "Values", "Result", "MissingUnitError", "ComputeError", "system_dict"]




@dataclass(frozen=True)
class Series:
    """One simulated run, written to one MCAP file.

    Parameters
    ----------
    name : str
        File stem: ``results/<paper>/<result>/<name>.mcap``.
    t : ndarray, shape (N,)
        Simulation time [s], non-decreasing (or what ``time_axis`` says it is).
    channels : mapping
        ``{topic: {field: array}}``; each array has length N (scalars per sample) or
        shape (N, k) (a small vector per sample). Topic names obey the rule of the logs
        (:func:`replicate.io.mcaplog.topic_name`: ``/`` first, no dots); field names are
        identifiers.
    units : mapping
        ``{field: unit}`` for every field (SI; ``"1"`` for a dimensionless one): the writer
        refuses a field without one, and stores it in the schema keyword ``unit``.
    solver : mapping
        Integrator or discretization and its tolerances (written to MCAP metadata).
    descriptions : mapping
        ``{field: text}``, optional: what a field is, where its unit does not say it (the
        schema's ``description``).
    time_axis : str
        What ``t`` is, for the log's metadata record ``time`` (default: simulation time [s]).
    """

    name: str
    t: np.ndarray
    channels: Mapping[str, Mapping[str, np.ndarray]]
    units: Mapping[str, str] = field(default_factory=dict)
    solver: Mapping[str, Any] = field(default_factory=dict)
    descriptions: Mapping[str, str] = field(default_factory=dict)
    time_axis: str = SIMULATION_TIME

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


class MissingUnitError(ValueError):
    """A :class:`Result` whose ``values`` has keys without a unit (a programming error)."""


class Values:
    """The ``values`` of a summary, built with their units: every key is added with its unit.

    ``add`` and ``update`` store value and unit together, so a key cannot exist without
    its unit; a key is added once (adding it again is an error, which catches two
    computations writing the same key). ``values[key]`` reads a value back.

    Units are strings, SI in the house style: ``"rad/s"``, ``"N m"``, ``"1/s [re, im]"``;
    ``""`` for a pure number; a short description for a boolean, a label or a list whose
    elements are not one quantity (``"adaptive peak <= 1.5 x FF peak"``). A nested dict
    gets one unit for its key (say what its fields are in it).

    Examples
    --------
    >>> v = Values()
    >>> v.add("omega_1", 12.5, "rad/s")
    12.5
    >>> v.update({"J2": 2.8, "J2_printed": 2.8049}, "")
    >>> Result(v).units["omega_1"]
    'rad/s'
    """

    __slots__ = ("values", "units")

    def __init__(self) -> None:
        #: ``{key: value}`` in insertion order
        self.values: dict[str, Any] = {}
        #: ``{key: unit}``, the same keys
        self.units: dict[str, str] = {}

    def add(self, key: str, value: Any, unit: str) -> Any:
        """Add ``key`` with its ``value`` and ``unit``; return ``value``.

        Raises
        ------
        KeyError
            ``key`` was added before.
        TypeError
            ``unit`` is not a string.
        """
        if key in self.values:
            raise KeyError(f"values key {key!r} added twice")
        if not isinstance(unit, str):
            raise TypeError(f"unit of values key {key!r} is {unit!r}, not a string")
        self.values[key] = value
        self.units[key] = unit
        return value

    def update(self, mapping: Mapping[str, Any], unit: str | Mapping[str, str]) -> None:
        """Add every ``{key: value}`` of ``mapping``, all with the one ``unit``, or each with
        ``unit[key]`` when ``unit`` is a mapping (a key missing from it is an error)."""
        for key, value in mapping.items():
            if isinstance(unit, str):
                self.add(key, value, unit)
            elif key in unit:
                self.add(key, value, unit[key])
            else:
                raise MissingUnitError(f"values key {key!r} has no unit in {sorted(unit)}")

    def extend(self, other: "Values") -> None:
        """Add every key of ``other`` with its unit."""
        self.update(other.values, other.units)

    def __getitem__(self, key: str) -> Any:
        return self.values[key]

    def __contains__(self, key: object) -> bool:
        return key in self.values

    def __iter__(self) -> Iterator[str]:
        return iter(self.values)

    def __len__(self) -> int:
        return len(self.values)

    def __repr__(self) -> str:
        return f"Values({len(self)} keys: {', '.join(self.values)})"


def _result_module() -> str:
    """``module.function`` that builds the :class:`Result`, for error messages: the outermost
    frame of a paper package on the stack (the result's ``compute()``, not a shared helper
    it calls), else the direct caller."""
    f, outer, caller = sys._getframe(1), None, None
    while f is not None:
        mod = f.f_globals.get("__name__", "")
        here = f"{mod}.{f.f_code.co_name}"
        if mod.startswith("replicate.") and not mod.startswith(("replicate.core.", "replicate.io.", "replicate.runtime.",
                                                                 "replicate.cli")):
            outer = here
        elif caller is None and mod != __name__:
            caller = here
        f = f.f_back
    return outer or caller or "a compute()"


@dataclass(frozen=True)
class Result:
    """What ``compute()`` returns.

    Parameters
    ----------
    values : Values or mapping
        Scalar results (numbers, lists, booleans, None, small nested dicts), SI units unless
        the key says otherwise (``_deg``, ``_db``, ``_hz``). No timings, dates or paths. A
        :class:`Values` builder carries the units itself (then ``units`` stays empty); after
        construction ``values`` is a plain dict.
    units : mapping
        ``{key: unit}`` for ``values`` when ``values`` is a plain mapping; every key of
        ``values`` needs one (:class:`MissingUnitError` otherwise, naming the ``compute()``
        and the keys).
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

    def __post_init__(self):
        if isinstance(self.values, Values):
            if self.units:
                raise TypeError("Result: pass the units in the Values builder or in units, not both")
            object.__setattr__(self, "units", dict(self.values.units))
            object.__setattr__(self, "values", dict(self.values.values))
        missing = [k for k in self.values if k not in self.units]
        if missing:
            raise MissingUnitError(f"{_result_module()}: Result values without a unit: {', '.join(missing)} "
                                   "(add each with Values.add(key, value, unit); '' for a pure number)")


def system_dict(A, B, C, D) -> dict:
    """A state-space system as plain nested lists ``{"A", "B", "C", "D"}``
    (:func:`replicate.io.systems.system`, the one format of ``systems.json``)."""
    return system(A, B, C, D)
