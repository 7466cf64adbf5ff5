"""The Markdown view of the report model (``results/report.md``): GitHub-flavoured Markdown,
figures as links relative to the output folder.

The failure line and the headline first, then the verdict table (claims per paper by verdict,
findings by kind), then each paper: its claims and findings, then its results and rows. The
pseudo-papers (robustness, synthesis) come after the papers, in a section of their own. Each
row carries an anchor ``row-<paper>-<row id>`` and each claim ``claim-<paper>-<claim id>``
(``<a id=... name=...>``, which GitHub keeps as ``user-content-...`` and follows); the ids a
claim or a finding names link to them. Nothing is folded here: a link into a closed
``<details>`` does not open it on GitHub, and the file is also read as text."""
from __future__ import annotations

import os
from pathlib import Path

from replicate.report.kit import BADGE_MD, VERDICT_MD, Raw, md_escape, md_line, md_table
from replicate.report.model import failure_line, headline_line, headline_lines, split_papers
from replicate.report.shared import (CHART_FINDINGS, CHART_VERDICTS, CHOICES_HEADER, CLAIM_HEADER, ERRATA_HEADER,
                                     FINDING_HEADER, HEADLINE_HEADER, LEGEND, PSEUDO_INTRO, PSEUDO_TITLE, ROW_HEADER,
                                     chart_rows, choices_body, claim_anchor, claim_evidence, claim_links, errata_body,
                                     finding_anchor, finding_links, findings_body, headline_body, notes_for,
                                     prov_lines, row_anchor, row_cells, split_links)

__all__ = ["render_markdown", "verdict_table"]


def _anchor(a: str) -> str:
    return f'<a id="{a}" name="{a}"></a>'


def _linked(text: str, links: dict) -> Raw:
    """``text`` as a Markdown cell whose ids are links to their anchors."""
    return Raw("".join(md_escape(piece) if a is None else f"[{md_escape(piece)}](#{a})"
                       for piece, a in split_links(" ".join(str(text).split()), links)))


def _anchored(anchor: str, cells: list) -> list:
    """``cells`` with ``anchor`` put before the first one."""
    return [Raw(_anchor(anchor) + md_escape(cells[0]))] + list(cells[1:])


def verdict_table(doc: dict) -> list[str]:
    """The verdict chart as a table: per paper, its claims by verdict and its findings by kind
    (the pseudo-papers after the papers, in italics)."""
    rows, n_real = chart_rows(doc)
    if not rows:
        return []
    header = ["paper"] + [f"claims {v}" for v, _ in CHART_VERDICTS] + [f"findings: {k}" for k, _ in CHART_FINDINGS]
    body = []
    for i, (p, name, v, f) in enumerate(rows):
        label = f"[{md_escape(name)}](#{p})"
        body.append([Raw(label if i < n_real else f"_{label}_")] + [str(v.get(k, 0)) for k, _ in CHART_VERDICTS]
                    + [str(f.get(k, 0)) for k, _ in CHART_FINDINGS])
    return md_table(header, body)


def _paper(doc: dict, paper: str, out_dir: Path, root: Path, row_ids: set, level: int) -> list[str]:
    d = doc["papers"][paper]
    h, h1, h2 = "#" * level, "#" * (level + 1), "#" * (level + 2)
    L = ["", f"{h} {paper}", "", f"_{md_escape(d['citation'])}_", "",
         md_escape(headline_line(d["name"], d["headline"], d["verdicts"]))]
    for n in d["notes"]:
        L += ["", f"> Note: {md_escape(n)}"]
    claims = [c for c in doc["claims"] if c["paper"] == paper]
    if claims:
        L += ["", f"{h2} Claims ({paper})", ""]
        L += md_table(CLAIM_HEADER, [_anchored(claim_anchor(paper, c["id"]),
                                               [str(i), c["claim"], c["source"], VERDICT_MD[c["verdict"]],
                                                _linked(claim_evidence(c), claim_links(c, row_ids))])
                                     for i, c in enumerate(claims, 1)])
    found = [f for f in doc.get("findings", []) if f["paper"] == paper]
    if found:
        L += ["", f"{h2} Findings ({paper})", ""]
        body = []
        for f, cells in zip(found, findings_body(found)):
            links = finding_links(f, row_ids)
            body.append(_anchored(finding_anchor(paper, f["id"]),
                                  [_linked(c, links) if j in (2, 3, 4) else c for j, c in enumerate(cells)]))
        L += md_table(FINDING_HEADER, body)
    for result, info in d["results"].items():
        rows = [r for r in doc["rows"] if r["paper"] == paper and r["result"] == result]
        figs = [f for f in d["figures"] if f["section"] == result]
        if not rows and not figs:
            continue
        state = ("not built yet" if info["status"] is None else "computed" if info["status"] == "ok"
                 else f"computation **failed**: {md_escape(info['message'])}")
        L += ["", f"{h1} {md_escape(paper)} / {md_escape(result)}", "", f"Result `{result}`: {state}."
              + (f" Summary: `{info['summary']}`." if info["summary"] else ""), ""]
        if rows:
            L += md_table(ROW_HEADER, [_anchored(row_anchor(paper, r["id"]), row_cells(i, r) + [BADGE_MD[r["status"]]])
                                       for i, r in enumerate(rows, 1)])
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
        L += ["", f"{h2} {md_escape(sv['title'])} ({paper})", "", md_escape(sv["line"])]
        if sv["body"]:
            L += [""] + md_table(sv["header"], sv["body"])
    L += ["", f"{h2} Errata ({paper})", ""]
    if d["errata"]:
        L += md_table(ERRATA_HEADER, errata_body(d["errata"]))
    else:
        L.append("None recorded.")
    L += ["", f"{h2} Choices the paper left open ({paper})", ""]
    if d["choices"]:
        L += md_table(CHOICES_HEADER, choices_body(d["choices"]))
    else:
        L.append("None recorded.")
    return L


def render_markdown(doc: dict, out_dir, root) -> str:
    """``report.md``: GitHub-flavoured Markdown, figures as links relative to ``out_dir``."""
    out_dir, root = Path(out_dir).resolve(), Path(root).resolve()
    real, pseudo = split_papers(doc)
    row_ids = {(r["paper"], r["id"]) for r in doc["rows"]}
    failure = failure_line(doc)  # every paper's failed rows, pseudo-papers included
    L = ([md_line(failure), ""] if failure else []) + ["# Replication report", ""]
    L += [f"- {md_escape(line)}" for line in headline_lines(doc, pseudo=False)]
    table = verdict_table(doc)
    if table:
        L += ["", "Claims by verdict and findings by kind:", ""] + table
    L += ["", md_escape(LEGEND), ""]
    if real:
        L += md_table(HEADLINE_HEADER, headline_body(doc, real))
    for paper in real:
        L += _paper(doc, paper, out_dir, root, row_ids, 2)
    if pseudo:
        L += ["", f"## {PSEUDO_TITLE}", "", md_escape(PSEUDO_INTRO), ""]
        L += [f"- {md_escape(line)}" for line in headline_lines(doc, pseudo=True)]
        L += [""] + md_table(HEADLINE_HEADER, headline_body(doc, pseudo))
        for paper in pseudo:
            L += _paper(doc, paper, out_dir, root, row_ids, 3)
    L += ["", "## Provenance", ""]
    L += md_table(["", ""], prov_lines(doc["provenance"]))
    return "\n".join(L) + "\n"
