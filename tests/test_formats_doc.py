"""docs/formats.md documents every file format the project reads or writes (issue 32,
item 7): each data file of every paper, each workflow file and schema, and each kind of
output is named there with a section of its own, and every link inside it resolves."""
from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DOC = (ROOT / "docs" / "formats.md").read_text()


def _headings():
    return [h.strip() for h in re.findall(r"^#+ (.*)$", DOC, re.M)]


def test_every_data_file_has_its_section():
    names = {f.name for f in (ROOT / "data").glob("*/*") if f.is_file()}
    assert names, "no data files found"
    heads = _headings()
    missing = sorted(n for n in names if not any(n in h for h in heads))
    assert not missing, f"data files without a section in docs/formats.md: {missing}"


def test_every_workflow_file_and_schema_is_named():
    files = [f.name for f in (ROOT / "workflow").glob("*.yaml")]
    files += [f"workflow/schemas/{f.name}" for f in (ROOT / "workflow" / "schemas").iterdir()]
    missing = [f for f in files if f not in DOC]
    assert not missing, f"not named in docs/formats.md: {missing}"
    for f in (ROOT / "workflow").glob("*.yaml"):
        assert f"### {f.name}" in DOC, f"{f.name} has no section of its own"


def test_every_output_kind_has_its_section():
    heads = _headings()
    for h in ("summary.json", "check.json", "systems.json", "MCAP logs", "Shards", "report.json",
              "report.md and report.html", "Figures and marks", "The validation stamp"):
        assert h in heads, f"docs/formats.md has no section '{h}'"


def test_links_inside_the_doc_resolve():
    slugs = {re.sub(r"[^\w\- ]", "", h.lower()).replace(" ", "-") for h in _headings()}
    broken = sorted(set(re.findall(r"\]\(#([^)]+)\)", DOC)) - slugs)
    assert not broken, f"links to no heading: {broken}"
