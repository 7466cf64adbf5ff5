"""What the report's views share: the legend, the table headers and the cells they build
from the report model (:mod:`.model`)."""
from __future__ import annotations

from replicate.report.kit import cmp_word, fmt_diff, fmt_tol, fmt_value, ranges
from replicate.report.model import verdict_tally

__all__ = ["LEGEND", "HEADLINE_HEADER", "CLAIM_HEADER", "FINDING_HEADER", "findings_body", "ERRATA_HEADER",
           "CHOICES_HEADER", "ROW_HEADER", "prov_lines", "row_cells", "headline_body", "claim_evidence",
           "notes_for", "sens_text", "measured_text", "errata_body", "choices_body"]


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


def headline_body(doc) -> list[list[str]]:
    out = []
    for p, d in doc["papers"].items():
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
