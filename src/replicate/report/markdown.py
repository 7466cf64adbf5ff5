"""The Markdown view of the report model (``results/report.md``): GitHub-flavoured Markdown,
figures as links relative to the output folder."""
from __future__ import annotations

import os
from pathlib import Path

from replicate.report.kit import BADGE_MD, VERDICT_MD, md_escape, md_line, md_table
from replicate.report.model import failure_line, headline_line, headline_lines
from replicate.report.shared import (CHOICES_HEADER, CLAIM_HEADER, ERRATA_HEADER, FINDING_HEADER, HEADLINE_HEADER,
                                     LEGEND, ROW_HEADER, choices_body, claim_evidence, errata_body, findings_body,
                                     headline_body, notes_for, prov_lines, row_cells)

__all__ = ["render_markdown"]


def render_markdown(doc: dict, out_dir, root) -> str:
    """``report.md``: GitHub-flavoured Markdown, figures as links relative to ``out_dir``."""
    out_dir, root = Path(out_dir).resolve(), Path(root).resolve()
    failure = failure_line(doc)
    L = ([md_line(failure), ""] if failure else []) + ["# Replication report", ""]
    L += [f"- {md_escape(line)}" for line in headline_lines(doc)]
    L += ["", md_escape(LEGEND), ""]
    L += md_table(HEADLINE_HEADER, headline_body(doc))
    for paper, d in doc["papers"].items():
        L += ["", f"## {paper}", "", f"_{md_escape(d['citation'])}_", "",
              md_escape(headline_line(d["name"], d["headline"], d["verdicts"]))]
        for n in d["notes"]:
            L += ["", f"> Note: {md_escape(n)}"]
        found = [f for f in doc.get("findings", []) if f["paper"] == paper]
        if found:
            L += ["", f"#### Findings ({paper})", ""]
            L += md_table(FINDING_HEADER, findings_body(found))
        claims = [c for c in doc["claims"] if c["paper"] == paper]
        if claims:
            L += ["", f"#### Claims ({paper})", ""]
            L += md_table(CLAIM_HEADER, [[str(i), c["claim"], c["source"], VERDICT_MD[c["verdict"]],
                                           claim_evidence(c)] for i, c in enumerate(claims, 1)])
        for result, info in d["results"].items():
            rows = [r for r in doc["rows"] if r["paper"] == paper and r["result"] == result]
            figs = [f for f in d["figures"] if f["section"] == result]
            if not rows and not figs:
                continue
            state = ("not built yet" if info["status"] is None else "computed" if info["status"] == "ok"
                     else f"computation **failed**: {md_escape(info['message'])}")
            L += ["", f"### {md_escape(paper)} / {md_escape(result)}", "", f"Result `{result}`: {state}."
                  + (f" Summary: `{info['summary']}`." if info["summary"] else ""), ""]
            if rows:
                L += md_table(ROW_HEADER, [row_cells(i, r) + [BADGE_MD[r["status"]]] for i, r in enumerate(rows, 1)])
                L += [""] + [f"- {q}, {'**' + w + '**' if w != 'tolerance' else w}: {md_escape(t)}"
                             for q, w, t in notes_for(rows)]
            for f in figs:
                png = (root / f["png"]).resolve()
                rel = os.path.relpath(png, out_dir).replace(os.sep, "/")
                L += [""]
                if f["exists"]:
                    L += [f"![{md_escape(f['caption'] or f['name'])}]({rel})", "",
                          f"*Figure `{f['name']}`: {md_escape(f['caption'])}* ([PDF]({rel[:-4]}.pdf))"]
                else:
                    L += [f"*Figure `{f['name']}` ({md_escape(f['caption'])}) is not built yet: `{f['png']}` is missing.*"]
        for sv in d.get("sections", []):  # declared by the paper (registry.report_sections)
            L += ["", f"#### {md_escape(sv['title'])} ({paper})", "", md_escape(sv["line"])]
            if sv["body"]:
                L += [""] + md_table(sv["header"], sv["body"])
        L += ["", f"#### Errata ({paper})", ""]
        if d["errata"]:
            L += md_table(ERRATA_HEADER, errata_body(d["errata"]))
        else:
            L.append("None recorded.")
        L += ["", f"#### Choices the paper left open ({paper})", ""]
        if d["choices"]:
            L += md_table(CHOICES_HEADER, choices_body(d["choices"]))
        else:
            L.append("None recorded.")
    L += ["", "## Provenance", ""]
    L += md_table(["", ""], prov_lines(doc["provenance"]))
    return "\n".join(L) + "\n"
