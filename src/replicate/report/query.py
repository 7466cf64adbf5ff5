"""Questions asked of the report model (:mod:`.model`) from the command line: the part of the
document a filter selects (``report --json --paper P --kind K --status S [--claims]``) and
everything about one row (``report --why PAPER/ROW``)."""
from __future__ import annotations

from replicate.check import STATUSES
from replicate.errors import InputError

__all__ = ["select", "find_row", "row_detail", "row_reason", "UnknownRow"]


class UnknownRow(InputError):
    """``report --why`` names no row of the report, or a bare id more than one paper uses."""


def _in(value, wanted) -> bool:
    return not wanted or value in wanted


def select(doc: dict, *, papers=None, kinds=None, statuses=None, claims: bool = False) -> dict:
    """The part of the report document ``doc`` that the filters select, in the document's own
    shape (docs/formats.md, "What the commands print as JSON").

    Without any filter it is ``doc`` itself. Otherwise ``rows`` keeps the rows of ``papers``,
    ``kinds`` and ``statuses``, and ``counts`` counts them; ``claims``, ``findings``, ``papers``
    and ``headline`` keep those of ``papers`` (``headline["all"]`` only when no paper is chosen);
    with ``claims`` the document holds the claims of ``papers`` whose verdict is one of
    ``statuses`` and no rows. ``selection`` records the filters, ``shown``/``total`` the number
    of rows (or claims) shown and in the report.
    """
    if not (papers or kinds or statuses or claims):
        return doc
    out = {k: v for k, v in doc.items() if k not in ("rows", "claims", "findings", "papers", "headline", "counts")}
    out["selection"] = {"paper": list(papers or []), "kind": list(kinds or []), "status": list(statuses or []),
                        "claims": bool(claims)}
    out["papers"] = {p: d for p, d in doc["papers"].items() if _in(p, papers)}
    out["headline"] = {p: h for p, h in doc["headline"].items() if (p == "all" and not papers)
                       or (p != "all" and _in(p, papers))}
    out["findings"] = [f for f in doc["findings"] if _in(f["paper"], papers)]
    if claims:
        sel = [c for c in doc["claims"] if _in(c["paper"], papers) and _in(c["verdict"], statuses)]
        out["claims"] = sel
        out["shown"], out["total"] = len(sel), len(doc["claims"])
        return out
    out["claims"] = [c for c in doc["claims"] if _in(c["paper"], papers)]
    rows = [r for r in doc["rows"] if _in(r["paper"], papers) and _in(r["kind"], kinds) and _in(r["status"], statuses)]
    out["rows"] = rows
    out["counts"] = {s: sum(r["status"] == s for r in rows) for s in STATUSES}
    out["shown"], out["total"] = len(rows), len(doc["rows"])
    return out


def find_row(doc: dict, ref: str) -> dict:
    """The row ``ref`` names: ``paper/row_id``, or a bare ``row_id`` that one paper alone uses;
    otherwise :class:`UnknownRow` (one line: exit 2)."""
    ref = ref.strip()
    if "/" in ref:
        paper, rid = ref.split("/", 1)
        hits = [r for r in doc["rows"] if r["paper"] == paper and r["id"] == rid]
        if not hits and paper not in doc["papers"]:
            raise UnknownRow(f"report --why {ref}: no paper {paper!r} in the report "
                             f"(papers: {', '.join(doc['papers'])})")
    else:
        hits = [r for r in doc["rows"] if r["id"] == ref]
    if len(hits) > 1:
        raise UnknownRow(f"report --why {ref}: the id is a row of several papers; name one of "
                         + ", ".join(f"{r['paper']}/{r['id']}" for r in hits))
    if not hits:
        import difflib

        ids = [f"{r['paper']}/{r['id']}" for r in doc["rows"]]
        near = difflib.get_close_matches(ref, ids + [r["id"] for r in doc["rows"]], n=1)
        hint = f" (did you mean {near[0]!r}?)" if near else ""
        raise UnknownRow(f"report --why {ref}: no row with that id in the report{hint}; the ids are in the "
                         "'id' column of 'report' and in 'report --json'")
    return hits[0]


def row_reason(r: dict) -> str:
    """Why a row is not reproduced, in one line: its written deviation (or note) for a row that
    is not reproduced, else what the run could not decide (``why``); "" for a reproduced row."""
    if r["status"] == "reproduced":
        return ""
    text = str(r.get("deviation") or "").strip() or str(r.get("why") or "").strip()
    return " ".join(text.split())


def row_detail(doc: dict, r: dict) -> dict:
    """Everything about row ``r`` of ``doc``: ``{"row", "finding", "shows", "claims"}``, with the
    finding the row names (``findings.yaml``, as the model links them; ``None`` when it names
    none), the findings whose cause the row itself shows (its ``evidence``) and the claims that
    cite the row as evidence."""
    same = [f for f in doc["findings"] if f["paper"] == r["paper"]]
    finding = next((f for f in same if f["id"] == r.get("finding")), None)
    shows = [f for f in same if r["id"] in f["evidence"]]
    claims = [c for c in doc["claims"] if c["paper"] == r["paper"] and r["id"] in c.get("evidence", [])]
    return {"row": r, "finding": finding, "shows": shows, "claims": claims}
