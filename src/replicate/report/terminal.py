"""The terminal view of the report model: the failure line and the headline first, then the
rows (or the claims), filtered by paper, kind and status."""
from __future__ import annotations

from replicate.check import STATUSES
from replicate.report.kit import cmp_word, columns, cut, fmt_diff, fmt_value
from replicate.report.model import failure_line, headline_lines

__all__ = ["format_status_table", "QUANTITY_WIDTH", "PUBLISHED_WIDTH", "REPRODUCED_WIDTH", "CLAIM_WIDTH"]

#: column widths of the terminal table (the printed digits of a list can run to 70 characters)
QUANTITY_WIDTH, PUBLISHED_WIDTH, REPRODUCED_WIDTH, CLAIM_WIDTH = 48, 24, 24, 72


def format_status_table(doc: dict, *, papers=None, kinds=None, statuses=None, claims: bool = False) -> str:
    """The terminal view: the failure line (:func:`failure_line`, when a row failed) and the
    headline lines first, then the rows (or, with ``claims``, the claims), filtered by paper,
    kind and status (row status, or claim verdict); the failure line names every failed row
    whatever the filters."""
    failure = failure_line(doc)
    lines = ([failure] if failure else []) + headline_lines(doc) + [""]
    if claims:
        sel = [c for c in doc["claims"] if (not papers or c["paper"] in papers)
               and (not statuses or c["verdict"] in statuses)]
        body = [[c["paper"], c["id"], cut(c["claim"], CLAIM_WIDTH), cut(c["source"], 20), c["verdict"].upper()
                 if c["verdict"] == "not reproduced" else c["verdict"]] for c in sel]
        lines += columns(["paper", "claim id", "claim", "source", "verdict"], body)
        lines.append(f"{len(sel)} of {len(doc['claims'])} claims shown")
        return "\n".join(lines)
    sel = [r for r in doc["rows"] if (not papers or r["paper"] in papers) and (not kinds or r["kind"] in kinds)
           and (not statuses or r["status"] in statuses)]
    header = ["paper", "result", "quantity", "kind", "published", "reproduced", "unit", "|diff|", "status"]
    body = []
    for r in sel:
        body.append([r["paper"], r["result"], cut(r["quantity"], QUANTITY_WIDTH), r["kind"],
                     cut(cmp_word(r) + str(r["printed"]), PUBLISHED_WIDTH),
                     cut(fmt_value(r["reproduced"], missing=r["status"] == "missing"), REPRODUCED_WIDTH), r["unit"],
                     fmt_diff(r["abs_diff"]), r["status"].upper() if r["status"] in ("failed", "missing")
                     else r["status"]])
    lines += columns(header, body)
    c = {s: sum(r["status"] == s for r in sel) for s in STATUSES}
    lines.append(f"{len(sel)} of {len(doc['rows'])} published numbers shown: "
                 + ", ".join(f"{c[s]} {s}" for s in STATUSES))
    for paper, p in doc["papers"].items():
        if not papers or paper in papers:
            lines += [f"note [{paper}]: {n}" for n in p["notes"]]
    return "\n".join(lines)
