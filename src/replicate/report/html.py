"""The HTML view of the report model (``results/report.html``): one self-contained page,
inline CSS (:data:`replicate.report.kit.CSS`), figures base64-inlined."""
from __future__ import annotations

import base64
from pathlib import Path

from replicate.check import KINDS, PREDICTIVE, STATUSES
from replicate.report.kit import CSS, badge, escape, html_table, verdict_badge
from replicate.report.model import failure_line, headline_line, headline_lines
from replicate.report.shared import (CHOICES_HEADER, CLAIM_HEADER, ERRATA_HEADER, FINDING_HEADER, HEADLINE_HEADER,
                                     LEGEND, ROW_HEADER, choices_body, claim_evidence, errata_body, findings_body,
                                     headline_body, notes_for, prov_lines, row_cells)

__all__ = ["render_html"]


def render_html(doc: dict, root) -> str:
    """``report.html``: one self-contained page (inline CSS, figures base64-inlined)."""
    root = Path(root)
    P = ["<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">',
         '<meta name="viewport" content="width=device-width, initial-scale=1">',
         "<title>Replication report</title>", f"<style>{CSS}</style></head><body>"]
    failure = failure_line(doc)
    if failure:
        P.append(f'<p class="failure" role="alert">{escape(failure)}</p>')
    P += ["<h1>Replication report</h1>",
          "<nav>" + "".join(f'<a href="#{escape(p)}">{escape(p)}</a>' for p in doc["papers"])
          + '<a href="#provenance">provenance</a></nav>',
          '<ul class="headline">' + "".join(f"<li>{escape(line)}</li>" for line in headline_lines(doc)) + "</ul>",
          f"<p>{escape(LEGEND)}</p>",
          html_table(HEADLINE_HEADER, headline_body(doc), num_cols=tuple(range(1, len(HEADLINE_HEADER) - 1)))]
    for paper, d in doc["papers"].items():
        h = d["headline"]
        P += [f'<h2 id="{escape(paper)}">{escape(paper)}</h2>', f'<p class="cite">{escape(d["citation"])}</p>',
              f'<p class="headline">{escape(headline_line(d["name"], h, d["verdicts"]))}</p>',
              '<div class="counts">' + f"<span><b>{h['predictions']}</b> predictions</span>"
              + "".join(f'<span><span class="st {s}">{s}</span> {h[s]}</span>' for s in STATUSES)
              + "".join(f"<span>{escape(k)}: {h[k]}</span>" for k in KINDS if k not in PREDICTIVE) + "</div>"]
        P += [f'<div class="note">Note: {escape(n)}</div>' for n in d["notes"]]
        found = [f for f in doc.get("findings", []) if f["paper"] == paper]
        if found:
            P.append(f'<h3 id="{escape(paper)}-findings">Findings ({escape(paper)})</h3>')
            P.append(html_table(FINDING_HEADER, findings_body(found)))
        claims = [c for c in doc["claims"] if c["paper"] == paper]
        if claims:
            P.append(f'<h3 id="{escape(paper)}-claims">Claims ({escape(paper)})</h3>')
            P.append(html_table(CLAIM_HEADER, [[str(i), c["claim"], c["source"], verdict_badge(c["verdict"]),
                                                 claim_evidence(c)] for i, c in enumerate(claims, 1)],
                                 classes=["v-" + c["verdict"].replace(" ", "-") for c in claims], num_cols=(0,)))
        for result, info in d["results"].items():
            rows = [r for r in doc["rows"] if r["paper"] == paper and r["result"] == result]
            figs = [f for f in d["figures"] if f["section"] == result]
            if not rows and not figs:
                continue
            state = ("not built yet" if info["status"] is None else
                     f"computation failed: {info['message']}" if info["status"] == "failed" else "computed")
            P += [f'<h3 id="{escape(paper)}-{escape(result)}">{escape(paper)} / {escape(result)}</h3>',
                  f"<p>Result <code>{escape(result)}</code>: {escape(state)}."
                  + (f" Summary: <code>{escape(info['summary'])}</code>." if info["summary"] else "") + "</p>"]
            if rows:
                P.append(html_table(ROW_HEADER, [row_cells(i, r) + [badge(r["status"])] for i, r in enumerate(rows, 1)],
                                     classes=[r["status"] for r in rows], num_cols=(0, 4, 5, 7, 8, 9)))
                P.append('<ul class="expl">' + "".join(f"<li>{escape(q)}, <b>{escape(w)}</b>: {escape(t)}</li>"
                                                        for q, w, t in notes_for(rows)) + "</ul>")
            for f in figs:
                cap = f"Figure <code>{escape(f['name'])}</code>: {escape(f['caption'])}"
                if f["exists"]:
                    data = base64.b64encode((root / f["png"]).read_bytes()).decode("ascii")
                    P.append(f'<figure><img alt="{escape(f["caption"] or f["name"])}" '
                             f'src="data:image/png;base64,{data}"><figcaption>{cap}</figcaption></figure>')
                else:
                    P.append(f'<div class="note">{cap}: not built yet (<code>{escape(f["png"])}</code> is '
                             f"missing).</div>")
        for sv in d.get("sections", []):  # declared by the paper (registry.report_sections)
            anchor = "-".join(sv["title"].lower().split())
            P += [f'<h4 id="{escape(paper)}-{escape(anchor)}">{escape(sv["title"])} ({escape(paper)})</h4>',
                  f"<p>{escape(sv['line'])}</p>"]
            if sv["body"]:
                P.append(html_table(sv["header"], sv["body"], classes=["failed" if f else "" for f in sv["failed"]],
                                    num_cols=tuple(sv.get("num_cols", ()))))
        P.append(f"<h4>Errata ({escape(paper)})</h4>")
        P.append(html_table(ERRATA_HEADER, errata_body(d["errata"])) if d["errata"] else "<p>None recorded.</p>")
        P.append(f"<h4>Choices the paper left open ({escape(paper)})</h4>")
        P.append(html_table(CHOICES_HEADER, choices_body(d["choices"]), num_cols=(1, 4)) if d["choices"]
                 else "<p>None recorded.</p>")
    P += ['<h2 id="provenance">Provenance</h2>',
          '<div class="prov">' + html_table(["", ""], prov_lines(doc["provenance"])) + "</div>",
          "</body></html>"]
    return "\n".join(P) + "\n"
