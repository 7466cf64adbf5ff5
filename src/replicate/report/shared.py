"""What the report's views share: the legend, the table headers and the cells they build
from the report model (:mod:`.model`)."""
from __future__ import annotations

import re

from replicate.report.kit import cmp_word, fmt_diff, fmt_tol, fmt_value, ranges
from replicate.report.model import split_papers, verdict_tally
from replicate.vocabulary import FINDING_KINDS

__all__ = ["LEGEND", "HEADLINE_HEADER", "CLAIM_HEADER", "FINDING_HEADER", "findings_body", "ERRATA_HEADER",
           "CHOICES_HEADER", "ROW_HEADER", "prov_lines", "row_cells", "headline_body", "claim_evidence",
           "notes_for", "sens_text", "measured_text", "errata_body", "choices_body", "row_anchor", "claim_anchor",
           "finding_anchor", "claim_links", "finding_links", "split_links", "CHART_VERDICTS", "CHART_FINDINGS",
           "chart_rows", "PSEUDO_TITLE", "PSEUDO_INTRO"]


def prov_lines(prov: dict) -> list[tuple[str, str]]:
    m = prov.get("machine", {})
    pk = ", ".join(f"{k} {v}" for k, v in sorted(prov.get("packages", {}).items()))
    return [("git commit", f"{prov.get('git_commit')}" + (" (dirty: uncommitted changes)" if prov.get("git_dirty")
                                                            else " (clean)")),
            ("environment.lock sha256", str(prov.get("lock_sha256"))),
            ("date (UTC)", str(prov.get("date"))),
            ("machine", f"{m.get('hostname')} ({m.get('system')} {m.get('release')}, {m.get('machine')}, "
                        f"{m.get('cpus')} CPUs)"),
            ("python", str(prov.get("python"))),
            ("packages", pk)]


def row_cells(i: int, r: dict) -> list[str]:
    missing = r["status"] == "missing"
    return [str(i), r["quantity"], r["source"], r["kind"], cmp_word(r) + str(r["printed"]),
            fmt_value(r["reproduced"], missing=missing), r["unit"], fmt_tol(r["tolerance"]),
            fmt_diff(r["abs_diff"]), fmt_diff(r["rel_diff"])]


LEGEND = ("Only rows of kind prediction or experimental count as reproductions. A row is reproduced when "
          "|reproduced − published| ≤ abs + rel·|published| (or its one-sided / boolean comparison); deviation "
          "when outside that tolerance with a written explanation; failed when outside without one (or the "
          "computation failed); missing when the result is not built yet; unresolved when the run cannot decide "
          "(a comparison inside the resolution of what it compares, or a solver that stopped without a "
          "certificate): counted apart, never a reproduction or a deviation. Calibrated numbers (fitted to), design "
          "inputs (echoed), checks that hold by construction, consistency checks (printed numbers against each "
          "other, or our derivation against our model) and illustrations (a simulation that is not the paper's "
          "experiment or prediction) are shown with their status but never counted and never decide a claim; a "
          "failed row of any kind counts as failed and is named on the first line. "
          "A claim is reproduced when every counted evidence row is; not reproduced when a deviation no documented "
          "choice removes is among them; depends when it holds under some documented choices and not others; "
          "untestable when no prediction or experimental row tests it, or every one is unresolved.")
HEADLINE_HEADER = ["paper", "predictions", "reproduced", "deviation", "failed", "missing", "unresolved", "calibrated",
                   "design input", "by construction", "consistency", "illustration", "claims"]
CLAIM_HEADER = ["#", "claim", "source", "verdict", "evidence"]
FINDING_HEADER = ["finding", "kind", "claims it brings down", "rows", "shown by", "what would agree"]
ERRATA_HEADER = ["id", "source", "printed", "right", "evidence"]
CHOICES_HEADER = ["parameter", "value", "reason", "sensitivity", "measured"]


def headline_body(doc, papers=None) -> list[list[str]]:
    """One line per paper (``papers``, default every paper of ``doc``) of the headline table."""
    out = []
    for p in (doc["papers"] if papers is None else papers):
        d = doc["papers"][p]
        h = d["headline"]
        out.append([p] + [str(h[k]) for k in HEADLINE_HEADER[1:-1]] + [verdict_tally(d["verdicts"])])
    return out


def findings_body(findings: list) -> list[list[str]]:
    """One line per finding: the root cause, its kind, the claims and rows that name it and
    the rows that show the cause itself."""
    return [[f["finding"] + (f" ({f['note']})" if f.get("note") else ""), f["kind"],
             ", ".join(f["claims"]) or "none", ", ".join(f["rows"]) or "none", ", ".join(f["evidence"]),
             f.get("counterfactual") or ("not searched (a limitation, not a printed value)"
                                         if f["kind"] in ("model limitation", "method limitation") else "not built")]
            for f in findings]


def claim_evidence(c: dict) -> str:
    """The verdict's reason, then the evidence per choice (or the evidence rows)."""
    parts = [c["why"]]
    if c.get("readings"):
        parts.append("readings: " + "; ".join(f"{k}: {v}" for k, v in c["readings"].items()))
    if c["choices"]:
        parts += [f"{label}: {', '.join(ids)}" for label, ids in c["choices"].items()]
        common = [x for x in c["evidence"] if not any(x in ids for ids in c["choices"].values())]
        if common:
            parts.append(f"every choice: {', '.join(common)}")
    elif c["evidence"] and not c["why"].startswith("not reproduced"):
        parts.append("rows: " + ", ".join(c["evidence"]))
    if c["note"]:
        parts.append(c["note"])
    return " · ".join(p for p in parts if p)


ROW_HEADER = ["#", "quantity", "source", "kind", "published", "reproduced", "unit", "tolerance", "abs diff",
              "rel diff", "status"]


def notes_for(rows) -> list[tuple[str, str, str]]:
    """(row numbers, 'unresolved'|'deviation'|'note'|'spread'|'resolution'|'proxy'|'tolerance', text) for
    the rows' explanations; identical texts are listed once with the numbers of the rows they
    apply to. An unresolved row's ``why`` comes first (what the run cannot decide), a decided
    row's ``why`` (the resolution or certificate it was decided on) after the deviations."""
    groups: dict[tuple[str, str], list[int]] = {}
    for i, r in enumerate(rows, 1):
        groups.setdefault(("tolerance", " ".join(str(r["reason"]).split())), []).append(i)
        if r["status"] != "reproduced" and str(r.get("deviation", "")).strip():
            word = "deviation" if r["status"] == "deviation" else "note"
            groups.setdefault((word, " ".join(str(r["deviation"]).split())), []).append(i)
        if str(r.get("why") or "").strip():
            word = "unresolved" if r["status"] == "unresolved" else "resolution"
            groups.setdefault((word, " ".join(str(r["why"]).split())), []).append(i)
        if r.get("proxy"):
            groups.setdefault(("proxy", " ".join(str(r["proxy"]).split())), []).append(i)
        if r.get("spread_note"):
            groups.setdefault(("spread", str(r["spread_note"])), []).append(i)
    order = {"unresolved": 0, "deviation": 1, "note": 2, "spread": 3, "resolution": 4, "proxy": 5, "tolerance": 6}
    items = sorted(groups.items(), key=lambda kv: (order[kv[0][0]], kv[1][0]))
    return [(ranges(nums), word, text) for (word, text), nums in items]


def sens_text(s) -> str:
    if s is None:
        return "—"
    if isinstance(s, dict):
        return ", ".join(f"{k}: {v}" for k, v in s.items())
    return " ".join(str(s).split())


def measured_text(m, sensitivity=None) -> str:
    if not m:
        return "—" if sensitivity is None else "not measured yet"
    return f"{m['result']}: {m['key']} = {fmt_value(m['value'])} {m['unit']}".strip()




def errata_body(errata) -> list[list[str]]:
    """Rows of the errata table."""
    return [[e["id"], e["source"], e["printed"], e["right"], " ".join(str(e["evidence"]).split())] for e in errata]


def choices_body(choices) -> list[list[str]]:
    """Rows of the table of choices the paper left open."""
    return [[ch["path"], f"{fmt_value(ch['value'])} {ch['unit']}".strip(), ch["reason"], sens_text(ch["sensitivity"]),
             measured_text(ch["measured"], ch["sensitivity"])] for ch in choices]


# --------------------------------------------------------------------------- links and anchors
def row_anchor(paper: str, row_id: str) -> str:
    """The element id of a row of the report (unique across papers): ``row-<paper>-<id>``."""
    return f"row-{paper}-{row_id}"


def claim_anchor(paper: str, claim_id: str) -> str:
    return f"claim-{paper}-{claim_id}"


def finding_anchor(paper: str, finding_id: str) -> str:
    return f"finding-{paper}-{finding_id}"


def claim_links(c: dict, row_ids) -> dict[str, str]:
    """``{id: anchor}`` for the ids a claim's evidence cell names: its evidence rows (and the
    rows of each choice) that are rows of the report (``row_ids``: ``{(paper, id)}``), and the
    claims it summarizes."""
    named = list(c["evidence"]) + [x for ids in c["choices"].values() for x in ids]
    links = {x: claim_anchor(c["paper"], x) for x in c.get("summarizes") or ()}
    links.update({x: row_anchor(c["paper"], x) for x in named if (c["paper"], x) in row_ids})
    return links


def finding_links(f: dict, row_ids) -> dict[str, str]:
    """``{id: anchor}`` for a finding's rows, the rows that show it and the claims it brings down."""
    links = {x: claim_anchor(f["paper"], x) for x in f["claims"]}
    links.update({x: row_anchor(f["paper"], x) for x in list(f["rows"]) + list(f["evidence"])
                  if (f["paper"], x) in row_ids})
    return links


_WORD = re.compile(r"[A-Za-z0-9_]+")


def split_links(text: str, links: dict[str, str]) -> list[tuple[str, str | None]]:
    """``text`` cut into ``(piece, anchor)``: each whole word that is a key of ``links`` is a
    piece of its own with its anchor, the text between has anchor ``None``."""
    out, at = [], 0
    for m in _WORD.finditer(text):
        if m.group(0) in links:
            if m.start() > at:
                out.append((text[at:m.start()], None))
            out.append((m.group(0), links[m.group(0)]))
            at = m.end()
    if at < len(text):
        out.append((text[at:], None))
    return out


# --------------------------------------------------------------------------- the verdict chart
#: the chart's series: claim verdicts, coloured as their badges (kit.VERDICT_CLASS), and finding kinds
CHART_VERDICTS = [("reproduced", "#1a7f37"), ("not reproduced", "#cf222e"), ("depends", "#9a6700"),
                  ("untestable", "#8c959f")]
CHART_FINDINGS = list(zip(FINDING_KINDS, ("#8250df", "#bf3989", "#0969da", "#1b7c83")))

PSEUDO_TITLE = "Beyond the papers"
PSEUDO_INTRO = ("Registry entries that are not publications, built on the papers' designs (the robustness "
                "Monte Carlo, the SPR-H2 synthesis). They are counted here, apart: never in \"All papers\"; a "
                "failed row of theirs is named on the first line all the same.")


def chart_rows(doc) -> tuple[list[tuple[str, str, dict, dict]], int]:
    """The verdict chart's bars: ``[(paper, name, verdict counts, finding counts by kind)]``,
    the papers first, then the pseudo-papers, and the index of the first pseudo-paper."""
    real, pseudo = split_papers(doc)
    rows = [(p, doc["papers"][p]["name"], dict(doc["papers"][p]["verdicts"]),
             dict(doc["papers"][p]["headline"].get("findings_by_kind", {}))) for p in real + pseudo]
    return rows, len(real)
