"""The HTML view of the report model (``results/report.html``): one self-contained page,
inline CSS (:data:`replicate.report.kit.CSS`), figures base64-inlined, the verdict chart an
inline SVG.

Made to be scanned: the failure line, the headline and the verdict chart (claims per paper by
verdict, findings by kind) first; in each paper its claims and findings, open, then its
results, each folded (``<details>``) with its rows, their explanations and its figures (a
result whose computation or a row of which failed is open), then its errata and the choices
it left open, folded too. The pseudo-papers (robustness, synthesis) come after the papers, in
a section of their own. Every row has the id ``row-<paper>-<row id>``, every claim
``claim-<paper>-<claim id>``; the ids a claim or a finding names link to them. The page has no
script: a browser that reveals the target of a link opens the closed fold around it (Chromium
does; tests/browser/test_report_browser.py follows a link and checks it)."""
from __future__ import annotations

import base64
from pathlib import Path

from replicate.check import KINDS, PREDICTIVE, STATUSES
from replicate.report.kit import CSS, Raw, badge, escape, html_table, svg_bars, verdict_badge
from replicate.report.model import failure_line, headline_line, headline_lines, split_papers
from replicate.report.shared import (CHART_FINDINGS, CHART_VERDICTS, CHOICES_HEADER, CLAIM_HEADER, ERRATA_HEADER,
                                     FINDING_HEADER, HEADLINE_HEADER, LEGEND, PSEUDO_INTRO, PSEUDO_TITLE, ROW_HEADER,
                                     chart_rows, choices_body, claim_anchor, claim_evidence, claim_links, errata_body,
                                     finding_anchor, finding_links, findings_body, headline_body, notes_for,
                                     prov_lines, row_anchor, row_cells, split_links)

__all__ = ["render_html", "verdict_charts"]


def _link_html(text: str, links: dict) -> str:
    """``text`` as HTML whose ids are links (:func:`replicate.report.shared.split_links`)."""
    return "".join(escape(piece) if a is None else f'<a class="ev" href="#{escape(a)}">{escape(piece)}</a>'
                   for piece, a in split_links(text, links))


def _linked(text: str, links: dict) -> Raw:
    """A table cell of ``text`` whose ids are links."""
    return Raw(f"<td>{_link_html(text, links)}</td>")


def _touches(labels, cells, links: dict) -> Raw:
    """One cell of labelled lines ("claims it brings down: ...", "rows: ...") whose ids link."""
    return Raw('<td class="ids">' + "<br>".join(f"<b>{escape(label)}</b>: " + _link_html(c, links)
                                                for label, c in zip(labels, cells)) + "</td>")


def verdict_charts(doc: dict) -> str:
    """The two charts at the top of the page: claims per paper by verdict, findings per paper
    by kind (inline SVG; a paper's label links to its claims, or its findings)."""
    rows, n_real = chart_rows(doc)
    if not rows:
        return ""
    gap = n_real if 0 < n_real < len(rows) else None
    claims = svg_bars("Claims by verdict", [(name, f"#{p}-claims" if sum(v.values()) else None, v)
                                            for p, name, v, _ in rows], CHART_VERDICTS, gap_before=gap,
                      empty="no claims")
    found = svg_bars("Findings by kind", [(name, f"#{p}-findings" if sum(f.values()) else None, f)
                                          for p, name, _, f in rows], CHART_FINDINGS, gap_before=gap,
                     empty="no findings")
    return f'<div class="charts" id="chart"><figure>{claims}</figure><figure>{found}</figure></div>'


def _fold(summary: str, body: list[str], *, id_: str | None = None, open_: bool = False) -> list[str]:
    attrs = (f' id="{escape(id_)}"' if id_ else "") + (" open" if open_ else "")
    return [f'<details class="fold"{attrs}><summary>{summary}</summary>', *body, "</details>"]


def _tally(rows) -> str:
    n = len(rows)
    counts = [f"{sum(r['status'] == s for r in rows)} {s}" for s in STATUSES if any(r["status"] == s for r in rows)]
    return f"{n} row{'' if n == 1 else 's'}" + (": " + ", ".join(counts) if counts else "")


def _paper(doc: dict, paper: str, root: Path, row_ids: set, level: int) -> list[str]:
    """One paper's part of the page; its heading is ``<h{level}>``."""
    d = doc["papers"][paper]
    h, h1, h2 = f"h{level}", f"h{level + 1}", f"h{level + 2}"
    hd = d["headline"]
    P = [f'<{h} id="{escape(paper)}">{escape(paper)}</{h}>', f'<p class="cite">{escape(d["citation"])}</p>',
         f'<p class="headline">{escape(headline_line(d["name"], hd, d["verdicts"]))}</p>',
         '<div class="counts">' + f"<span><b>{hd['predictions']}</b> predictions</span>"
         + "".join(f'<span><span class="st {s}">{s}</span> {hd[s]}</span>' for s in STATUSES)
         + "".join(f"<span>{escape(k)}: {hd[k]}</span>" for k in KINDS if k not in PREDICTIVE) + "</div>"]
    P += [f'<div class="note">Note: {escape(n)}</div>' for n in d["notes"]]
    claims = [c for c in doc["claims"] if c["paper"] == paper]
    if claims:
        P.append(f'<{h1} id="{escape(paper)}-claims">Claims ({escape(paper)})</{h1}>')
        P.append(html_table(CLAIM_HEADER, [[str(i), c["claim"], c["source"], verdict_badge(c["verdict"]),
                                             _linked(claim_evidence(c), claim_links(c, row_ids))]
                                            for i, c in enumerate(claims, 1)],
                            classes=["v-" + c["verdict"].replace(" ", "-") for c in claims], num_cols=(0,),
                            ids=[claim_anchor(paper, c["id"]) for c in claims], table_class="claims"))
    found = [f for f in doc.get("findings", []) if f["paper"] == paper]
    if found:
        P.append(f'<{h1} id="{escape(paper)}-findings">Findings ({escape(paper)})</{h1}>')
        # the three id lists of FINDING_HEADER in one cell, so that the finding's text keeps its width
        P.append(html_table(FINDING_HEADER[:2] + [" · ".join(FINDING_HEADER[2:])],
                            [cells[:2] + [_touches(FINDING_HEADER[2:], cells[2:], finding_links(f, row_ids))]
                             for f, cells in zip(found, findings_body(found))],
                            ids=[finding_anchor(paper, f["id"]) for f in found], table_class="findings"))
    results = []
    for result, info in d["results"].items():
        rows = [r for r in doc["rows"] if r["paper"] == paper and r["result"] == result]
        figs = [f for f in d["figures"] if f["section"] == result]
        if rows or figs:
            results.append((result, info, rows, figs))
    if results:
        P.append(f'<{h1} id="{escape(paper)}-results">Results and rows ({escape(paper)})</{h1}>')
    for result, info, rows, figs in results:
        failed = info["status"] == "failed" or any(r["status"] == "failed" for r in rows)
        state = ("not built yet" if info["status"] is None else
                 f"computation failed: {info['message']}" if info["status"] == "failed" else "computed")
        short = "not built yet" if info["status"] is None else "computation failed" if info["status"] == "failed" \
            else "computed"
        what = [_tally(rows)] if rows else []
        if figs:
            what.append(f"{len(figs)} figure{'' if len(figs) == 1 else 's'}")
        body = [f"<p>Result <code>{escape(result)}</code>: {escape(state)}."
                + (f" Summary: <code>{escape(info['summary'])}</code>." if info["summary"] else "") + "</p>"]
        if rows:
            body.append(html_table(ROW_HEADER, [row_cells(i, r) + [badge(r["status"])] for i, r in enumerate(rows, 1)],
                                   classes=[r["status"] for r in rows], num_cols=(0, 4, 5, 7, 8, 9),
                                   ids=[row_anchor(paper, r["id"]) for r in rows]))
            body.append('<ul class="expl">' + "".join(f"<li>{escape(q)}, <b>{escape(w)}</b>: {escape(t)}</li>"
                                                      for q, w, t in notes_for(rows)) + "</ul>")
        for f in figs:
            cap = f"Figure <code>{escape(f['name'])}</code>: {escape(f['caption'])}"
            if f["exists"]:
                data = base64.b64encode((root / f["png"]).read_bytes()).decode("ascii")
                body.append(f'<figure><img alt="{escape(f["caption"] or f["name"])}" '
                            f'src="data:image/png;base64,{data}"><figcaption>{cap}</figcaption></figure>')
            else:
                body.append(f'<div class="note">{cap}: not built yet (<code>{escape(f["png"])}</code> is '
                            f"missing).</div>")
        summary = (f"<b>{escape(paper)} / {escape(result)}</b> <span class=\"sum\">· {escape(short)}"
                   + "".join(f" · {escape(w)}" for w in what) + "</span>")
        P += _fold(summary, body, id_=f"{paper}-{result}", open_=failed)
    for sv in d.get("sections", []):  # declared by the paper (registry.report_sections)
        anchor = "-".join(sv["title"].lower().split())
        P += [f'<{h2} id="{escape(paper)}-{escape(anchor)}">{escape(sv["title"])} ({escape(paper)})</{h2}>',
              f"<p>{escape(sv['line'])}</p>"]
        if sv["body"]:
            P.append(html_table(sv["header"], sv["body"], classes=["failed" if f else "" for f in sv["failed"]],
                                num_cols=tuple(sv.get("num_cols", ()))))
    n_err, n_ch = len(d["errata"]), len(d["choices"])
    P += _fold(f"<b>Errata ({escape(paper)})</b> <span class=\"sum\">· {n_err or 'none'} recorded</span>",
               [html_table(ERRATA_HEADER, errata_body(d["errata"])) if n_err else "<p>None recorded.</p>"],
               id_=f"{paper}-errata")
    P += _fold(f"<b>Choices the paper left open ({escape(paper)})</b> <span class=\"sum\">· {n_ch or 'none'} "
               "recorded</span>",
               [html_table(CHOICES_HEADER, choices_body(d["choices"]), num_cols=(1, 4)) if n_ch
                else "<p>None recorded.</p>"], id_=f"{paper}-choices")
    return P


def render_html(doc: dict, root) -> str:
    """``report.html``: one self-contained page (inline CSS and SVG, figures base64-inlined)."""
    root = Path(root)
    real, pseudo = split_papers(doc)
    row_ids = {(r["paper"], r["id"]) for r in doc["rows"]}
    P = ["<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">',
         '<meta name="viewport" content="width=device-width, initial-scale=1">',
         "<title>Replication report</title>", f"<style>{CSS}</style></head><body>"]
    failure = failure_line(doc)  # every paper's failed rows, pseudo-papers included
    if failure:
        P.append(f'<p class="failure" role="alert">{escape(failure)}</p>')
    nav = "".join(f'<a href="#{escape(p)}">{escape(p)}</a>' for p in real)
    if pseudo:
        nav += (f'<a href="#pseudo-papers">{escape(PSEUDO_TITLE.lower())}:</a>'
                + "".join(f'<a href="#{escape(p)}">{escape(p)}</a>' for p in pseudo))
    P += ["<h1>Replication report</h1>", f'<nav>{nav}<a href="#provenance">provenance</a></nav>',
          '<ul class="headline">' + "".join(f"<li>{escape(line)}</li>" for line in headline_lines(doc, pseudo=False))
          + "</ul>", verdict_charts(doc), f"<p>{escape(LEGEND)}</p>"]
    if real:
        P.append(html_table(HEADLINE_HEADER, headline_body(doc, real), num_cols=tuple(range(1, len(HEADLINE_HEADER) - 1)),
                            table_class="headline"))
    for paper in real:
        P += _paper(doc, paper, root, row_ids, 2)
    if pseudo:
        P += [f'<h2 id="pseudo-papers">{escape(PSEUDO_TITLE)}</h2>', f"<p>{escape(PSEUDO_INTRO)}</p>",
              '<ul class="headline">' + "".join(f"<li>{escape(line)}</li>" for line in headline_lines(doc, pseudo=True))
              + "</ul>",
              html_table(HEADLINE_HEADER, headline_body(doc, pseudo), num_cols=tuple(range(1, len(HEADLINE_HEADER) - 1)),
                         table_class="headline")]
        for paper in pseudo:
            P += _paper(doc, paper, root, row_ids, 3)
    P += ['<h2 id="provenance">Provenance</h2>',
          '<div class="prov">' + html_table(["", ""], prov_lines(doc["provenance"])) + "</div>",
          "</body></html>"]
    return "\n".join(P) + "\n"
