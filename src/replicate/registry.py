"""The one list of (paper, result) that the Snakemake DAG expands.

Adding an :class:`Entry` to a paper's ``RESULTS`` (in ``replicate/<paper>/__init__.py``)
adds its compute, check and figure rules to the DAG. This module imports nothing heavy:
the Snakefile reads it at DAG-build time.
"""
from __future__ import annotations

import importlib
from dataclasses import dataclass, field

from replicate.errors import InputError

__all__ = ["Entry", "Figure", "PAPERS", "PSEUDO_PAPERS", "entries", "entry", "figures", "UnknownResult", "citation",
           "report_sections"]

PAPERS = ("damaren2000", "forbes2011", "forbes2012", "robustness", "synthesis")
#: registry entries that are not papers (no printed numbers or claims of their own)
PSEUDO_PAPERS = ("robustness", "synthesis")


class UnknownResult(InputError, KeyError):
    def __str__(self):  # KeyError quotes its message; a one-line error reads better
        return str(self.args[0])


@dataclass(frozen=True)
class Figure:
    """One figure: ``figures/<paper>/<name>.{png,pdf}`` drawn by
    ``replicate.<paper>.figures.<name>.plot(inputs, out_png, out_pdf)`` from the saved
    outputs of the results it names (never by recomputing).

    Names follow one scheme in every paper: a figure that redraws printed figures or a printed
    table is named after them (``fig4``, ``fig5_6``, ``fig2_5_7``, ``table2_order``), a figure
    of this replication's own is named for what it shows (``modes``, ``robustness_map``)."""

    name: str
    results: tuple[str, ...]
    caption: str = ""

    @property
    def module(self) -> str:
        """The module under ``replicate.<paper>.figures`` that draws it (named like the figure)."""
        return self.name


@dataclass(frozen=True)
class Entry:
    """One result of one paper.

    Parameters
    ----------
    paper, result : str
        ``results/<paper>/<result>/``; ``replicate.<paper>.results.<result>.compute(options, data_dir[, needs])``.
        Its code inputs are not listed: the DAG derives them from the import graph
        (:func:`replicate.dag.result_code`).
    logs : tuple of str
        MCAP file stems the result writes (each a :class:`~replicate.runtime.result.Series`).
    data : tuple of str
        Files under ``data/<paper>/`` the computation reads (rule inputs).
    systems : bool
        Whether it writes ``systems.json``.
    figures : tuple of Figure
    needs : tuple of str
        Results of the same paper whose ``summary.json`` values this one reads (passed to
        ``compute(options, data_dir, needs)`` as ``{result: values}``; DAG edges).
    inputs : tuple of str
        Files of other papers this result reads, relative to the project root
        (``results/<paper>/<result>/summary.json``, ``data/<paper>/parameters.yaml``): rule
        inputs, so the DAG orders it after the results it reads (edges across papers).
    """

    paper: str
    result: str
    logs: tuple[str, ...] = ()
    data: tuple[str, ...] = ("parameters.yaml",)
    systems: bool = False
    figures: tuple[Figure, ...] = field(default_factory=tuple)
    needs: tuple[str, ...] = ()
    inputs: tuple[str, ...] = ()

    @property
    def module(self) -> str:
        """``replicate.<paper>.results.<result>``: every result module is named like its result
        (the dynamics live in ``<paper>/model.py``, so the ``model`` result is ``results/model.py``)."""
        return f"replicate.{self.paper}.results.{self.result}"


def entries(papers=PAPERS) -> list[Entry]:
    """Every registered result of the given papers, in registry order."""
    out = []
    for paper in papers:
        if paper not in PAPERS:
            raise UnknownResult(f"unknown paper {paper!r} (known: {', '.join(PAPERS)})")
        out.extend(importlib.import_module(f"replicate.{paper}").RESULTS)
    return out


def entry(paper: str, result: str) -> Entry:
    for e in entries((paper,)):
        if e.result == result:
            return e
    known = ", ".join(e.result for e in entries((paper,)))
    raise UnknownResult(f"unknown result {paper}/{result} (known: {known})")


def figures(papers=PAPERS) -> list[tuple[str, Figure]]:
    """``(paper, Figure)`` for every figure of the given papers (deduplicated by name)."""
    seen, out = set(), []
    for e in entries(papers):
        for f in e.figures:
            if (e.paper, f.name) not in seen:
                seen.add((e.paper, f.name))
                out.append((e.paper, f))
    return out


def _package(paper: str):
    if paper not in PAPERS:
        raise UnknownResult(f"unknown paper {paper!r} (known: {', '.join(PAPERS)})")
    return importlib.import_module(f"replicate.{paper}")


def citation(paper: str) -> str:
    """The paper package's declared ``CITATION`` (every registry paper has one; tested)."""
    return _package(paper).CITATION


def report_sections(paper: str) -> list:
    """The report sections the paper declares (``REPORT_SECTIONS`` in its package: a tuple of
    ``"module:function"``), as callables ``function(root) -> {"title", "line", "header",
    "body", "failed", "num_cols"}``. The report calls them; it imports no paper itself."""
    out = []
    for spec in getattr(_package(paper), "REPORT_SECTIONS", ()):
        mod, _, fn = str(spec).partition(":")
        out.append(getattr(importlib.import_module(mod), fn))
    return out
