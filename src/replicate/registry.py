"""The papers and their results, as each paper package declares them, and the one list of
(paper, result) that the Snakemake DAG expands.

Each paper package declares one :class:`Paper` object, ``PAPER`` in its ``__init__.py``:
its citation, its results (each an :class:`Entry`, with its figures, the options it takes
and the summary keys it writes), its data files, its parameter validators, its report
sections and its robustness adapters. Pseudo-papers (``robustness``, ``synthesis``: no
publication) declare themselves the same way, with ``pseudo=True``. The registry finds the
papers by scanning ``replicate``'s subpackages for a top-level ``PAPER`` (:func:`papers`):
no list to edit, no entry points, no reinstall. Adding a paper is adding a package (``python
-m replicate new``), and no existing source file changes, so no existing result reruns.

This module imports nothing heavy: the Snakefile reads it at DAG-build time, and every
compute job loads it (its own paper's package only: :func:`paper` imports one package,
never scans).
"""
from __future__ import annotations

import fnmatch
import functools
import importlib
import re
from dataclasses import dataclass, field
from pathlib import Path

from replicate.errors import InputError

__all__ = ["Entry", "Figure", "Paper", "papers", "pseudo_papers", "paper", "entries", "entry", "figures",
           "UnknownResult", "DeclarationError", "citation", "report_sections", "OPTION_WORKERS", "key_declared",
           "declares_paper", "scan", "names", "PAPER_NAME", "DATA_FILES", "COUNTERFACTUAL_OPTIONS",
           "COUNTERFACTUAL_SUMMARY"]

#: a paper id (a subpackage of ``replicate``): lowercase letters, then letters or digits
PAPER_NAME = re.compile(r"[a-z][a-z0-9]*")
#: the verdict and parameter files of a paper under ``data/<paper>/`` (the default of :attr:`Paper.data_files`)
DATA_FILES = ("parameters.yaml", "published.yaml", "claims.yaml", "errata.yaml", "findings.yaml")
#: the option every result with a worker pool takes (:func:`replicate.runtime.parallel.default_workers`)
OPTION_WORKERS = {"workers": {"type": "integer", "minimum": 1, "maximum": 64,
                              "description": "forked worker processes (default min(2, cores); results do not "
                                             "depend on it)"}}

#: the options of a paper's ``counterfactual`` result (issue 31; :mod:`replicate.runtime.counterfactual`)
COUNTERFACTUAL_OPTIONS = {
    "expensive": {"type": "boolean", "description": "also search the rows declared 'expensive: true' (a design or a "
                                                    "simulation per evaluation: seconds to minutes each)"},
    "pairs": {"type": "boolean", "description": "search pairs of inputs for a row that no single input brings within "
                                                "its tolerance (default true)"},
}
#: the summary keys of a paper's ``counterfactual`` result
COUNTERFACTUAL_SUMMARY = ("what_would_agree", "findings", "evaluations", "searched_rows", "scope")


class UnknownResult(InputError, KeyError):
    def __str__(self):  # KeyError quotes its message; a one-line error reads better
        return str(self.args[0])


class DeclarationError(InputError):
    """A paper package whose ``PAPER`` declaration is wrong (one line naming the file and the problem)."""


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
    options : dict
        The options ``compute`` reads (``options: {"<paper>/<result>": {...}}`` of the config),
        as JSON Schema properties: ``{name: schema}``. Any other option is refused, naming the
        result (:func:`replicate.config.validate_options`).
    counterfactual : str
        ``"module:function"``: a factory ``(data_dir, needs) -> evaluate(overrides)`` whose
        ``evaluate(overrides: dict[str, float]) -> dict[key, value]`` computes this result's summary
        keys cheaply with printed inputs replaced (dotted paths of ``parameters.yaml``; a key of
        another result of the paper as ``"<result>/<key>"``), for the counterfactual engine
        (issue 31, :mod:`replicate.runtime.counterfactual`). Empty: the result has none.
    summary : tuple of str
        The keys of ``summary.json``'s ``values`` the result writes. A name with ``*`` is a
        pattern (``fnmatch``) for a family of keys generated from data (one per controller of
        ``montecarlo.yaml``, ...). The compute job refuses a summary that writes a key not
        declared or leaves out a declared name without ``*``; ``validate`` refuses a
        ``published.yaml`` row whose ``key`` the result does not declare.
    """

    paper: str
    result: str
    logs: tuple[str, ...] = ()
    data: tuple[str, ...] = ("parameters.yaml",)
    systems: bool = False
    figures: tuple[Figure, ...] = field(default_factory=tuple)
    needs: tuple[str, ...] = ()
    inputs: tuple[str, ...] = ()
    options: dict = field(default_factory=dict, hash=False, compare=False)
    summary: tuple[str, ...] = ()
    counterfactual: str = ""

    def __post_init__(self):
        if self.counterfactual and not re.fullmatch(r"[A-Za-z_][\w.]*:[A-Za-z_]\w*", self.counterfactual):
            raise DeclarationError(f"{self.key}: counterfactual must be 'module:function', got {self.counterfactual!r}")
        if isinstance(self.summary, str):  # declared as one whitespace-separated string of keys
            object.__setattr__(self, "summary", tuple(self.summary.split()))

    @property
    def key(self) -> str:
        """``"<paper>/<result>"``, as the config and published.yaml name it."""
        return f"{self.paper}/{self.result}"

    def options_schema(self) -> dict:
        """The JSON Schema of this result's options: the declared properties, nothing else."""
        return {"type": "object", "additionalProperties": False, "properties": dict(self.options)}

    def undeclared_keys(self, keys) -> tuple[list[str], list[str]]:
        """``(written but not declared, declared (without ``*``) but not written)`` for the
        summary keys ``keys`` a compute returned."""
        keys = set(keys)
        extra = sorted(k for k in keys if not key_declared(self, k))
        missing = sorted(d for d in self.summary if "*" not in d and d not in keys)
        return extra, missing

    @property
    def module(self) -> str:
        """``replicate.<paper>.results.<result>``: every result module is named like its result
        (the dynamics live in ``<paper>/model.py``, so the ``model`` result is ``results/model.py``)."""
        return f"replicate.{self.paper}.results.{self.result}"


def key_declared(e: Entry, key: str) -> bool:
    """Whether summary key ``key`` is one :attr:`Entry.summary` declares (by name or pattern)."""
    return any(key == d or ("*" in d and fnmatch.fnmatchcase(key, d)) for d in e.summary)


@dataclass(frozen=True)
class Paper:
    """What a paper package declares: ``PAPER = Paper(...)`` in ``replicate/<name>/__init__.py``.

    Parameters
    ----------
    name : str
        The package name, ``<firstauthor><year>`` (``data/<name>/``, ``results/<name>/``).
    citation : str
        The full reference, as the report cites it (declared, never parsed from a docstring).
    results : tuple of Entry
        Its results in DAG and report order, each with its figures, options and summary keys.
    pseudo : bool
        A registry entry that is not a publication (no printed numbers or claims of its own):
        ``robustness``, ``synthesis``. Listed after the papers.
    data_files : tuple of str
        Files under ``data/<name>/`` the check and report read (those that exist are inputs of
        the report rule); parameter files each result reads are :attr:`Entry.data`.
    parameter_modules : tuple of str
        Modules of the package (relative names) whose ``validate(data_dir)`` checks its
        parameter files at DAG-build time, with its units and ranges.
    report_sections : tuple of str
        ``"module:function"`` of report sections of its own
        (``function(root) -> {"title", "line", "header", "body", "failed", "num_cols"}``);
        the report calls them and imports no paper.
    robustness : tuple of str
        The robustness Monte Carlo's adapters for this paper's plants: modules
        ``replicate.robustness.adapters.<name>`` (``controllers.<c>.adapter`` of
        ``data/robustness/montecarlo.yaml`` names one).
    """

    name: str
    citation: str
    results: tuple[Entry, ...]
    pseudo: bool = False
    data_files: tuple[str, ...] = DATA_FILES
    parameter_modules: tuple[str, ...] = ("params",)
    report_sections: tuple[str, ...] = ()
    robustness: tuple[str, ...] = ()

    def __post_init__(self):
        where = f"replicate.{self.name}.PAPER"
        if not (isinstance(self.name, str) and PAPER_NAME.fullmatch(self.name)):
            raise DeclarationError(f"{where}: name {self.name!r} is not a paper id ([a-z][a-z0-9]*)")
        if not isinstance(self.citation, str) or not self.citation.strip():
            raise DeclarationError(f"{where}: citation must be a non-empty string")
        object.__setattr__(self, "results", tuple(self.results))
        seen = set()
        for e in self.results:
            if not isinstance(e, Entry):
                raise DeclarationError(f"{where}: results must be Entry objects, got {type(e).__name__}")
            if e.paper != self.name:
                raise DeclarationError(f"{where}: result {e.key} belongs to another paper")
            if e.result in seen:
                raise DeclarationError(f"{where}: result {e.result!r} declared twice")
            seen.add(e.result)

    @property
    def figures(self) -> tuple[Figure, ...]:
        """Every figure of its results (deduplicated by name, in declaration order)."""
        seen, out = set(), []
        for e in self.results:
            for f in e.figures:
                if f.name not in seen:
                    seen.add(f.name)
                    out.append(f)
        return tuple(out)


#: ``PAPER = ...`` or ``PAPER: Paper = ...`` at the top level of a package's ``__init__.py``
_DECLARES = re.compile(r"^PAPER[ \t]*(:[^=\n]*)?=", re.M)


def declares_paper(init_file) -> bool:
    """Whether ``init_file`` (a package's ``__init__.py``) assigns ``PAPER`` at its top level:
    a text scan, so that discovery imports only the packages that declare a paper."""
    try:
        return bool(_DECLARES.search(Path(init_file).read_text()))
    except OSError:
        return False


def scan(package_dir) -> tuple[str, ...]:
    """The subpackages of ``package_dir`` (a ``replicate`` source tree) whose ``__init__.py``
    declares ``PAPER``, by name (not imported, not ordered)."""
    out = []
    for child in sorted(Path(package_dir).iterdir()):
        if PAPER_NAME.fullmatch(child.name) and declares_paper(child / "__init__.py"):
            out.append(child.name)
    return tuple(out)


@functools.cache
def names() -> tuple[str, ...]:
    """The packages of this ``replicate`` that declare a paper, by name, found by a text scan
    and imported by none (what the command line offers as ``--paper`` choices: a compute job
    parses its arguments and loads no other paper)."""
    import replicate

    return scan(Path(replicate.__file__).resolve().parent)


@functools.cache
def _discovered() -> tuple[Paper, ...]:
    return tuple(sorted((_load(name) for name in names()), key=lambda p: (p.pseudo, p.name)))


def _load(name: str) -> Paper:
    """``replicate.<name>.PAPER``, checked (one import, no scan)."""
    try:
        pkg = importlib.import_module(f"replicate.{name}")
    except ModuleNotFoundError as exc:
        if exc.name in (f"replicate.{name}", "replicate"):
            raise UnknownResult(f"unknown paper {name!r} (known: {', '.join(papers())})") from None
        raise
    decl = getattr(pkg, "PAPER", None)
    if decl is None:
        raise UnknownResult(f"unknown paper {name!r}: replicate.{name} declares no PAPER "
                            f"(known: {', '.join(papers())})")
    if not isinstance(decl, Paper):
        raise DeclarationError(f"{pkg.__file__}: PAPER must be a replicate.registry.Paper, got {type(decl).__name__}")
    if decl.name != name:
        raise DeclarationError(f"{pkg.__file__}: PAPER.name is {decl.name!r}, the package is {name!r}")
    return decl


def papers(pseudo: bool | None = None) -> tuple[str, ...]:
    """Every discovered paper, papers first then pseudo-papers, each group by name;
    ``pseudo=False`` / ``True``: only the papers / only the pseudo-papers."""
    return tuple(p.name for p in _discovered() if pseudo is None or p.pseudo == pseudo)


def pseudo_papers() -> tuple[str, ...]:
    """The discovered pseudo-papers (registry entries that are not publications)."""
    return papers(pseudo=True)


@functools.cache
def paper(name: str) -> Paper:
    """The declaration of paper ``name``: imports ``replicate.<name>`` alone (a compute job
    loads its own paper and no other); an unknown name is an :class:`UnknownResult`."""
    if not (isinstance(name, str) and PAPER_NAME.fullmatch(name)):
        raise UnknownResult(f"unknown paper {name!r} (known: {', '.join(papers())})")
    return _load(name)


def entries(names=None) -> list[Entry]:
    """Every declared result of the given papers (default: every discovered paper), in order."""
    out = []
    for name in (papers() if names is None else names):
        out.extend(paper(name).results)
    return out


def entry(paper_name: str, result: str) -> Entry:
    for e in paper(paper_name).results:
        if e.result == result:
            return e
    known = ", ".join(e.result for e in paper(paper_name).results)
    raise UnknownResult(f"unknown result {paper_name}/{result} (known: {known})")


def figures(names=None) -> list[tuple[str, Figure]]:
    """``(paper, Figure)`` for every figure of the given papers (deduplicated by name)."""
    return [(name, f) for name in (papers() if names is None else names) for f in paper(name).figures]


def citation(name: str) -> str:
    """The paper's declared citation."""
    return paper(name).citation


def report_sections(name: str) -> list:
    """The report sections the paper declares (:attr:`Paper.report_sections`, each
    ``"module:function"``), as callables ``function(root) -> {"title", "line", "header",
    "body", "failed", "num_cols"}``. The report calls them; it imports no paper itself."""
    out = []
    for spec in paper(name).report_sections:
        mod, _, fn = str(spec).partition(":")
        out.append(getattr(importlib.import_module(mod), fn))
    return out
