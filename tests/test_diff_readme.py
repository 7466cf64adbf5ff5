"""README "Comparing runs", step by step, on a small change in a copy of the tree (issues 17 and 32).

Build the baseline in the workspace, then a variant as the named run ``seed7`` (the Monte
Carlo seed through ``--configfile``, and J3 in the copy's ``data/damaren2000/parameters.yaml``),
and run ``replicate diff . runs/seed7`` in the terminal, with ``--json`` and with ``--html
diff.html``. The terminal and the JSON open with the claims whose verdict changed and the rows
whose status changed, list the Monte Carlo figure whose bytes differ and summarize the fields;
the page shows the figure A beside B with its pixel difference, the summary values and logs
that moved, and both seeds. The copy's config sweeps four controllers on 20 plants (the ones
its published rows name) and builds only what the diff reads (the two results, the Monte
Carlo figure), so the test runs in a minute or two, not the default DAG's time.

"""
from __future__ import annotations

import importlib.util
import json
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "reliability"))
from reliability_support import copy_tree, env, run_snakemake  # noqa: E402

_spec = importlib.util.spec_from_file_location("diff_page", ROOT / "tests" / "browser" / "diff_page.py")
diff_page = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(diff_page)

pytestmark = pytest.mark.slow

#: what the diff reads: the two results and the Monte Carlo figure (the sweep reads damaren2000/fig4 and
#: forbes2012/margins systems.json, which the targets build)
TARGETS = ("results/damaren2000/model/summary.json", "results/robustness/montecarlo/summary.json",
           "figures/robustness/montecarlo.png")
#: the controllers data/robustness/published.yaml names
CONTROLLERS = ["damaren2000_pd", "damaren2000_adaptive", "forbes2012_h2", "forbes2012_hybrid"]
SEED_BEFORE, SEED_AFTER = 20001217, 7
NAME = "seed7"


def _section(html: str, sid: str, nxt: str | None) -> str:
    start = html.index(f'<h2 id="{sid}"')
    return html[start:html.index(f'<h2 id="{nxt}"')] if nxt else html[start:]


def _diff(tree: Path, *extra: str) -> subprocess.CompletedProcess:
    e = env()
    e["PYTHONPATH"] = str(tree / "src")
    return subprocess.run([sys.executable, "-m", "replicate", "diff", ".", f"runs/{NAME}", *extra],
                          cwd=tree, env=e, capture_output=True, text=True, timeout=600)


def _listing(*dirs: Path) -> dict:
    return {p.as_posix(): p.stat().st_mtime_ns for d in dirs for p in sorted(d.rglob("*"))}


def _variant(tree: Path) -> subprocess.CompletedProcess:
    """``snakemake --cores 2 --config run=seed7 --configfile workflow/config.yaml my-options.yaml``
    (the targets first: ``--configfile`` takes every path after it)."""
    overlay = ("--configfile", "workflow/config.yaml", "my-options.yaml")
    return run_snakemake(tree, *(f"runs/{NAME}/{t}" for t in TARGETS), "--config", f"run={NAME}", *overlay,
                         timeout=900)


def test_readme_comparing_runs(tmp_path):
    tree = copy_tree(tmp_path / "t", keep_figures=False)
    cfg_path = tree / "workflow" / "config.yaml"
    cfg = yaml.safe_load(cfg_path.read_text())
    cfg["options"]["robustness/montecarlo"] = {"n_samples": 20, "n_shards": 2, "seed": SEED_BEFORE,
                                               "controllers": CONTROLLERS}
    cfg_path.write_text(yaml.safe_dump(cfg, sort_keys=False))

    # the README's steps: the baseline, the variant as a named run
    r = run_snakemake(tree, *TARGETS, timeout=900)
    assert r.returncode == 0, r.stderr[-3000:]
    (tree / "my-options.yaml").write_text(yaml.safe_dump({"options": {"robustness/montecarlo": {"seed": SEED_AFTER}}}))
    params = tree / "data" / "damaren2000" / "parameters.yaml"
    text = params.read_text()
    assert diff_page.J3_PUBLISHED in text
    params.write_text(text.replace(diff_page.J3_PUBLISHED, diff_page.J3_CHANGED, 1))
    before = _listing(tree / "results", tree / "figures")
    r = _variant(tree)
    assert r.returncode == 0, r.stderr[-3000:]
    assert _listing(tree / "results", tree / "figures") == before  # the baseline is as it was
    run = tree / "runs" / NAME
    mc = [json.loads((d / "results/robustness/montecarlo/summary.json").read_text()) for d in (tree, run)]
    assert [s["provenance"]["options"]["seed"] for s in mc] == [SEED_BEFORE, SEED_AFTER]  # the overlay reached the job

    # python -m replicate diff . runs/seed7: metrics first, then figures, then the fields
    p = _diff(tree)
    assert p.returncode == 1, p.stderr
    lines = p.stdout.splitlines()
    assert lines[0].startswith("claims whose verdict changed: ") and not lines[0].endswith(": 0 of 0")
    claims = lines[:lines.index(next(ln for ln in lines if ln.startswith("rows whose status changed: ")))]
    assert any(ln.split()[:1] == ["damaren2000/passive_below_mu_star"] for ln in claims)
    heads = [next(i for i, ln in enumerate(lines) if ln.startswith(h)) for h in (
        "claims whose verdict changed", "rows whose status changed", "rows that moved beyond their tolerance",
        "rows and verdicts of A: computed from its summaries", "figures whose bytes differ: 1 of 1",
        "fields that differ: ")]
    assert heads == sorted(heads)
    status = lines[heads[1]:heads[2]]
    assert any(ln.split()[:1] == ["damaren2000/mu_star_nominal"] for ln in status)
    assert lines[heads[4] + 3].split()[0] == "robustness/montecarlo.png"
    assert len(lines) - heads[5] <= 32  # the fields: at most a screenful
    assert lines[-1].startswith("DIFFERENT: ") and "1 figure" in lines[-1]

    doc = json.loads(_diff(tree, "--json").stdout)
    assert "damaren2000/passive_below_mu_star" in [c["key"] for c in doc["claims"]]
    assert "damaren2000/mu_star_nominal" in [r["key"] for r in doc["rows"] if r["change"] == "status"]
    assert [f["file"] for f in doc["figures"]] == ["robustness/montecarlo.png"]
    moved = sorted(k for k, v in mc[1]["values"].items() if isinstance(v, float) and v != mc[0]["values"].get(k))
    fields = {f["field"] for f in doc["fields"] if f["file"] == "robustness/montecarlo/summary.json" and not f["equal"]}
    assert moved and set(moved) <= fields

    # --html diff.html: the same terminal output, and the page
    p = _diff(tree, "--html", "diff.html")
    assert p.returncode == 1, p.stderr
    assert p.stdout == _diff(tree).stdout
    assert _listing(tree / "results", tree / "figures") == before
    html = (tree / "diff.html").read_text()
    verdicts = _section(html, "verdicts", "status")
    assert "damaren2000/passive_below_mu_star" in verdicts and "not reproduced" in verdicts
    assert "computed from its summaries" in verdicts  # neither run has a report.json: the targets build none
    assert "damaren2000/mu_star_nominal" in _section(html, "status", "figures")
    figures = _section(html, "figures", "summary")
    assert 'id="figure-robustness/montecarlo.png"' in figures and figures.count("<img") == 3  # A, B, difference
    summary = _section(html, "summary", "series")
    assert ">damaren2000/model</h3>" in summary and ">robustness/montecarlo</h3>" in summary
    assert all(f"<td>{k}</td>" in summary for k in moved)
    series = _section(html, "series", "provenance")
    assert "robustness/montecarlo/samples.mcap" in series and "damaren2000/model/rigid_step.mcap" in series
    prov = _section(html, "provenance", None)
    assert f"&quot;seed&quot;: {SEED_BEFORE}" in prov and f"&quot;seed&quot;: {SEED_AFTER}" in prov
