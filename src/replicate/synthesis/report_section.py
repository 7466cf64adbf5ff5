"""The synthesis section of the replication report: the cvxpy solver survey that
``benchmarks/bench_synthesis.py --write`` records in ``data/synthesis/solver_survey.json``
(:data:`replicate.synthesis.survey.SURVEY_FILE`), as a benchmark table (not a DAG result;
"no solver survey recorded" when the file is absent). Declared in the package's
``PAPER.report_sections``; the report calls :func:`solver_survey` through the registry."""
from __future__ import annotations

from pathlib import Path

from replicate.synthesis.survey import SURVEY_FILE, load_survey

__all__ = ["solver_survey", "TITLE", "SURVEY_HEADER", "NUM_COLS"]

TITLE = "Solver survey"
#: the monospaced (numeric) columns of the table
NUM_COLS = (2, 4, 5, 8)


def _num(x) -> str:
    """A number as the report prints one (6 significant digits)."""
    return f"{x:.6g}"


SURVEY_HEADER = ["solver", "status", "J2", "certified", "max LMI residual", "iterations", "SDP statuses",
                 "rescaling needed", "seconds"]


def solver_survey(root) -> dict:
    """What the synthesis section shows of the benchmark's solver survey: ``{"line": text,
    "header": [...], "body": [[cells]], "failed": [row is failed]}`` (``body`` empty and
    the line "No solver survey recorded ..." when the file is absent). A failed row shows
    ``failed: <message>`` and never a certificate."""
    path = Path(root) / SURVEY_FILE
    doc = load_survey(path)  # a malformed file: SurveyError, one line naming file and key
    if doc is None:
        return {"title": TITLE, "line": f"No solver survey recorded ({SURVEY_FILE} is absent; "
                                        "benchmarks/bench_synthesis.py --write records one).",
                "header": SURVEY_HEADER, "body": [], "failed": [], "num_cols": NUM_COLS}
    m, v = doc["machine"], doc["versions"]
    opts = doc["options"]
    line = (f"Benchmark table, not a DAG result: {SURVEY_FILE}, written by benchmarks/bench_synthesis.py --write "
            f"at commit {str(doc['git_commit'])[:10]}{' (dirty)' if doc.get('git_dirty') else ''} on {doc['date']}; "
            f"machine: {m.get('cpus')} CPUs, {m.get('platform')}; "
            + ", ".join(f"{k} {val}" for k, val in sorted(v.items()))
            + f". The cold-start run of synthesis/forbes2011_spr_h2 ({opts.get('mm_iterations')} MM + up to "
            f"{opts.get('qn_iterations')} quasi-Newton LMI steps) with each solver"
            + (f", from J2 = {_num(doc['J2_cold_start'])}" if doc.get("J2_cold_start") is not None else "")
            + (f" (H2 bound {_num(doc['J2_lower_bound'])}" if doc.get("J2_lower_bound") is not None else "")
            + (f", best NLP design {_num(doc['J2_best_nlp'])})" if doc.get("J2_best_nlp") is not None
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
    return {"title": TITLE, "line": line, "header": SURVEY_HEADER, "body": body, "failed": failed,
            "num_cols": NUM_COLS}
