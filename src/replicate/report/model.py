"""The report model: every published number, reproduced or not, and every claim, in one
document (what ``results/report.json`` holds), from which the views (:mod:`.terminal`,
:mod:`.markdown`, :mod:`.html`) render.

Reads, never a hand-kept list:

- the registry (:func:`replicate.registry.entries`): which results and figures exist, each
  paper's citation and the report sections it declares (:func:`replicate.registry.report_sections`;
  the report imports no paper);
- a paper's verdict files, loaded once (:func:`replicate.paperdata.load`): ``published.yaml``
  rows compared with each ``results/<paper>/<result>/summary.json`` by
  :func:`replicate.check.check_result` (``missing`` where the result has no summary yet),
  the errata rule (:func:`replicate.check.apply_errata`), the claims
  (:func:`replicate.claims.evaluate`);
- ``data/<paper>/parameters.yaml``: every mapping with a ``reason`` key is a choice the
  paper left open; its ``sensitivity`` (``"result: key ..."`` or ``{result, key}``) is
  looked up in that result's summary and shown where it was measured;
- a result's own one-sentence finding (summary value ``report_note``), added to its paper's notes;
- ``figures/<paper>/<name>.png``, placed beside the rows of the first result they draw.

A failed row of any kind is counted in the headline's ``failed`` (and ``failed_by_kind``)
and named on the first line of every view by :func:`failure_line`, which the Snakefile's
``onsuccess`` hook prints too (:func:`announce_failures`). Building never fails for a number
outside its tolerance (DESIGN.md, Contracts); bad input (a malformed published.yaml,
errata.yaml or summary, or a key a result does not produce) stops it with one line naming
file and key.
"""
from __future__ import annotations

import datetime as _dt
import json
import os
import platform
import re
import sys
from pathlib import Path

from replicate import findings, paperdata, registry
from replicate.check import KINDS, PREDICTIVE, STATUSES
from replicate.claims import VERDICTS
from replicate.errors import InputError
from replicate.vocabulary import FINDING_KINDS

__all__ = ["ReportError", "SCHEMA", "collect", "validate", "headline_counts", "headline_line", "headline_lines",
           "failure_line", "announce_failures", "load_choices", "sections", "split_papers", "display_name", "kind_tally",
           "verdict_tally", "machine", "rel"]

SCHEMA = Path(__file__).resolve().parents[3] / "workflow" / "schemas" / "report.schema.json"


class ReportError(InputError):
    """Bad input to the report (one line naming file and key)."""


# --------------------------------------------------------------------------- inputs
_SENS = re.compile(r"^\s*([a-z0-9_]+)\s*(?::\s*([A-Za-z0-9_]+))?")


def _sensitivity_target(sens) -> tuple[str | None, str | None]:
    """``"table2: mu_cr_delay1 (...)"`` or ``{result: table2, key: mu_cr_delay1}`` -> (result, key)."""
    if isinstance(sens, dict):
        return sens.get("result"), sens.get("key")
    if isinstance(sens, str):
        m = _SENS.match(sens)
        if m:
            return m.group(1), m.group(2)
    return None, None


def load_choices(path, results_dir: Path | None = None) -> list[dict]:
    """Every mapping with a ``reason`` key in ``parameters.yaml`` (a choice the paper left
    open), with its measured sensitivity where ``results_dir/<result>/summary.json`` has it."""
    from replicate.io.tables import read_summary
    from replicate.params import load_yaml

    path = Path(path)
    if not path.is_file():
        return []
    doc = load_yaml(path)
    out: list[dict] = []

    def walk(node, where):
        if isinstance(node, dict):
            if "reason" in node:
                out.append({"path": ".".join(where), "value": node.get("value"), "unit": node.get("unit", ""),
                            "reason": " ".join(str(node["reason"]).split()),
                            "sensitivity": node.get("sensitivity"), "measured": None})
                return
            for k, v in node.items():
                walk(v, where + [str(k)])
        elif isinstance(node, list):
            for i, v in enumerate(node):
                walk(v, where + [f"[{i}]"])

    walk(doc, [])
    for c in out:
        result, key = _sensitivity_target(c["sensitivity"])
        if results_dir is None or not result:
            continue
        summary = results_dir / result / "summary.json"
        if not summary.is_file():
            continue
        s = read_summary(summary)
        if key and key in s["values"]:
            c["measured"] = {"result": result, "key": key, "value": s["values"][key],
                             "unit": s["units"].get(key, "")}
    return out


def machine() -> dict:
    """The host the report is built on (provenance)."""
    return {"hostname": platform.node(), "system": platform.system(), "release": platform.release(),
            "machine": platform.machine(), "cpus": os.cpu_count(), "python": platform.python_version()}


def rel(path: Path, root: Path) -> str:
    """``path`` relative to ``root`` as POSIX text (as it is when outside)."""
    try:
        return path.relative_to(root).as_posix()
    except ValueError:
        return str(path)


def sections(paper: str, root) -> list[dict]:
    """The sections the paper declares for its part of the report
    (:func:`replicate.registry.report_sections`), each ``{"title", "line", "header", "body",
    "failed", "num_cols"}`` from its hook called with the project root."""
    out = []
    for hook in registry.report_sections(paper):
        sec = dict(hook(Path(root)))
        sec["num_cols"] = list(sec.get("num_cols", ()))
        out.append(sec)
    return out


# --------------------------------------------------------------------------- collect
def collect(root, papers=None, run=None) -> dict:
    """Build the report document (what ``report.json`` holds) from the tree at ``root``.

    Parameters
    ----------
    root : path-like
        Project root with ``data/`` (and the workspace's ``results/`` and ``figures/``).
    papers : sequence of str, optional
        Papers to include (default: every paper of the registry).
    run : path-like, optional
        The run whose ``results/`` and ``figures/`` are read (default ``root``, the workspace;
        a named run is ``root/runs/<name>``). Paths in the document are relative to ``root``.
    """
    from replicate import check
    from replicate.claims import evaluate
    from replicate.validate import template_leftovers
    from replicate.io.provenance import provenance
    from replicate.io.tables import read_summary

    root = Path(root)
    run = Path(run) if run is not None else root
    papers = tuple(papers) if papers is not None else registry.papers()
    prov = dict(provenance(str(root)))
    prov["date"] = _dt.datetime.now(_dt.timezone.utc).replace(microsecond=0).isoformat()
    prov["machine"] = machine()
    rows: list[dict] = []
    claim_docs: list[dict] = []
    finding_docs: list[dict] = []
    paper_docs: dict[str, dict] = {}
    for paper in papers:
        data_dir = root / "data" / paper
        res_dir = run / "results" / paper
        entries = registry.entries((paper,))
        registered = [e.result for e in entries]
        pdata = paperdata.load(data_dir, paper)  # published, claims, errata: loaded once, validated
        published_path, published, errata = pdata.published_path, list(pdata.published), list(pdata.errata)
        result_order = list(registered) + [r for r in dict.fromkeys(p["result"] for p in published)
                                           if r not in registered]
        # figures: beside the rows of the first result they draw
        figs = []
        for _, f in registry.figures((paper,)):
            png = run / "figures" / paper / f"{f.name}.png"
            section = next((r for r in f.results if r in result_order), f.results[0] if f.results else "")
            figs.append({"name": f.name, "caption": f.caption, "results": list(f.results), "section": section,
                         "png": rel(png, root), "pdf": rel(png.with_suffix(".pdf"), root),
                         "exists": png.is_file()})
        results_doc = {}
        paper_rows = []
        result_notes = []  # a result's own one-sentence finding (summary value 'report_note')
        for result in result_order:
            summary = res_dir / result / "summary.json"
            info = {"registered": result in registered, "summary": rel(summary, root) if summary.is_file() else None,
                    "status": None, "message": "", "provenance": None,
                    "figures": [f["name"] for f in figs if f["section"] == result],
                    "n_published": sum(p["result"] == result for p in published)}
            if summary.is_file():
                s = read_summary(summary)
                sp = s.get("provenance", {}) or {}
                if isinstance(note := (s.get("values") or {}).get("report_note"), str) and note.strip():
                    result_notes.append(f"{result}: {note.strip()}")
                info.update(status=s["status"], message=s.get("message", ""),
                            provenance={k: sp.get(k) for k in ("git_commit", "git_dirty", "lock_sha256",
                                                               "compute_seconds")})
            results_doc[result] = info
            if not info["n_published"]:
                continue
            for row in check.check_result(paper, result, published_path, summary, entries=published):
                check.apply_errata(row, pdata.erratum_of(row["id"]))
                entry = pdata.pub_by_id.get(row["id"], {})
                row.update({k: entry.get(k) for k in ("finding", "same_as", "group")})
                row["registered"] = info["registered"]
                row["figures"] = [f["name"] for f in figs if result in f["results"]]
                paper_rows.append(row)
        counts = {s: sum(r["status"] == s for r in paper_rows) for s in STATUSES}
        kinds = {}
        for r in paper_rows:
            kinds[r["kind"]] = kinds.get(r["kind"], 0) + 1
        claims_path = pdata.claims_path
        paper_claims = evaluate(paper, list(pdata.claims), paper_rows)
        claim_docs += paper_claims
        paper_findings = findings.derive(paper, pdata.findings, paper_rows, paper_claims)
        attach_counterfactual(paper_findings, res_dir / "counterfactual" / "summary.json",
                              declared="counterfactual" in registered)
        finding_docs += paper_findings
        notes: list[str] = []
        if not paper_claims and paper not in registry.pseudo_papers():
            notes.append(f"{rel(claims_path, root)} does not exist yet: none of this paper's claims is judged.")
        if not published_path.is_file():
            notes.append(f"{rel(published_path, root)} does not exist yet: none of this paper's published "
                         "numbers are listed.")
        notes += result_notes
        left = template_leftovers(paper, root)
        if left:
            notes.append(f"TEMPLATE placeholders of 'python -m replicate new' are left in {', '.join(left)}: "
                         "these rows and claims are the template's, not the paper's.")
        read = {x for p in published for x in check.ref_results(p)}  # read by a row's spread, resolution or certificate
        unref = [r for r in registered if not results_doc[r]["n_published"] and r not in read]
        if unref:
            notes.append(f"registered result{'s' if len(unref) > 1 else ''} {', '.join(unref)}: no published "
                         "number refers to "
                         f"{'them' if len(unref) > 1 else 'it'} (figures or intermediate results only).")
        unreg = [r for r in result_order if r not in registered]
        if unreg:
            leftover = [r for r in unreg if results_doc[r]["summary"]]
            notes.append("published numbers of results not in the registry yet (their rows are missing): "
                         + ", ".join(unreg) + "."
                         + (f" Checked against summaries left by an earlier run instead: {', '.join(leftover)}."
                            if leftover else ""))
        stale = [f"{r} ({str(info['provenance']['git_commit'])[:10]})" for r, info in results_doc.items()
                 if (info["provenance"] or {}).get("git_commit")
                 and prov["git_commit"] not in ("unknown", info["provenance"]["git_commit"])]
        if stale:
            notes.append(f"computed at another commit than this report's ({prov['git_commit'][:10]}): "
                         + ", ".join(stale) + ".")
        paper_docs[paper] = {"citation": registry.citation(paper), "name": display_name(paper),
                             "pseudo": paper in registry.pseudo_papers(), "counts": counts,
                             "headline": headline_counts(paper_rows, paper_findings), "kinds": kinds,
                             "verdicts": {v: sum(c["verdict"] == v for c in paper_claims) for v in VERDICTS},
                             "results": results_doc, "figures": figs, "errata": errata,
                             "choices": load_choices(data_dir / "parameters.yaml", res_dir), "notes": notes,
                             "sections": sections(paper, root)}
        rows += paper_rows
    counts = {s: sum(r["status"] == s for r in rows) for s in STATUSES}  # every row: the gate
    # "All papers" is the publications; the pseudo-papers (registry entries that are not
    # publications) are counted apart, under "pseudo" (failure_line still names their failures)
    pseudo = {p for p, d in paper_docs.items() if d["pseudo"]}
    headline = {"all": headline_counts([r for r in rows if r["paper"] not in pseudo],
                                       [f for f in finding_docs if f["paper"] not in pseudo]),
                "pseudo": headline_counts([r for r in rows if r["paper"] in pseudo],
                                          [f for f in finding_docs if f["paper"] in pseudo])}
    headline.update({p: d["headline"] for p, d in paper_docs.items()})
    return {"schema_version": 3, "provenance": prov, "headline": headline, "claims": claim_docs,
            "findings": finding_docs, "counts": counts, "rows": rows, "papers": paper_docs}


def attach_counterfactual(paper_findings: list, summary_path, declared: bool = True) -> None:
    """Each finding's ``what_would_agree`` (its candidates, ranked: issue 31) and
    ``counterfactual`` (one sentence per searched row) from the paper's ``counterfactual``
    result; both None when the result is not built (or failed), or the finding is out of scope
    (``counterfactual`` says so when the paper declares no such result)."""
    from replicate.io.tables import read_summary

    summary = read_summary(summary_path) if Path(summary_path).is_file() else None
    values = summary["values"] if summary and summary.get("status") == "ok" else {}
    for f in paper_findings:
        f["what_would_agree"] = values.get("what_would_agree", {}).get(f["id"])
        detail = values.get("findings", {}).get(f["id"])
        f["counterfactual"] = detail["sentence"] if detail else (
            None if declared else "not searched: the paper declares no counterfactual candidates")


def independent_checks(rows) -> list[list[dict]]:
    """The independent checks among ``rows`` (docs/formats.md, "Each check counted once"): the
    rows of a counted kind (``prediction``, ``experimental``) that are decided (not
    ``unresolved``) and not the ``same_as`` of another row, one check per ``group`` (rows
    derived from the same printed numbers, per paper) and one per ungrouped row. Each check is
    the list of its rows, in report order."""
    checks: dict[tuple, list[dict]] = {}
    for r in rows:
        if r["kind"] not in PREDICTIVE or r["status"] == "unresolved" or r.get("same_as"):
            continue
        key = (r["paper"], "group", r["group"]) if r.get("group") else (r["paper"], "row", r["id"])
        checks.setdefault(key, []).append(r)
    return list(checks.values())


def headline_counts(rows, findings=()) -> dict:
    """What a reader may repeat: of the rows of kind ``prediction`` or ``experimental``, how
    many are reproduced, deviations, missing and unresolved; the failed rows of every kind;
    the other kinds only counted; and ``checks`` (the independent checks,
    :func:`independent_checks`), ``checks_reproduced`` (those whose every row is reproduced),
    ``checks_deviation`` (those with a deviating or failed row), ``findings`` and
    ``findings_by_kind`` (of ``findings``, the report's finding entries).

    ``failed`` counts the failed rows whatever their kind and ``failed_by_kind`` splits them
    (``{kind: count}``, every kind of :data:`~replicate.vocabulary.KINDS`), so
    ``predictions == reproduced + deviation + missing + unresolved + failed_by_kind[prediction]
    + failed_by_kind[experimental]``; a calibrated number, an echoed design input, a check
    that holds by construction, a consistency check or an illustration is never a
    reproduction, but its failure always counts. ``unresolved`` rows (the run cannot decide)
    are counted apart from the checks: :func:`headline_line` says "A of N" over the decided
    ones (``predictions - unresolved``).
    """
    pred = [r for r in rows if r["kind"] in PREDICTIVE]
    failed = [r for r in rows if r["status"] == "failed"]
    out = {"predictions": len(pred)}
    out.update({s: sum(r["status"] == s for r in pred) for s in STATUSES})
    out["failed"] = len(failed)
    out.update({k: sum(r["kind"] == k for r in rows) for k in KINDS if k not in PREDICTIVE})
    out["failed_by_kind"] = {k: sum(r["kind"] == k for r in failed) for k in KINDS}
    checks = independent_checks(rows)
    out["checks"] = len(checks)
    out["checks_reproduced"] = sum(all(r["status"] == "reproduced" for r in c) for c in checks)
    out["checks_deviation"] = sum(any(r["status"] in ("deviation", "failed") for r in c) for c in checks)
    out["findings"] = len(findings)
    out["findings_by_kind"] = {k: sum(f["kind"] == k for f in findings) for k in FINDING_KINDS}
    return out


def kind_tally(by_kind: dict) -> str:
    """``{"by construction": 3}`` -> "by construction"; several kinds -> "3 by construction,
    1 prediction" (most first, then in the order of :data:`~replicate.vocabulary.KINDS`)."""
    kinds = sorted((k for k, n in by_kind.items() if n),
                   key=lambda k: (-by_kind[k], KINDS.index(k) if k in KINDS else len(KINDS), k))
    return kinds[0] if len(kinds) == 1 else ", ".join(f"{by_kind[k]} {k}" for k in kinds)


def failure_line(doc: dict) -> str | None:
    """The first line of every view when a row failed, ``None`` when none did.

    "FAILED: 3 rows (by construction): forbes2011/table4_nonincreasing, ..." names every
    failed row of ``doc["rows"]`` (any kind, pseudo-papers included) as ``<paper>/<id>`` in
    the report's order, its kinds tallied as in :func:`kind_tally`. The terminal table,
    report.md, report.html, ``report --check`` and the Snakefile's ``onsuccess`` hook
    (:func:`announce_failures`) all print this line.
    """
    failed = [r for r in doc["rows"] if r["status"] == "failed"]
    if not failed:
        return None
    by_kind: dict[str, int] = {}
    for r in failed:
        by_kind[r["kind"]] = by_kind.get(r["kind"], 0) + 1
    n = len(failed)
    return (f"FAILED: {n} row{'' if n == 1 else 's'} ({kind_tally(by_kind)}): "
            + ", ".join(f"{r['paper']}/{r['id']}" for r in failed))


def announce_failures(path, stream=None) -> str | None:
    """The Snakefile's ``onsuccess`` hook: print :func:`failure_line` of the report at
    ``path`` (``results/report.json``) to ``stream`` (default stderr, beside Snakemake's own
    log) and return it.

    Never raises and prints nothing when the report is absent (a dry run, a partial target),
    unreadable or not a report document: the hook must not fail a run whose jobs all
    finished; ``report --check`` is the gate.
    """
    try:
        line = failure_line(json.loads(Path(path).read_text()))
        if line:
            print(line, file=stream if stream is not None else sys.stderr, flush=True)
        return line
    except Exception:  # noqa: BLE001  (a garbled or half-written report says nothing here)
        return None


def display_name(paper: str) -> str:
    """``damaren2000`` -> ``Damaren 2000``; a pseudo-paper keeps its name, capitalized."""
    m = re.fullmatch(r"([a-z]+)(\d{4})", paper)
    return f"{m.group(1).capitalize()} {m.group(2)}" if m else paper.capitalize()


def finding_tally(by_kind: dict) -> str:
    """``{"paper inconsistency": 1, "model limitation": 2}`` -> "1 paper inconsistency, 2 model
    limitations" (in the order of :data:`~replicate.vocabulary.FINDING_KINDS`)."""
    def plural(k):
        return k[:-1] + "ies" if k.endswith("y") else k + "s"

    return ", ".join(f"{n} {k if n == 1 else plural(k)}" for k in FINDING_KINDS if (n := by_kind.get(k, 0)))


def headline_line(name: str, h: dict, verdicts: dict | None = None) -> str:
    """One sentence per paper: "Damaren 2000: A of N independent checks reproduced; D
    deviations from F findings (k paper inconsistencies, ...); U unresolved (the run cannot
    decide; not counted); K numbers calibrated, M inputs echoed", with "; F rows failed
    (kinds)" before the calibrated numbers when rows of any kind failed. N counts the
    independent checks (:func:`independent_checks`: a ``group`` once, a ``same_as`` row not
    at all, an unresolved row apart); the kinds shown but not counted (by construction,
    consistency, illustration) follow when there are any."""
    n, a, d = h["checks"], h["checks_reproduced"], h["checks_deviation"]
    s = f"{name}: {a} of {n} independent check{'' if n == 1 else 's'} reproduced"
    if d:
        s += f"; {d} deviation{'' if d == 1 else 's'}"
        if h["findings"]:
            s += f" from {h['findings']} finding{'' if h['findings'] == 1 else 's'} ({finding_tally(h['findings_by_kind'])})"
    if h["missing"]:
        s += f"; {h['missing']} missing"
    if h.get("unresolved"):
        s += f"; {h['unresolved']} unresolved (the run cannot decide; not counted)"
    if h["failed"]:  # every kind (headline_counts)
        s += f"; {h['failed']} row{'' if h['failed'] == 1 else 's'} failed ({kind_tally(h['failed_by_kind'])})"
    s += (f"; {h['calibrated']} number{'' if h['calibrated'] == 1 else 's'} calibrated, {h['design input']} "
          f"input{'' if h['design input'] == 1 else 's'} echoed")
    for k in ("by construction", "consistency", "illustration"):
        if h.get(k):
            s += f", {h[k]} {k}" if k == "by construction" else f", {h[k]} {k} row{'' if h[k] == 1 else 's'}"
    if verdicts and sum(verdicts.values()):
        s += f". Claims: {verdict_tally(verdicts)}"
    return s + "."


def split_papers(doc: dict) -> tuple[list[str], list[str]]:
    """The papers of ``doc`` and its pseudo-papers (``papers[p]["pseudo"]``), each in report order."""
    papers = doc.get("papers", {})
    pseudo = [p for p, d in papers.items() if d.get("pseudo")]
    return [p for p in papers if p not in pseudo], pseudo


def headline_lines(doc: dict, pseudo: bool | None = None) -> list[str]:
    """The headline of ``doc``: one line per paper, then "All papers" (the papers together,
    when there are several; never the pseudo-papers), then one line per pseudo-paper.
    ``pseudo=False``: the papers and "All papers" only; ``True``: the pseudo-papers' lines only."""
    real, fake = split_papers(doc)

    def line(p):
        d = doc["papers"][p]
        return headline_line(d["name"], d["headline"], d["verdicts"])

    lines = [line(p) for p in real] if pseudo is not True else []
    if pseudo is not True and len(real) > 1:
        allv = {v: sum(c["verdict"] == v for c in doc["claims"] if c["paper"] in real) for v in VERDICTS}
        lines.append(headline_line("All papers", doc["headline"]["all"], allv))
    if pseudo is not False:
        lines += [line(p) for p in fake]
    return lines


def validate(doc: dict, schema_path=SCHEMA) -> None:
    """Check a report document against ``workflow/schemas/report.schema.json``."""
    import jsonschema

    schema = json.loads(Path(schema_path).read_text())
    errors = sorted(jsonschema.Draft202012Validator(schema).iter_errors(doc), key=lambda e: list(e.absolute_path))
    if errors:
        e = errors[0]
        where = "/".join(str(p) for p in e.absolute_path) or "top level"
        raise ReportError(f"report.json does not match {schema_path}: at '{where}': {e.message.splitlines()[0][:200]}")




def verdict_tally(verdicts: dict) -> str:
    """``{"reproduced": 10, "not reproduced": 3, ...}`` -> "10 of 14 reproduced, 3 not reproduced"."""
    n = sum(verdicts.values())
    if not n:
        return "none"
    return f"{verdicts['reproduced']} of {n} reproduced" + "".join(f", {verdicts[v]} {v}" for v in VERDICTS[1:]
                                                                 if verdicts[v])


