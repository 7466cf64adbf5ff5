"""The replication report: every published number, reproduced or not, in one place.

Reads, never a hand-kept list:

- the registry (:func:`replicate.registry.entries`): which results and figures exist;
- ``data/<paper>/published.yaml`` and each ``results/<paper>/<result>/summary.json``,
  compared by :func:`replicate.check.check_result` (one row per published entry;
  ``missing`` where the result has no summary yet);
- ``data/<paper>/errata.yaml`` (a list of ``{id, source, printed, right, evidence}``,
  optionally ``entries: [published ids]``). A row outside its tolerance whose published
  entry has ``erratum: <id>``, whose id equals an erratum id, or that an erratum lists
  under ``entries``, is a ``deviation`` explained by that erratum instead of ``failed``;
- ``data/<paper>/parameters.yaml``: every mapping with a ``reason`` key is a choice the
  paper left open; its ``sensitivity`` (``"result: key ..."`` or ``{result, key}``) is
  looked up in that result's summary and shown where it was measured;
- ``figures/<paper>/<name>.png``, placed beside the rows of the first result they draw;
- ``data/synthesis/solver_survey.json`` (:data:`replicate.synthesis.survey.SURVEY_FILE`): the cvxpy solver survey
  written by ``benchmarks/bench_synthesis.py --write``, rendered in the synthesis section
  as a benchmark table (not a DAG result; "no solver survey recorded" when absent).

Writes ``results/report.json`` (validated against ``workflow/schemas/report.schema.json``),
``results/report.md`` (figures as relative links) and ``results/report.html`` (one
self-contained file, figures base64-inlined). ``python -m replicate report`` prints the
status table; ``--json`` prints the document; ``--check`` exits 1 when any row is
``failed`` (``deviation`` and ``missing`` do not gate); ``--build`` writes the files.
A failed row of any kind is counted in the headline's ``failed`` (and ``failed_by_kind``)
and named on the first line of every view by :func:`failure_line`, which the Snakefile's
``onsuccess`` hook prints too (:func:`announce_failures`).
Building never fails for a number outside its tolerance (DESIGN.md, Contracts); bad input
(a malformed published.yaml, errata.yaml or summary, or a key a result does not produce)
stops it with one line naming file and key.
"""
from __future__ import annotations

import base64
import datetime as _dt
import html
import json
import os
import platform
import re
import sys
from pathlib import Path
from typing import Any

__all__ = ["ReportError", "SCHEMA", "collect", "build", "validate", "render_markdown", "render_html",
           "format_status_table", "headline_counts", "headline_line", "headline_lines", "failure_line",
           "announce_failures", "load_errata",
           "load_choices", "solver_survey_section", "main"]

SCHEMA = Path(__file__).resolve().parents[2] / "workflow" / "schemas" / "report.schema.json"
from replicate.errors import InputError
from replicate.check import KINDS, PREDICTIVE, STATUSES  # noqa: E402  (light: check imports nothing heavy)
from replicate.claims import VERDICTS  # noqa: E402

ERRATUM_KEYS = ("id", "source", "printed", "right", "evidence")


class ReportError(InputError):
    """Bad input to the report (one line naming file and key)."""


# --------------------------------------------------------------------------- inputs
def load_errata(path) -> list[dict]:
    """``data/<paper>/errata.yaml``: a list (or ``{errata: [...]}``) of
    ``{id, source, printed, right, evidence}``; ``[]`` when the file does not exist."""
    from replicate.params import load_yaml

    path = Path(path)
    if not path.is_file():
        return []
    doc = load_yaml(path)
    items = doc.get("errata") if isinstance(doc, dict) else doc
    if not isinstance(items, list):
        raise ReportError(f"{path}: must be a list of errata (or a mapping with a list 'errata')")
    seen = set()
    for i, e in enumerate(items):
        if not isinstance(e, dict):
            raise ReportError(f"{path}: errata[{i}] must be a mapping")
        for k in ERRATUM_KEYS:
            if k not in e or not str(e[k]).strip():
                raise ReportError(f"{path}: erratum '{e.get('id', i)}': missing '{k}'")
        if e["id"] in seen:
            raise ReportError(f"{path}: erratum '{e['id']}': duplicate id")
        seen.add(e["id"])
        ents = e.get("entries", [])
        if not isinstance(ents, list) or not all(isinstance(x, str) for x in ents):
            raise ReportError(f"{path}: erratum '{e['id']}': 'entries' must be a list of published ids")
        if "test" in e:
            _check_erratum_test(e["test"], path, e["id"])
    return items


_TEST_REF = re.compile(r"^(tests/[\w/.-]+\.py)::(test_\w+)$")


def _check_erratum_test(ref, path: Path, eid: str) -> None:
    """An erratum's ``test: tests/<...>.py::test_name`` (the test that shows the printed form
    failing) has that form; that the test exists is checked by ``tests/test_errata_refs.py``
    (a tree without ``tests/`` still builds)."""
    if not (isinstance(ref, str) and _TEST_REF.match(ref)):
        raise ReportError(f"{path}: erratum '{eid}': test {ref!r} is not 'tests/<file>.py::test_<name>'")


def erratum_test_problem(ref: str, root) -> str | None:
    """Why ``tests/<file>.py::test_<name>`` does not name a test function under ``root``
    (``None`` when it does)."""
    m = _TEST_REF.match(ref)
    test_file = Path(root) / m.group(1)
    if not test_file.is_file():
        return f"test file {m.group(1)} does not exist"
    if not re.search(rf"^def {m.group(2)}\(", test_file.read_text(), flags=re.M):
        return f"{m.group(1)} has no test function {m.group(2)}"
    return None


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


def _citation(paper: str) -> str:
    """The paper package's declared ``CITATION`` (every registry paper has one; tested)."""
    import importlib

    return importlib.import_module(f"replicate.{paper}").CITATION


def _machine() -> dict:
    return {"hostname": platform.node(), "system": platform.system(), "release": platform.release(),
            "machine": platform.machine(), "cpus": os.cpu_count(), "python": platform.python_version()}


def _rel(path: Path, root: Path) -> str:
    try:
        return path.relative_to(root).as_posix()
    except ValueError:
        return str(path)


# --------------------------------------------------------------------------- collect
def collect(root, papers=None) -> dict:
    """Build the report document (what ``report.json`` holds) from the tree at ``root``.

    Parameters
    ----------
    root : path-like
        Project root with ``data/``, ``results/`` and ``figures/``.
    papers : sequence of str, optional
        Papers to include (default: every paper of the registry).
    """
    from replicate import check, registry
    from replicate.claims import evaluate, load_claims
    from replicate.io.provenance import provenance
    from replicate.io.tables import read_summary

    root = Path(root)
    papers = tuple(papers) if papers is not None else registry.PAPERS
    prov = dict(provenance(str(root)))
    prov["date"] = _dt.datetime.now(_dt.timezone.utc).replace(microsecond=0).isoformat()
    prov["machine"] = _machine()
    rows: list[dict] = []
    claim_docs: list[dict] = []
    paper_docs: dict[str, dict] = {}
    for paper in papers:
        data_dir = root / "data" / paper
        res_dir = root / "results" / paper
        entries = registry.entries((paper,))
        registered = [e.result for e in entries]
        published_path = data_dir / "published.yaml"
        published = check.load_published(published_path) if published_path.is_file() else []
        errata = load_errata(data_dir / "errata.yaml")
        errata_ids = {e["id"]: e for e in errata}
        by_erratum = {pid: e for e in errata for pid in e.get("entries", [])}
        for p in published:
            if "erratum" in p and p["erratum"] not in errata_ids:
                raise ReportError(f"{published_path}: entry '{p['id']}': erratum '{p['erratum']}' "
                                  f"not in {data_dir / 'errata.yaml'}")
        pub_by_id = {p["id"]: p for p in published}
        result_order = list(registered) + [r for r in dict.fromkeys(p["result"] for p in published)
                                           if r not in registered]
        # figures: beside the rows of the first result they draw
        figs = []
        for _, f in registry.figures((paper,)):
            png = root / "figures" / paper / f"{f.name}.png"
            section = next((r for r in f.results if r in result_order), f.results[0] if f.results else "")
            figs.append({"name": f.name, "caption": f.caption, "results": list(f.results), "section": section,
                         "png": _rel(png, root), "pdf": _rel(png.with_suffix(".pdf"), root),
                         "exists": png.is_file()})
        results_doc = {}
        paper_rows = []
        result_notes = []  # a result's own one-sentence finding (summary value 'report_note')
        for result in result_order:
            summary = res_dir / result / "summary.json"
            info = {"registered": result in registered, "summary": _rel(summary, root) if summary.is_file() else None,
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
                pe = pub_by_id[row["id"]]
                err = errata_ids.get(pe.get("erratum")) or errata_ids.get(row["id"]) or by_erratum.get(row["id"])
                row["erratum"] = err["id"] if err else None
                if row["status"] == "failed" and err and row["reproduced"] is not None:
                    row["status"] = "deviation"
                    row["deviation"] = (f"erratum {err['id']} ({err['source']}): printed {err['printed']}; "
                                        f"right: {err['right']}")
                row["registered"] = info["registered"]
                row["figures"] = [f["name"] for f in figs if result in f["results"]]
                paper_rows.append(row)
        counts = {s: sum(r["status"] == s for r in paper_rows) for s in STATUSES}
        kinds = {}
        for r in paper_rows:
            kinds[r["kind"]] = kinds.get(r["kind"], 0) + 1
        claims_path = data_dir / "claims.yaml"
        paper_claims = evaluate(paper, load_claims(claims_path, set(pub_by_id)), paper_rows)
        claim_docs += paper_claims
        notes: list[str] = []
        if not paper_claims and paper not in registry.PSEUDO_PAPERS:
            notes.append(f"{_rel(claims_path, root)} does not exist yet: none of this paper's claims is judged.")
        if not published_path.is_file():
            notes.append(f"{_rel(published_path, root)} does not exist yet: none of this paper's published "
                         "numbers are listed.")
        notes += result_notes
        unref = [r for r in registered if not results_doc[r]["n_published"]]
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
        paper_docs[paper] = {"citation": _citation(paper), "name": _display_name(paper), "counts": counts,
                             "headline": headline_counts(paper_rows), "kinds": kinds,
                             "verdicts": {v: sum(c["verdict"] == v for c in paper_claims) for v in VERDICTS},
                             "results": results_doc, "figures": figs, "errata": errata,
                             "choices": load_choices(data_dir / "parameters.yaml", res_dir), "notes": notes}
        rows += paper_rows
    counts = {s: sum(r["status"] == s for r in rows) for s in STATUSES}
    headline = {"all": headline_counts(rows)}
    headline.update({p: d["headline"] for p, d in paper_docs.items()})
    return {"schema_version": 2, "provenance": prov, "headline": headline, "claims": claim_docs, "counts": counts,
            "rows": rows, "papers": paper_docs}


def headline_counts(rows) -> dict:
    """What a reader may repeat: of the rows of kind ``prediction`` or ``experimental``, how
    many are reproduced, deviations and missing; the failed rows of every kind; the other
    kinds only counted.

    ``failed`` counts the failed rows whatever their kind and ``failed_by_kind`` splits them
    (``{kind: count}``, every kind of :data:`~replicate.vocabulary.KINDS`), so
    ``predictions == reproduced + deviation + missing + failed_by_kind[prediction] +
    failed_by_kind[experimental]``; a calibrated number, an echoed design input or a check
    that holds by construction is never a reproduction, but its failure always counts.
    """
    pred = [r for r in rows if r["kind"] in PREDICTIVE]
    failed = [r for r in rows if r["status"] == "failed"]
    out = {"predictions": len(pred)}
    out.update({s: sum(r["status"] == s for r in pred) for s in STATUSES})
    out["failed"] = len(failed)
    out.update({k: sum(r["kind"] == k for r in rows) for k in KINDS if k not in PREDICTIVE})
    out["failed_by_kind"] = {k: sum(r["kind"] == k for r in failed) for k in KINDS}
    return out


def _kind_tally(by_kind: dict) -> str:
    """``{"by construction": 3}`` -> "by construction"; several kinds -> "3 by construction,
    1 prediction" (most first, then in the order of :data:`~replicate.vocabulary.KINDS`)."""
    kinds = sorted((k for k, n in by_kind.items() if n),
                   key=lambda k: (-by_kind[k], KINDS.index(k) if k in KINDS else len(KINDS), k))
    return kinds[0] if len(kinds) == 1 else ", ".join(f"{by_kind[k]} {k}" for k in kinds)


def failure_line(doc: dict) -> str | None:
    """The first line of every view when a row failed, ``None`` when none did.

    "FAILED: 3 rows (by construction): forbes2011/table4_nonincreasing, ..." names every
    failed row of ``doc["rows"]`` (any kind, pseudo-papers included) as ``<paper>/<id>`` in
    the report's order, its kinds tallied as in :func:`_kind_tally`. The terminal table,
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
    return (f"FAILED: {n} row{'' if n == 1 else 's'} ({_kind_tally(by_kind)}): "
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


def _display_name(paper: str) -> str:
    """``damaren2000`` -> ``Damaren 2000``; a pseudo-paper keeps its name, capitalized."""
    m = re.fullmatch(r"([a-z]+)(\d{4})", paper)
    return f"{m.group(1).capitalize()} {m.group(2)}" if m else paper.capitalize()


def headline_line(name: str, h: dict, verdicts: dict | None = None) -> str:
    """One sentence per paper: "Damaren 2000: A of N predictions reproduced, B deviations
    (each explained); K numbers calibrated, M inputs echoed", with "; F rows failed (kinds)"
    before the calibrated numbers when rows of any kind failed."""
    s = (f"{name}: {h['reproduced']} of {h['predictions']} predictions reproduced, {h['deviation']} "
         f"deviation{'' if h['deviation'] == 1 else 's'} (each explained)")
    if h["missing"]:
        s += f", {h['missing']} missing"
    if h["failed"]:  # every kind (headline_counts)
        s += f"; {h['failed']} row{'' if h['failed'] == 1 else 's'} failed ({_kind_tally(h['failed_by_kind'])})"
    s += (f"; {h['calibrated']} number{'' if h['calibrated'] == 1 else 's'} calibrated, {h['design input']} "
          f"input{'' if h['design input'] == 1 else 's'} echoed")
    if h["by construction"]:
        s += f", {h['by construction']} by construction"
    if verdicts and sum(verdicts.values()):
        s += f". Claims: {_verdict_tally(verdicts)}"
    return s + "."


def headline_lines(doc: dict) -> list[str]:
    """The headline of ``doc``: one line per paper, then all papers together."""
    lines = [headline_line(d["name"], d["headline"], d["verdicts"]) for d in doc["papers"].values()]
    if len(doc["papers"]) > 1:
        allv = {v: sum(c["verdict"] == v for c in doc["claims"]) for v in VERDICTS}
        lines.append(headline_line("All papers", doc["headline"]["all"], allv))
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


# --------------------------------------------------------------------------- formatting
def _fnum(x: float, digits: int = 6) -> str:
    return f"{x:.{digits}g}"


def fmt_value(x: Any, *, published: bool = False, missing: bool = False, digits: int = 6) -> str:
    """Compact text for a published or reproduced value (null is infinite when printed)."""
    if missing:
        return "—"
    if x is None:
        return "∞ (null)" if published else "null"
    if isinstance(x, bool):
        return "true" if x else "false"
    if isinstance(x, (int, float)):
        return _fnum(x, digits)
    if isinstance(x, list):
        parts = [fmt_value(v, published=published, digits=min(digits, 4)) for v in x[:8]]
        return "[" + ", ".join(parts) + (", …" if len(x) > 8 else "") + "]"
    return str(x)


def _fdiff(x) -> str:
    return "—" if x is None else f"{x:.2g}"


def _tol(t: dict) -> str:
    parts = []
    if t.get("abs"):
        parts.append(f"±{_fnum(t['abs'], 3)}")
    if t.get("rel"):
        parts.append(f"{_fnum(100 * t['rel'], 3)} %")
    return " + ".join(parts) or "exact"


def _cmp_word(row: dict) -> str:
    return {"le": "≤ ", "ge": "≥ "}.get(row.get("compare", "value"), "")


def _cut(s: str, width: int) -> str:
    return s if len(s) <= width else s[:width - 1] + "…"


def _columns(header, body) -> list[str]:
    widths = [max([len(h)] + [len(b[i]) for b in body]) for i, h in enumerate(header)]
    lines = ["  ".join(h.ljust(w) for h, w in zip(header, widths)).rstrip(), "  ".join("-" * w for w in widths)]
    return lines + ["  ".join(c.ljust(w) for c, w in zip(b, widths)).rstrip() for b in body]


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
        body = [[c["paper"], c["id"], _cut(c["claim"], CLAIM_WIDTH), _cut(c["source"], 20), c["verdict"].upper()
                 if c["verdict"] == "not reproduced" else c["verdict"]] for c in sel]
        lines += _columns(["paper", "claim id", "claim", "source", "verdict"], body)
        lines.append(f"{len(sel)} of {len(doc['claims'])} claims shown")
        return "\n".join(lines)
    sel = [r for r in doc["rows"] if (not papers or r["paper"] in papers) and (not kinds or r["kind"] in kinds)
           and (not statuses or r["status"] in statuses)]
    header = ["paper", "result", "quantity", "kind", "published", "reproduced", "unit", "|diff|", "status"]
    body = []
    for r in sel:
        body.append([r["paper"], r["result"], _cut(r["quantity"], QUANTITY_WIDTH), r["kind"],
                     _cut(_cmp_word(r) + str(r["printed"]), PUBLISHED_WIDTH),
                     _cut(fmt_value(r["reproduced"], missing=r["status"] == "missing"), REPRODUCED_WIDTH), r["unit"],
                     _fdiff(r["abs_diff"]), r["status"].upper() if r["status"] in ("failed", "missing")
                     else r["status"]])
    lines += _columns(header, body)
    c = {s: sum(r["status"] == s for r in sel) for s in STATUSES}
    lines.append(f"{len(sel)} of {len(doc['rows'])} published numbers shown: "
                 + ", ".join(f"{c[s]} {s}" for s in STATUSES))
    for paper, p in doc["papers"].items():
        if not papers or paper in papers:
            lines += [f"note [{paper}]: {n}" for n in p["notes"]]
    return "\n".join(lines)


class _Raw(str):
    """Pre-rendered text: a ``<td>...</td>`` cell in HTML, Markdown that is not escaped."""


_MD_SPECIAL = re.compile(r"([\\`*_\[\]<>|])")


def _md_escape(s: Any) -> str:
    """Plain text for a Markdown table cell or paragraph (emphasis and pipes escaped)."""
    if isinstance(s, _Raw):
        return str(s)
    return _MD_SPECIAL.sub(r"\\\1", " ".join(str(s).split()))


def _md_line(s: str) -> str:
    """A paragraph of plain text that reads as itself in the raw file too: escaped like
    :func:`_md_escape`, but an underscore inside a word (``table4_nonincreasing``) is left
    as it is (CommonMark never reads it as emphasis)."""
    return re.sub(r"(?<=[A-Za-z0-9])\\_(?=[A-Za-z0-9])", "_", _md_escape(s))


def _md_table(header, body) -> list[str]:
    out = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    out += ["| " + " | ".join(_md_escape(c) for c in row) + " |" for row in body]
    return out


_VERDICT_MD = {k: _Raw(v) for k, v in {"reproduced": "✅ reproduced", "not reproduced": "❌ **not reproduced**",
                                        "depends": "⚠️ depends", "untestable": "⬜ untestable"}.items()}
_BADGE = {k: _Raw(v) for k, v in {"reproduced": "✅ reproduced", "deviation": "⚠️ deviation",
                                   "failed": "❌ **failed**", "missing": "⬜ **missing**"}.items()}


def _prov_lines(prov: dict) -> list[tuple[str, str]]:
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


def _row_cells(i: int, r: dict) -> list[str]:
    missing = r["status"] == "missing"
    return [str(i), r["quantity"], r["source"], r["kind"], _cmp_word(r) + str(r["printed"]),
            fmt_value(r["reproduced"], missing=missing), r["unit"], _tol(r["tolerance"]),
            _fdiff(r["abs_diff"]), _fdiff(r["rel_diff"])]


LEGEND = ("Only rows of kind prediction or experimental count as reproductions. A row is reproduced when "
          "|reproduced − published| ≤ abs + rel·|published| (or its one-sided / boolean comparison); deviation "
          "when outside that tolerance with a written explanation; failed when outside without one (or the "
          "computation failed); missing when the result is not built yet. Calibrated numbers (fitted to), design "
          "inputs (echoed) and checks that hold by construction are shown with their status but never counted as "
          "reproductions; a failed row of any kind counts as failed and is named on the first line. "
          "A claim is reproduced when every evidence row is; not reproduced when a deviation no documented choice "
          "removes is among them; depends when it holds under some documented choices and not others.")
HEADLINE_HEADER = ["paper", "predictions", "reproduced", "deviation", "failed", "missing", "calibrated",
                   "design input", "by construction", "claims"]
CLAIM_HEADER = ["#", "claim", "source", "verdict", "evidence"]


def _headline_body(doc) -> list[list[str]]:
    out = []
    for p, d in doc["papers"].items():
        h = d["headline"]
        out.append([p] + [str(h[k]) for k in HEADLINE_HEADER[1:9]] + [_verdict_tally(d["verdicts"])])
    return out


def _verdict_tally(verdicts: dict) -> str:
    """``{"reproduced": 10, "not reproduced": 3, ...}`` -> "10 of 14 reproduced, 3 not reproduced"."""
    n = sum(verdicts.values())
    if not n:
        return "none"
    return f"{verdicts['reproduced']} of {n} reproduced" + "".join(f", {verdicts[v]} {v}" for v in VERDICTS[1:]
                                                                 if verdicts[v])


def _claim_evidence(c: dict) -> str:
    """The verdict's reason, then the evidence per choice (or the evidence rows)."""
    parts = [c["why"]]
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


def _ranges(nums: list[int]) -> str:
    """[1, 2, 3, 5] -> '#1-3, #5'."""
    out, start, prev = [], None, None
    for n in nums + [None]:
        if start is not None and (n is None or n != prev + 1):
            out.append(f"#{start}" if start == prev else f"#{start}–{prev}")
            start = None
        if n is not None and start is None:
            start = n
        prev = n
    return ", ".join(out)


def _notes_for(rows) -> list[tuple[str, str, str]]:
    """(row numbers, 'tolerance'|'deviation'|'note', text) for the rows' explanations;
    identical texts are listed once with the numbers of the rows they apply to."""
    groups: dict[tuple[str, str], list[int]] = {}
    for i, r in enumerate(rows, 1):
        groups.setdefault(("tolerance", " ".join(str(r["reason"]).split())), []).append(i)
        if r["status"] != "reproduced" and str(r.get("deviation", "")).strip():
            word = "deviation" if r["status"] == "deviation" else "note"
            groups.setdefault((word, " ".join(str(r["deviation"]).split())), []).append(i)
    order = {"deviation": 0, "note": 1, "tolerance": 2}
    items = sorted(groups.items(), key=lambda kv: (order[kv[0][0]], kv[1][0]))
    return [(_ranges(nums), word, text) for (word, text), nums in items]


# --------------------------------------------------------------------------- solver survey
#: the paper whose section shows the solver survey (:data:`replicate.synthesis.survey.SURVEY_FILE`)
SURVEY_PAPER = "synthesis"
SURVEY_HEADER = ["solver", "status", "J2", "certified", "max LMI residual", "iterations", "SDP statuses",
                 "rescaling needed", "seconds"]


def solver_survey_section(root) -> dict:
    """What the synthesis section shows of the benchmark's solver survey: ``{"line": text,
    "header": [...], "body": [[cells]], "failed": [row is failed]}`` (``body`` empty and
    the line "No solver survey recorded ..." when the file is absent). A failed row shows
    ``failed: <message>`` and never a certificate."""
    from replicate.synthesis.survey import SURVEY_FILE, SurveyError, load_survey

    path = Path(root) / SURVEY_FILE
    try:
        doc = load_survey(path)
    except SurveyError as exc:
        raise ReportError(str(exc)) from None
    if doc is None:
        return {"line": f"No solver survey recorded ({SURVEY_FILE} is absent; "
                        "benchmarks/bench_synthesis.py --write records one).",
                "header": SURVEY_HEADER, "body": [], "failed": []}
    m, v = doc["machine"], doc["versions"]
    opts = doc["options"]
    line = (f"Benchmark table, not a DAG result: {SURVEY_FILE}, written by benchmarks/bench_synthesis.py --write "
            f"at commit {str(doc['git_commit'])[:10]}{' (dirty)' if doc.get('git_dirty') else ''} on {doc['date']}; "
            f"machine: {m.get('cpus')} CPUs, {m.get('platform')}; "
            + ", ".join(f"{k} {val}" for k, val in sorted(v.items()))
            + f". The cold-start run of synthesis/forbes2011_spr_h2 ({opts.get('mm_iterations')} MM + up to "
            f"{opts.get('qn_iterations')} quasi-Newton LMI steps) with each solver"
            + (f", from J2 = {fmt_value(doc['J2_cold_start'])}" if doc.get("J2_cold_start") is not None else "")
            + (f" (H2 bound {fmt_value(doc['J2_lower_bound'])}" if doc.get("J2_lower_bound") is not None else "")
            + (f", best NLP design {fmt_value(doc['J2_best_nlp'])})" if doc.get("J2_best_nlp") is not None
               else ")" if doc.get("J2_lower_bound") is not None else "")
            + f"; certified: the final design re-verified by an independent KYP solve ({doc.get('verifier', '?')}); "
            "rescaling needed: the first SDP posed without rescaling, and the first rung of the rescaling that "
            "solves it.")
    body, failed = [], []
    for r in doc["rows"]:
        bad = r["status"] != "ok"
        if r["rescaling_needed"] is None:
            resc = "—"
        else:
            resc = f"{'yes' if r['rescaling_needed'] else 'no'} ({r['scaling_needed']})"
        counts = r["sdp_status_counts"] or {}
        body.append([
            str(r["solver"]),
            f"failed: {' '.join(str(r['message']).split())}" if bad else "ok",
            "—" if r["J2"] is None else f"{r['J2']:.6f}",
            "—" if bad else ("yes" if r["certified"] else "no"),
            "—" if r["max_lmi_residual"] is None else f"{r['max_lmi_residual']:.1e}",
            "—" if r["iterations"] is None else str(r["iterations"]),
            ", ".join(f"{k}: {n}" for k, n in counts.items()) or "—",
            resc,
            "—" if r["seconds"] is None else f"{r['seconds']:.2f}",
        ])
        failed.append(bad)
    return {"line": line, "header": SURVEY_HEADER, "body": body, "failed": failed}


def render_markdown(doc: dict, out_dir, root) -> str:
    """``report.md``: GitHub-flavoured Markdown, figures as links relative to ``out_dir``."""
    out_dir, root = Path(out_dir).resolve(), Path(root).resolve()
    failure = failure_line(doc)
    L = ([_md_line(failure), ""] if failure else []) + ["# Replication report", ""]
    L += [f"- {_md_escape(line)}" for line in headline_lines(doc)]
    L += ["", _md_escape(LEGEND), ""]
    L += _md_table(HEADLINE_HEADER, _headline_body(doc))
    for paper, d in doc["papers"].items():
        L += ["", f"## {paper}", "", f"_{_md_escape(d['citation'])}_", "",
              _md_escape(headline_line(d["name"], d["headline"], d["verdicts"]))]
        for n in d["notes"]:
            L += ["", f"> Note: {_md_escape(n)}"]
        claims = [c for c in doc["claims"] if c["paper"] == paper]
        if claims:
            L += ["", f"#### Claims ({paper})", ""]
            L += _md_table(CLAIM_HEADER, [[str(i), c["claim"], c["source"], _VERDICT_MD[c["verdict"]],
                                           _claim_evidence(c)] for i, c in enumerate(claims, 1)])
        for result, info in d["results"].items():
            rows = [r for r in doc["rows"] if r["paper"] == paper and r["result"] == result]
            figs = [f for f in d["figures"] if f["section"] == result]
            if not rows and not figs:
                continue
            state = ("not built yet" if info["status"] is None else "computed" if info["status"] == "ok"
                     else f"computation **failed**: {_md_escape(info['message'])}")
            L += ["", f"### {_md_escape(paper)} / {_md_escape(result)}", "", f"Result `{result}`: {state}."
                  + (f" Summary: `{info['summary']}`." if info["summary"] else ""), ""]
            if rows:
                L += _md_table(ROW_HEADER, [_row_cells(i, r) + [_BADGE[r["status"]]] for i, r in enumerate(rows, 1)])
                L += [""] + [f"- {q}, {'**' + w + '**' if w != 'tolerance' else w}: {_md_escape(t)}"
                             for q, w, t in _notes_for(rows)]
            for f in figs:
                png = (root / f["png"]).resolve()
                rel = os.path.relpath(png, out_dir).replace(os.sep, "/")
                L += [""]
                if f["exists"]:
                    L += [f"![{_md_escape(f['caption'] or f['name'])}]({rel})", "",
                          f"*Figure `{f['name']}`: {_md_escape(f['caption'])}* ([PDF]({rel[:-4]}.pdf))"]
                else:
                    L += [f"*Figure `{f['name']}` ({_md_escape(f['caption'])}) is not built yet: `{f['png']}` is missing.*"]
        if paper == SURVEY_PAPER:
            sv = solver_survey_section(root)
            L += ["", f"#### Solver survey ({paper})", "", _md_escape(sv["line"])]
            if sv["body"]:
                L += [""] + _md_table(sv["header"], sv["body"])
        L += ["", f"#### Errata ({paper})", ""]
        if d["errata"]:
            L += _md_table(["id", "source", "printed", "right", "evidence"],
                           [[e["id"], e["source"], e["printed"], e["right"], " ".join(str(e["evidence"]).split())]
                            for e in d["errata"]])
        else:
            L.append("None recorded.")
        L += ["", f"#### Choices the paper left open ({paper})", ""]
        if d["choices"]:
            L += _md_table(["parameter", "value", "reason", "sensitivity", "measured"],
                           [[ch["path"], f"{fmt_value(ch['value'])} {ch['unit']}".strip(), ch["reason"],
                             _sens_text(ch["sensitivity"]), _measured_text(ch["measured"], ch["sensitivity"])] for ch in d["choices"]])
        else:
            L.append("None recorded.")
    L += ["", "## Provenance", ""]
    L += _md_table(["", ""], _prov_lines(doc["provenance"]))
    return "\n".join(L) + "\n"


def _sens_text(s) -> str:
    if s is None:
        return "—"
    if isinstance(s, dict):
        return ", ".join(f"{k}: {v}" for k, v in s.items())
    return " ".join(str(s).split())


def _measured_text(m, sensitivity=None) -> str:
    if not m:
        return "—" if sensitivity is None else "not measured yet"
    return f"{m['result']}: {m['key']} = {fmt_value(m['value'])} {m['unit']}".strip()


# --------------------------------------------------------------------------- HTML
CSS = """
:root{--ok:#1a7f37;--dev:#9a6700;--bad:#cf222e;--miss:#57606a;--line:#d0d7de;--bg:#f6f8fa}
*{box-sizing:border-box}
body{font:15px/1.5 -apple-system,"Segoe UI",Helvetica,Arial,"DejaVu Sans",sans-serif;color:#1f2328;
max-width:1200px;margin:0 auto;padding:24px 28px 64px;background:#fff}
h1{font-size:28px;margin:0 0 8px}h2{font-size:22px;border-bottom:1px solid var(--line);padding-bottom:4px;margin-top:40px}
h3{font-size:17px;margin-top:28px}h4{font-size:15px;margin:24px 0 8px}
.cite{font-style:italic;color:#444}
.scroll{overflow-x:auto;margin:8px 0 12px}
table{border-collapse:collapse;font-size:13.5px;width:100%}
th,td{border:1px solid var(--line);padding:4px 8px;text-align:left;vertical-align:top}
th{background:var(--bg);font-weight:600;white-space:nowrap}
td.num{font-family:"DejaVu Sans Mono",Menlo,Consolas,monospace;font-size:12.5px;white-space:nowrap}
td.num.wrap{white-space:normal;min-width:9em}
tr.failed td{background:#ffebe9}tr.missing td{background:#f6f8fa}tr.deviation td{background:#fff8c5}
.st{display:inline-block;padding:1px 8px;border-radius:10px;font-size:12px;font-weight:600;color:#fff;white-space:nowrap}
.st.reproduced{background:var(--ok)}.st.deviation{background:var(--dev)}.st.failed{background:var(--bad)}
.st.missing{background:var(--miss)}
.counts{display:flex;gap:10px;flex-wrap:wrap;margin:10px 0}
.counts span{padding:4px 12px;border-radius:6px;background:var(--bg);border:1px solid var(--line)}
.note{border-left:4px solid var(--dev);background:#fff8c5;padding:6px 10px;margin:6px 0;font-size:14px}
ul.expl{font-size:13.5px;margin:4px 0 12px;padding-left:20px}
figure{margin:16px 0;padding:10px;border:1px solid var(--line);border-radius:6px;background:#fff}
figure img{max-width:min(100%,900px);height:auto;display:block;margin:0 auto}
figcaption{font-size:13.5px;color:#444;margin-top:6px}
.prov td:first-child{white-space:nowrap;font-weight:600}
nav a{margin-right:14px}
ul.headline{font-size:16px;margin:12px 0;padding-left:22px}ul.headline li{margin:3px 0}
p.headline{font-size:15.5px;font-weight:600;margin:6px 0}
p.failure{color:var(--bad);font-size:16px;font-weight:700;margin:0 0 12px;overflow-wrap:anywhere}
tr.v-not-reproduced td{background:#ffebe9}tr.v-depends td{background:#fff8c5}
"""


def _e(s: Any) -> str:
    return html.escape(str(s), quote=True)


def _html_table(header, body, classes=None, num_cols=()) -> str:
    h = "".join(f"<th>{_e(x)}</th>" for x in header)
    head = f"<thead><tr>{h}</tr></thead>" if any(header) else ""
    rows = []
    for i, row in enumerate(body):
        cls = f' class="{classes[i]}"' if classes else ""
        cells = "".join(c if isinstance(c, _Raw) else
                        (f'<td class="num{" wrap" if len(c) > 18 else ""}">{_e(c)}</td>' if j in num_cols
                         else f"<td>{_e(c)}</td>")
                        for j, c in enumerate(row))
        rows.append(f"<tr{cls}>{cells}</tr>")
    return f'<div class="scroll"><table>{head}<tbody>{"".join(rows)}</tbody></table></div>'


def _badge(status: str) -> _Raw:
    return _Raw(f'<td><span class="st {status}">{status}</span></td>')


def _verdict_badge(v: str) -> _Raw:
    return _Raw(f'<td><span class="st {_VERDICT_CLASS[v]}">{_e(v)}</span></td>')


_VERDICT_CLASS = {"reproduced": "reproduced", "not reproduced": "failed", "depends": "deviation",
                  "untestable": "missing"}


def render_html(doc: dict, root) -> str:
    """``report.html``: one self-contained page (inline CSS, figures base64-inlined)."""
    root = Path(root)
    P = ["<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">',
         '<meta name="viewport" content="width=device-width, initial-scale=1">',
         "<title>Replication report</title>", f"<style>{CSS}</style></head><body>"]
    failure = failure_line(doc)
    if failure:
        P.append(f'<p class="failure" role="alert">{_e(failure)}</p>')
    P += ["<h1>Replication report</h1>",
          "<nav>" + "".join(f'<a href="#{_e(p)}">{_e(p)}</a>' for p in doc["papers"])
          + '<a href="#provenance">provenance</a></nav>',
          '<ul class="headline">' + "".join(f"<li>{_e(line)}</li>" for line in headline_lines(doc)) + "</ul>",
          f"<p>{_e(LEGEND)}</p>",
          _html_table(HEADLINE_HEADER, _headline_body(doc), num_cols=tuple(range(1, len(HEADLINE_HEADER) - 1)))]
    for paper, d in doc["papers"].items():
        h = d["headline"]
        P += [f'<h2 id="{_e(paper)}">{_e(paper)}</h2>', f'<p class="cite">{_e(d["citation"])}</p>',
              f'<p class="headline">{_e(headline_line(d["name"], h, d["verdicts"]))}</p>',
              '<div class="counts">' + f"<span><b>{h['predictions']}</b> predictions</span>"
              + "".join(f'<span><span class="st {s}">{s}</span> {h[s]}</span>' for s in STATUSES)
              + "".join(f"<span>{_e(k)}: {h[k]}</span>" for k in KINDS if k not in PREDICTIVE) + "</div>"]
        P += [f'<div class="note">Note: {_e(n)}</div>' for n in d["notes"]]
        claims = [c for c in doc["claims"] if c["paper"] == paper]
        if claims:
            P.append(f'<h3 id="{_e(paper)}-claims">Claims ({_e(paper)})</h3>')
            P.append(_html_table(CLAIM_HEADER, [[str(i), c["claim"], c["source"], _verdict_badge(c["verdict"]),
                                                 _claim_evidence(c)] for i, c in enumerate(claims, 1)],
                                 classes=["v-" + c["verdict"].replace(" ", "-") for c in claims], num_cols=(0,)))
        for result, info in d["results"].items():
            rows = [r for r in doc["rows"] if r["paper"] == paper and r["result"] == result]
            figs = [f for f in d["figures"] if f["section"] == result]
            if not rows and not figs:
                continue
            state = ("not built yet" if info["status"] is None else
                     f"computation failed: {info['message']}" if info["status"] == "failed" else "computed")
            P += [f'<h3 id="{_e(paper)}-{_e(result)}">{_e(paper)} / {_e(result)}</h3>',
                  f"<p>Result <code>{_e(result)}</code>: {_e(state)}."
                  + (f" Summary: <code>{_e(info['summary'])}</code>." if info["summary"] else "") + "</p>"]
            if rows:
                P.append(_html_table(ROW_HEADER, [_row_cells(i, r) + [_badge(r["status"])] for i, r in enumerate(rows, 1)],
                                     classes=[r["status"] for r in rows], num_cols=(0, 4, 5, 7, 8, 9)))
                P.append('<ul class="expl">' + "".join(f"<li>{_e(q)}, <b>{_e(w)}</b>: {_e(t)}</li>"
                                                        for q, w, t in _notes_for(rows)) + "</ul>")
            for f in figs:
                cap = f"Figure <code>{_e(f['name'])}</code>: {_e(f['caption'])}"
                if f["exists"]:
                    data = base64.b64encode((root / f["png"]).read_bytes()).decode("ascii")
                    P.append(f'<figure><img alt="{_e(f["caption"] or f["name"])}" '
                             f'src="data:image/png;base64,{data}"><figcaption>{cap}</figcaption></figure>')
                else:
                    P.append(f'<div class="note">{cap}: not built yet (<code>{_e(f["png"])}</code> is '
                             f"missing).</div>")
        if paper == SURVEY_PAPER:
            sv = solver_survey_section(root)
            P += [f'<h4 id="{_e(paper)}-solver-survey">Solver survey ({_e(paper)})</h4>', f"<p>{_e(sv['line'])}</p>"]
            if sv["body"]:
                P.append(_html_table(sv["header"], sv["body"], classes=["failed" if f else "" for f in sv["failed"]],
                                     num_cols=(2, 4, 5, 8)))
        P.append(f"<h4>Errata ({_e(paper)})</h4>")
        P.append(_html_table(["id", "source", "printed", "right", "evidence"],
                             [[e["id"], e["source"], e["printed"], e["right"], " ".join(str(e["evidence"]).split())]
                              for e in d["errata"]]) if d["errata"] else "<p>None recorded.</p>")
        P.append(f"<h4>Choices the paper left open ({_e(paper)})</h4>")
        P.append(_html_table(["parameter", "value", "reason", "sensitivity", "measured"],
                             [[ch["path"], f"{fmt_value(ch['value'])} {ch['unit']}".strip(), ch["reason"],
                               _sens_text(ch["sensitivity"]), _measured_text(ch["measured"], ch["sensitivity"])]
                              for ch in d["choices"]], num_cols=(1, 4)) if d["choices"] else "<p>None recorded.</p>")
    P += ['<h2 id="provenance">Provenance</h2>',
          '<div class="prov">' + _html_table(["", ""], _prov_lines(doc["provenance"])) + "</div>",
          "</body></html>"]
    return "\n".join(P) + "\n"


# --------------------------------------------------------------------------- build / CLI
def build(root, out_dir=None, papers=None) -> dict:
    """Collect, validate and write ``report.{json,md,html}`` into ``out_dir`` (default
    ``<root>/results``); returns the document."""
    from replicate.io.atomic import atomic_write_bytes
    from replicate.io.tables import write_json

    root = Path(root)
    out_dir = Path(out_dir) if out_dir is not None else root / "results"
    doc = collect(root, papers)
    validate(doc)
    out_dir.mkdir(parents=True, exist_ok=True)
    write_json(out_dir / "report.json", doc)
    atomic_write_bytes(out_dir / "report.md", render_markdown(doc, out_dir, root).encode())
    atomic_write_bytes(out_dir / "report.html", render_html(doc, root).encode())
    return doc


def main(args, root) -> int:
    """``python -m replicate report [--build] [--json] [--check] [--paper P] [--kind K] [--status S] [--claims]``."""
    from replicate.io.tables import jsonable

    try:
        doc = build(root) if args.build else collect(root)
    except InputError as exc:  # ReportError, PublishedError, ClaimsError, SummaryError, ParameterError
        print(f"replicate: error: {exc}", file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps(jsonable(doc), indent=2, sort_keys=True, allow_nan=False))
    else:
        print(format_status_table(doc, papers=getattr(args, "paper", None), kinds=getattr(args, "kind", None),
                                  statuses=getattr(args, "status", None), claims=getattr(args, "claims", False)))
        if args.build:
            print(f"wrote {Path(root) / 'results'}/report.{{json,md,html}}", file=sys.stderr)
    failure = failure_line(doc)
    if args.check and failure:
        print(f"replicate: report --check: {failure}", file=sys.stderr)
        return 1
    return 0
