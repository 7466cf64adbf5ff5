"""The project root: the folder that holds ``src/``, ``data/``, ``results/`` and ``figures/``
(``$REPLICATE_ROOT``, else two levels above the package). One definition, imported by the
command-line layer (:mod:`replicate.cli`, :mod:`replicate.scaffold`, the robustness entry
point) from below, so none of them imports another for it.

And where a run's outputs go. The workspace (the root's ``results/`` and ``figures/``) is the
default run; a named run (``snakemake --config run=NAME``) mirrors it under ``runs/NAME/``:
``runs/NAME/results/<paper>/<result>/...``, ``runs/NAME/figures/<paper>/...`` and
``runs/NAME/results/report.{json,md,html}``. ``runs/scratch/`` is where ``python -m replicate
compute``, ``figure`` and ``check`` write by hand (never the DAG's files).
"""
from __future__ import annotations

import os
import re
from pathlib import Path

__all__ = ["ROOT", "RUN_NAME", "SCRATCH", "WORKSPACE", "run_name_problem", "run_root", "run_prefix"]

ROOT = Path(os.environ.get("REPLICATE_ROOT", Path(__file__).resolve().parents[2]))

#: a run's name (``runs/<name>/``): letters, digits, ``_`` and ``-``, starting with a letter or
#: a digit (workflow/schemas/config.schema.yaml holds the same pattern)
RUN_NAME = r"[A-Za-z0-9][A-Za-z0-9_-]*"
#: the run that ``compute``, ``figure`` and ``check`` write into by hand; the DAG refuses it
SCRATCH = "scratch"
#: what ``--into`` calls the workspace (the default run: the root's ``results/`` and ``figures/``)
WORKSPACE = "results"


def run_name_problem(name, dag: bool = True) -> str | None:
    """What is wrong with ``name`` as a run name, or None. ``dag``: a name for ``snakemake
    --config run=NAME`` (where ``scratch`` and ``results`` are reserved), else a name for
    ``--into`` (where ``scratch`` is the default and ``results`` means the workspace)."""
    if not isinstance(name, str):
        hint = " (Snakemake's --config reads digits as a number: use a name with a letter)" \
            if isinstance(name, (int, float)) and not isinstance(name, bool) else ""
        return f"a run name must be text, got {name!r} ({type(name).__name__}){hint}"
    if not re.fullmatch(RUN_NAME, name):
        return (f"bad run name {name!r}: letters, digits, '_' and '-' only, starting with a letter or a digit "
                f"(it names the directory runs/<name>/)")
    if dag and name == SCRATCH:
        return (f"run name {SCRATCH!r} is reserved: runs/{SCRATCH}/ is where python -m replicate compute, "
                f"figure and check write by hand; choose another name")
    if dag and name == WORKSPACE:
        return (f"run name {WORKSPACE!r} is reserved: it names the workspace (leave run unset for it); "
                f"choose another name")
    return None


def run_root(name, root=None) -> Path:
    """The directory that holds a run's ``results/`` and ``figures/``: the project root for
    ``None`` or ``"results"`` (the workspace), else ``<root>/runs/<name>`` (``--into NAME``;
    ``scratch`` included). A bad name is an :class:`~replicate.errors.InputError`."""
    root = Path(ROOT if root is None else root)
    if name is None or name == WORKSPACE:
        return root
    problem = run_name_problem(name, dag=False)
    if problem:
        from replicate.errors import InputError

        raise InputError(f"--into: {problem}")
    return root / "runs" / name


def run_prefix(name) -> str:
    """The DAG's output prefix of run ``name`` (``config["run"]``): ``""`` for the workspace
    (no run), else ``"runs/<name>/"``. Every output path of the rules is this prefix followed by
    ``results/...`` or ``figures/...`` (:mod:`replicate.dag`). The name must already be valid
    (:func:`run_name_problem`: the config's validation checks it first)."""
    return "" if name is None else f"runs/{name}/"
