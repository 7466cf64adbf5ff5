"""The replication report: every published number, reproduced or not, in one place.

A model and its views. :mod:`.model` builds the document (``results/report.json``,
validated against ``workflow/schemas/report.schema.json``) from the registry, each paper's
verdict files (:mod:`replicate.paperdata`) and the results; :mod:`.terminal` (the status
table of ``python -m replicate report``), :mod:`.markdown` (``results/report.md``, figures as
relative links) and :mod:`.html` (``results/report.html``, one self-contained file) render
it, with the shared formatting kit :mod:`.kit`; :mod:`.query` selects what the filters and
``--why`` ask for. ``--json`` prints the document (narrowed by the filters); ``--check``
exits 1 when any row is ``failed`` (``deviation``, ``missing`` and ``unresolved`` do not gate); ``--build``
writes the files. A paper adds a section of its own through a hook it declares
(``PAPER.report_sections`` of its package, :func:`replicate.registry.report_sections`).
"""
from __future__ import annotations

import json
import sys
from pathlib import Path

from replicate.errors import InputError
from replicate.paperdata import erratum_test_problem, load_errata
from replicate.report.html import render_html
from replicate.report.kit import fmt_value
from replicate.report.markdown import render_markdown
from replicate.report.model import (SCHEMA, ReportError, announce_failures, collect, failure_line, headline_counts,
                                    headline_line, headline_lines, load_choices, validate)
from replicate.report.terminal import format_status_table

__all__ = ["ReportError", "SCHEMA", "collect", "build", "validate", "render_markdown", "render_html",
           "format_status_table", "headline_counts", "headline_line", "headline_lines", "failure_line",
           "announce_failures", "load_errata", "erratum_test_problem", "load_choices", "fmt_value", "main"]


def build(root, out_dir=None, papers=None, run=None) -> dict:
    """Collect, validate and write ``report.{json,md,html}`` into ``out_dir`` (default
    ``<run>/results``); returns the document. ``run``: the run directory whose ``results/``
    and ``figures/`` are reported (default ``root``, the workspace; ``root/runs/<name>``)."""
    from replicate.io.atomic import atomic_write_bytes
    from replicate.io.tables import write_json

    root = Path(root)
    run = Path(run) if run is not None else root
    out_dir = Path(out_dir) if out_dir is not None else run / "results"
    doc = collect(root, papers, run=run)
    validate(doc)
    out_dir.mkdir(parents=True, exist_ok=True)
    write_json(out_dir / "report.json", doc)
    atomic_write_bytes(out_dir / "report.md", render_markdown(doc, out_dir, root).encode())
    atomic_write_bytes(out_dir / "report.html", render_html(doc, root).encode())
    return doc


def main(args, root) -> int:
    """``python -m replicate report [--build] [--json] [--check] [--paper P] [--kind K] [--status S] [--claims]
    [--why PAPER/ROW] [--into RUN]``: the filters narrow the table and ``--json`` alike
    (:func:`.query.select`); ``--why`` prints one row in full (:func:`.terminal.format_why`), an
    unknown row being one line and exit 2. On a terminal the table fits its width
    (:func:`.kit.output_width`). ``--into`` names the run (the workspace, or ``runs/<name>``)."""
    from replicate.io.tables import jsonable
    from replicate.project import run_root
    from replicate.report.kit import output_width
    from replicate.report.query import find_row, row_detail, select
    from replicate.report.terminal import format_why

    filters = {"papers": getattr(args, "paper", None), "kinds": getattr(args, "kind", None),
               "statuses": getattr(args, "status", None), "claims": getattr(args, "claims", False)}
    try:
        run = run_root(getattr(args, "into", None), root)  # the workspace, or runs/<name>
        doc = build(root, run=run) if args.build else collect(root, run=run)
        detail = row_detail(doc, find_row(doc, args.why)) if getattr(args, "why", None) else None
    except InputError as exc:  # ReportError, PublishedError, ClaimsError, DataError, SummaryError, ParameterError
        print(f"replicate: error: {exc}", file=sys.stderr)
        return 2
    if detail is not None and args.json:
        print(json.dumps(jsonable(detail), indent=2, sort_keys=True, allow_nan=False))
    elif detail is not None:
        print(format_why(detail, output_width()))
    elif args.json:
        print(json.dumps(jsonable(select(doc, **filters)), indent=2, sort_keys=True, allow_nan=False))
    else:
        print(format_status_table(doc, **filters, width=output_width()))
    if args.build:
        print(f"wrote {run / 'results'}/report.{{json,md,html}}", file=sys.stderr)
    failure = failure_line(doc)
    if args.check and failure:
        print(f"replicate: report --check: {failure}", file=sys.stderr)
        return 1
    return 0
