"""The terminal view of the report model: the failure line and the headline first, then the
rows (or the claims), filtered by paper, kind and status; and one row in full (``--why``).

On a terminal (``width`` set: :func:`~replicate.report.kit.output_width`) every line fits
``width``: the table's text columns wrap, then the least needed are left out (said below the
table), never the ids, statuses or numbers. Elsewhere (a pipe, a file: ``width`` ``None``)
every column is printed in full, nothing cut."""
from __future__ import annotations

from replicate.check import STATUSES
from replicate.report.kit import cmp_word, fit_columns, fmt_diff, fmt_tol, fmt_value, wrap_line
from replicate.report.model import failure_line, headline_line, headline_lines
from replicate.report.query import row_reason, select

__all__ = ["format_status_table", "format_why", "ROW_COLUMNS", "CLAIM_COLUMNS"]

#: the row table: (header, never left out (an id, status or number), widest on a terminal);
#: the text columns are left out in the order of :data:`ROW_DROP` when the terminal is narrow
ROW_COLUMNS = [("paper", True, None), ("result", False, None), ("id", True, 32), ("quantity", False, 48),
               ("kind", False, None), ("published", True, 24), ("reproduced", True, 24), ("unit", False, None),
               ("|diff|", True, None), ("status", True, None), ("why", False, 60)]
ROW_DROP = ("result", "kind", "why", "unit", "quantity")
CLAIM_COLUMNS = [("paper", True, None), ("claim id", True, None), ("claim", False, 72), ("source", False, 20),
                 ("verdict", True, None), ("why", False, 60)]
CLAIM_DROP = ("source", "why", "claim")
#: narrowest a column gets before a text column is left out
FLOORS = {"id": 14, "published": 14, "reproduced": 14, "quantity": 16, "why": 20, "claim": 20, "claim id": 14}


def _value(x, *, missing: bool = False) -> str:
    """A value as the table prints it: every item of a list (:func:`fmt_value` stops at 8)."""
    if isinstance(x, list) and not missing:
        return "[" + ", ".join(fmt_value(v, digits=4) for v in x) + "]"
    return fmt_value(x, missing=missing)


#: never narrowed while another column can be: what names a row and its outcome
FIRM = {"paper", "id", "claim id", "status", "verdict"}


def _table(spec, drop, body, width) -> list[str]:
    """The table of ``spec`` columns; on a terminal, a paper column that says one paper only
    gives way to a line naming it."""
    lines = []
    if width is not None and body and len({b[0] for b in body}) == 1:  # spec[0] is the paper
        lines.append(f"paper: {body[0][0]}")
        spec, body = spec[1:], [b[1:] for b in body]
    header = [h for h, _, _ in spec]
    table, dropped = fit_columns(header, body, width, keep={h for h, k, _ in spec if k}, firm=FIRM, drop=drop,
                                 cap={h: c for h, _, c in spec if c}, floor=FLOORS)
    lines += table
    if dropped:
        lines += wrap_line(f"(left out at {width} columns: {', '.join(dropped)}; a wider terminal, the output "
                           "piped, or 'report --why PAPER/ID' shows them)", width)
    return lines


def _wrapped(lines, width) -> list[str]:
    return [part for line in lines for part in wrap_line(line, width)]


def format_status_table(doc: dict, *, papers=None, kinds=None, statuses=None, claims: bool = False,
                        width: int | None = None) -> str:
    """The terminal view: the failure line (:func:`failure_line`, when a row failed) and the
    headline lines first, then the rows (or, with ``claims``, the claims), filtered by paper,
    kind and status (row status, or claim verdict). The failure line names every failed row
    whatever the filters; the headline is that of ``papers`` alone when they are given.
    ``width``: the terminal's columns (every line fits them), ``None`` when not a terminal."""
    failure = failure_line(doc)
    head = (headline_lines(doc) if not papers else
            [headline_line(d["name"], d["headline"], d["verdicts"]) for p, d in doc["papers"].items() if p in papers])
    lines = ([failure] if failure else []) + head + [""]
    sel = select(doc, papers=papers, kinds=kinds, statuses=statuses, claims=claims)
    if claims:
        body = [[c["paper"], c["id"], " ".join(c["claim"].split()), " ".join(str(c["source"]).split()),
                 c["verdict"].upper() if c["verdict"] == "not reproduced" else c["verdict"],
                 " ".join(str(c.get("why") or "").split())] for c in sel["claims"]]
        lines += _table(CLAIM_COLUMNS, CLAIM_DROP, body, width)
        lines.append(f"{len(sel['claims'])} of {len(doc['claims'])} claims shown")
        return "\n".join(_wrapped(lines, width))
    body = []
    for r in sel["rows"]:
        missing = r["status"] == "missing"
        body.append([r["paper"], r["result"], r["id"], " ".join(str(r["quantity"]).split()), r["kind"],
                     cmp_word(r) + " ".join(str(r["printed"]).split()), _value(r["reproduced"], missing=missing),
                     r["unit"], fmt_diff(r["abs_diff"]),
                     r["status"].upper() if r["status"] in ("failed", "missing") else r["status"], row_reason(r)])
    lines += _table(ROW_COLUMNS, ROW_DROP, body, width)
    c = {s: sum(r["status"] == s for r in sel["rows"]) for s in STATUSES}
    lines.append(f"{len(sel['rows'])} of {len(doc['rows'])} published numbers shown: "
                 + ", ".join(f"{c[s]} {s}" for s in STATUSES))
    for paper, p in doc["papers"].items():
        if not papers or paper in papers:
            lines += [f"note [{paper}]: {n}" for n in p["notes"]]
    return "\n".join(_wrapped(lines, width))


def format_why(detail: dict, width: int | None = None) -> str:
    """One row in full (:func:`replicate.report.query.row_detail`): its status, published and
    reproduced values, tolerance and the tolerance's reason, why it is not reproduced, the
    finding it names (``findings.yaml``) and the claims that cite it."""
    r, f = detail["row"], detail["finding"]
    tol = fmt_tol(r["tolerance"])
    compare = {"le": "one-sided: reproduced <= published + tolerance",
               "ge": "one-sided: reproduced >= published - tolerance",
               "bool": "true or false"}.get(r.get("compare", "value"), "")
    diff = "—" if r["abs_diff"] is None else f"{fmt_diff(r['abs_diff'])} (relative {fmt_diff(r['rel_diff'])})"
    unit = f" {r['unit']}" if r["unit"] else ""
    fields = [("row", f"{r['paper']}/{r['id']} (result {r['result']}, {r['source']})"),
              ("quantity", r["quantity"]), ("kind", r["kind"] + (f" (fit: {r['fit']})" if r.get("fit") else "")),
              ("status", r["status"]),
              ("published", f"{cmp_word(r)}{r['printed']}" + (f" (value {_value(r['published'])}{unit})"
                                                             if str(r["printed"]) != _value(r["published"]) else unit)),
              ("reproduced", _value(r["reproduced"], missing=r["status"] == "missing") + unit),
              ("|diff|", diff), ("tolerance", tol + (f"; {compare}" if compare else "")),
              ("tolerance reason", r["reason"])]
    if str(r.get("deviation") or "").strip():
        fields.append(("deviation" if r["status"] == "deviation" else "note", r["deviation"]))
    if str(r.get("why") or "").strip():
        fields.append(("unresolved" if r["status"] == "unresolved" else "decided on", r["why"]))
    if r.get("proxy"):
        fields.append(("proxy", r["proxy"]))
    if r.get("erratum"):
        fields.append(("erratum", str(r["erratum"])))
    if r.get("spread_note"):
        fields.append(("spread", r["spread_note"]))
    shows = [s for s in detail["shows"] if s is not f]
    if f:
        fields.append(("finding", f"{f['id']} ({f['kind']}): {f['finding']}"
                       + (" This row shows the cause itself (the finding's evidence)." if len(shows)
                          < len(detail["shows"]) else "") + (f" Note: {f['note']}" if f.get("note") else "")))
        fields.append(("finding's rows", ", ".join(f["rows"]) or "none"))
    elif r["status"] in ("deviation", "failed"):
        fields.append(("finding", f"none named (no 'finding:' on this row of data/{r['paper']}/published.yaml)"))
    else:
        fields.append(("finding", "none"))
    for s in shows:
        fields.append(("shows the cause of", f"{s['id']} ({s['kind']}): {s['finding']}"))
    if detail["claims"]:
        for c in detail["claims"]:
            fields.append(("claim", f"{c['id']} [{c['verdict']}]: {c['claim']}"))
    else:
        fields.append(("claim", "no claim cites this row"))
    if r.get("figures"):
        fields.append(("figures", ", ".join(r["figures"])))
    label = max(len(k) for k, _ in fields) + 2
    lines = []
    for k, v in fields:
        text = f"{(k + ':').ljust(label)}{' '.join(str(v).split())}"
        lines += wrap_line(text, width, indent=label)
    return "\n".join(lines)
