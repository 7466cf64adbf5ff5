"""Criteria fixed first, checked against git (issue 27, item 7; docs/formats.md "Criteria fixed first").

A criterion is a written rule that decides a choice, a tolerance, a sample size or a spread.
Each paper lists its criteria in ``data/<paper>/criteria.yaml``::

    criteria:
      - id: weight_family
        where: data/forbes2011/parameters.yaml families.criterion   # the criterion's text: file [key]
        decides: the primary weight family
        committed_before:
          criterion: 975be0d           # the commit that adds the criterion
          governs: [src/replicate/forbes2011/calibration.py]   # code or stored values it decides
        process_deviation: >-          # only when it was not fixed first: what happened, with dates
          ...

A criterion counts as fixed first only if the commit that adds it precedes the first commit
that adds or changes a path it governs: no commit reachable from the criterion's commit
(itself included) touches a governed path. ``validate`` (:func:`check`) holds every record
to ``git``: the commit exists, is in the history of HEAD and changes the ``where`` file; a
criterion not fixed first must say so in ``process_deviation`` (with a date, YYYY-MM-DD),
and one fixed first must not. Outside a git checkout (no ``git``, no ``.git``, or a shallow
clone) only the file's shape, and a ``where`` under ``data/``, is checked. The DAG build runs this through
:func:`replicate.validate.validate_params`, whose stamp skips it while ``data/`` and the
code are unchanged, so a no-op ``snakemake -n`` runs no git.
"""
from __future__ import annotations

import functools
import re
import shutil
import subprocess
from pathlib import Path

from replicate.params import ParameterError, load_items, load_yaml

__all__ = ["CriteriaError", "load", "check", "git_available", "fixed_first"]

KEYS = ("id", "where", "decides", "committed_before", "process_deviation")
_HEX = re.compile(r"^[0-9a-f]{7,40}$")
_DATE = re.compile(r"\b\d{4}-\d{2}-\d{2}\b")


class CriteriaError(ParameterError):
    """A malformed criteria record, or one git contradicts (one line: file, criterion, problem)."""


def load(path) -> list[dict]:
    """The records of ``criteria.yaml`` (``[]`` when there is none), shape-checked."""
    path = Path(path)
    items = load_items(path, "criteria", CriteriaError)
    seen = set()
    for i, c in enumerate(items):
        where = f"{path}: criterion '{c.get('id', i)}'"
        for k in ("id", "where", "decides", "committed_before"):
            if k not in c:
                raise CriteriaError(f"{where}: missing '{k}'")
        if set(c) - set(KEYS):
            raise CriteriaError(f"{where}: unknown key(s) {', '.join(sorted(set(c) - set(KEYS)))}")
        if c["id"] in seen:
            raise CriteriaError(f"{where}: duplicate id")
        seen.add(c["id"])
        cb = c["committed_before"]
        if not isinstance(cb, dict) or set(cb) != {"criterion", "governs"}:
            raise CriteriaError(f"{where}: committed_before must be {{criterion: <commit>, governs: [paths]}}")
        if not isinstance(cb["criterion"], str) or not _HEX.match(cb["criterion"]):
            raise CriteriaError(f"{where}: committed_before.criterion {cb['criterion']!r} is not a commit "
                                f"(7-40 lowercase hex digits, quoted)")
        gov = cb["governs"]
        if not isinstance(gov, list) or not gov or not all(isinstance(g, str) and g.strip() for g in gov):
            raise CriteriaError(f"{where}: committed_before.governs must be a non-empty list of paths")
        if "process_deviation" in c:
            pd = c["process_deviation"]
            if not isinstance(pd, str) or not _DATE.search(pd):
                raise CriteriaError(f"{where}: process_deviation must say what happened, with dates (YYYY-MM-DD)")
        if not isinstance(c["where"], str) or not c["where"].strip():
            raise CriteriaError(f"{where}: 'where' must be '<file> [<key>]'")
    return items


def _where_exists(root: Path, ref: str) -> str | None:
    """Why ``'<file> [<key>]'`` names no criterion text under ``root`` (None when it does)."""
    file, _, key = ref.strip().partition(" ")
    f = root / file
    if not f.is_file():
        return f"where: {file} does not exist"
    if not key:
        return None
    if f.suffix == ".yaml":
        node = load_yaml(f)
        for part in key.split("."):
            if not isinstance(node, dict) or part not in node:
                return f"where: {file} has no key '{key}'"
            node = node[part]
        return None
    return None if key in f.read_text() else f"where: {file} does not mention '{key}'"


def _git(root: Path, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run(["git", "-C", str(root), *args], capture_output=True, text=True, check=False)


@functools.lru_cache(maxsize=None)
def git_available(root) -> bool:
    """A git checkout with its full history: ``git`` on PATH, ``<root>/.git`` present (a
    directory, or a worktree's file), not a shallow clone."""
    root = Path(root)
    if shutil.which("git") is None or not (root / ".git").exists():
        return False
    r = _git(root, "rev-parse", "--is-shallow-repository")
    return r.returncode == 0 and r.stdout.strip() == "false"


def fixed_first(root, commit: str, governs) -> tuple[bool, list[str]]:
    """``(fixed first?, the commits at or before ``commit`` that touch ``governs``, oldest first,
    each as 'hash date')``."""
    r = _git(Path(root), "log", "--reverse", "--format=%h %cs", commit, "--", *governs)
    earlier = [ln for ln in r.stdout.splitlines() if ln.strip()]
    return not earlier, earlier


def check(data_dir) -> None:
    """Check ``data_dir/criteria.yaml`` (shape always; against git in a checkout). The project
    root is ``data_dir/../..``."""
    data_dir = Path(data_dir)
    path = data_dir / "criteria.yaml"
    records = load(path)
    if not records:
        return
    root = data_dir.resolve().parent.parent
    in_git = git_available(root)
    for c in records:
        where = f"{path}: criterion '{c['id']}'"
        if in_git or c["where"].startswith("data/"):  # a tree copied without src/ still validates its data
            problem = _where_exists(root, c["where"])
            if problem:
                raise CriteriaError(f"{where}: {problem}")
    if not in_git:
        return
    for c in records:
        where = f"{path}: criterion '{c['id']}'"
        cb = c["committed_before"]
        r = _git(root, "rev-parse", "--verify", "--quiet", f"{cb['criterion']}^{{commit}}")
        if r.returncode != 0:
            raise CriteriaError(f"{where}: committed_before.criterion {cb['criterion']} is not a commit of this repository")
        full = r.stdout.strip()
        if _git(root, "merge-base", "--is-ancestor", full, "HEAD").returncode != 0:
            raise CriteriaError(f"{where}: commit {cb['criterion']} is not in the history of HEAD")
        touched = _git(root, "diff-tree", "--root", "--no-commit-id", "--name-only", "-r", full).stdout.split()
        file = c["where"].strip().split(" ")[0]
        if file not in touched:
            raise CriteriaError(f"{where}: commit {cb['criterion']} does not change {file}, where the criterion is")
        ok, earlier = fixed_first(root, full, cb["governs"])
        if not ok and "process_deviation" not in c:
            raise CriteriaError(f"{where}: not fixed first: {earlier[0]} changes {', '.join(cb['governs'])} at or "
                                f"before the criterion's commit {cb['criterion']}; say so in process_deviation, with dates")
        if ok and "process_deviation" in c:
            raise CriteriaError(f"{where}: git shows the criterion ({cb['criterion']}) precedes every commit that "
                                f"changes {', '.join(cb['governs'])}, but process_deviation says it was not fixed first")
