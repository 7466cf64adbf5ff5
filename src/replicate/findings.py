"""Findings: each root cause of the paper's deviations, stated once (``data/<paper>/findings.yaml``).

A finding is one root cause, in one sentence, with its kind and the rows that show the
cause itself (docs/formats.md, "Findings")::

    paper: forbes2012
    findings:
      - id: g1star_not_pr                       # unique within the paper
        finding: "g1* is not positive real at mu = 0.6 with the printed inertias."
        kind: model limitation                  # one of FINDING_KINDS
        evidence: [g1star_pr, g1star_residues]  # published row ids that show the cause itself
        note: "..."                             # optional: what would change it

The rows and claims a finding brings down are not listed here: a deviating published row
names its finding (``finding: <id>``) and a not-reproduced or depends claim names its
findings (``because: [<id>, ...]``); the report derives each finding's ``rows`` and
``claims`` from those fields (:func:`derive`), and tests hold the two in step.
"""
from __future__ import annotations

import re
from pathlib import Path

from replicate.errors import InputError
from replicate.vocabulary import FINDING_KINDS

__all__ = ["FindingsError", "FINDING_KINDS", "KEYS", "load_findings", "derive"]

REQUIRED = ("id", "finding", "kind", "evidence")
#: a sentence ends and another begins (after the abbreviations of :data:`_ABBREV` are removed)
_SENTENCE_BREAK = re.compile(r"[.!?;]\s+[A-Z]")
_ABBREV = re.compile(r"\b(Sec|Secs|Fig|Figs|Eq|Eqs|Ref|Refs|Table|e\.g|i\.e|vs|cf|approx|No)\.", re.I)
KEYS = REQUIRED + ("note",)


class FindingsError(InputError):
    """A malformed findings.yaml (one line naming file, finding and problem)."""


def load_findings(path, row_ids=None) -> list[dict]:
    """Load and validate ``findings.yaml``; ``[]`` when the file does not exist.

    Parameters
    ----------
    path : path-like
        ``data/<paper>/findings.yaml``.
    row_ids : set of str, optional
        The ids of the paper's ``published.yaml`` rows; every evidence id must be one.
    """
    from replicate.params import load_items

    path = Path(path)
    seen: set[str] = set()
    out = []
    for i, f in enumerate(load_items(path, "findings", FindingsError)):
        where = f"{path}: finding '{f.get('id', i)}'"
        for k in REQUIRED:
            if k not in f or (isinstance(f[k], str) and not f[k].strip()):
                raise FindingsError(f"{where}: missing '{k}'")
        unknown = sorted(set(f) - set(KEYS))
        if unknown:
            raise FindingsError(f"{where}: unknown key '{unknown[0]}' (known: {', '.join(KEYS)})")
        if not isinstance(f["id"], str) or f["id"] in seen:
            raise FindingsError(f"{where}: duplicate or non-string id")
        seen.add(f["id"])
        if f["kind"] not in FINDING_KINDS:
            raise FindingsError(f"{where}: kind {f['kind']!r} not one of {', '.join(FINDING_KINDS)}")
        text = " ".join(str(f["finding"]).split())
        if _SENTENCE_BREAK.search(_ABBREV.sub("", text)):
            raise FindingsError(f"{where}: 'finding' must be one sentence (the root cause); details go in 'note'")
        ev = f["evidence"]
        if not isinstance(ev, list) or not ev or not all(isinstance(x, str) for x in ev):
            raise FindingsError(f"{where}: 'evidence' must be a non-empty list of published row ids")
        if row_ids is not None:
            for x in ev:
                if x not in row_ids:
                    raise FindingsError(f"{where}: evidence row '{x}' is not an id of published.yaml")
        out.append(dict(f, finding=text))
    return out


def derive(paper: str, findings, rows, claims) -> list[dict]:
    """The report's findings of one paper: each finding with the ``rows`` (report rows whose
    published entry names it) and ``claims`` (claims whose ``because`` names it) it brings
    down, in the order of the file."""
    out = []
    for f in findings:
        out.append({"paper": paper, "id": f["id"], "finding": f["finding"], "kind": f["kind"],
                    "evidence": list(f["evidence"]), "note": f.get("note", ""),
                    "rows": [r["id"] for r in rows if r.get("finding") == f["id"]],
                    "claims": [c["id"] for c in claims if f["id"] in c.get("because", [])]})
    return out
