"""README "Comparing runs", step by step, on a small change in a copy of the tree (issue 17, item 4).

The workspace is the baseline; change J3 in a copy of ``data/damaren2000/parameters.yaml``
and build the variant, with the Monte Carlo seed changed through ``--configfile``, as the named
run ``seed7`` (``--config run=seed7``; only the two Snakemake targets, under ``runs/seed7/``),
run ``replicate diff results runs/seed7/results --html diff.html``: the page lists the claims
whose verdict changed, the rows, the summary values and logs that moved, and both seeds. The copy's config sweeps four controllers on 20 plants (the
ones its published rows name), so the test runs in a minute, not the default DAG's time.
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

TARGETS = ("results/damaren2000/model/summary.json", "results/robustness/montecarlo/summary.json")
VARIANT = tuple(f"runs/seed7/{t}" for t in TARGETS)  # the same targets in the named run
#: the controllers data/robustness/published.yaml names (the sweep reads damaren2000/fig4 and forbes2012/margins systems.json, which the targets build)
CONTROLLERS = ["damaren2000_pd", "damaren2000_adaptive", "forbes2012_h2", "forbes2012_hybrid"]
SEED_BEFORE, SEED_AFTER = 20001217, 7


def _section(html: str, sid: str, nxt: str | None) -> str:
    start = html.index(f'<h2 id="{sid}"')
    return html[start:html.index(f'<h2 id="{nxt}"')] if nxt else html[start:]


def _diff(tree: Path, *extra: str) -> subprocess.CompletedProcess:
    e = env()
    e["PYTHONPATH"] = str(tree / "src")
    return subprocess.run([sys.executable, "-m", "replicate", "diff", "results", "runs/seed7/results", *extra],
                          cwd=tree, env=e, capture_output=True, text=True, timeout=600)


def _listing(d: Path) -> dict:
    return {p.relative_to(d).as_posix(): p.stat().st_mtime_ns for p in sorted(d.rglob("*"))}


def test_readme_comparing_runs(tmp_path):
    tree = copy_tree(tmp_path / "t", keep_figures=False)
    cfg_path = tree / "workflow" / "config.yaml"
    cfg = yaml.safe_load(cfg_path.read_text())
    cfg["options"]["robustness/montecarlo"] = {"n_samples": 20, "n_shards": 2, "seed": SEED_BEFORE,
                                               "controllers": CONTROLLERS}
    cfg_path.write_text(yaml.safe_dump(cfg, sort_keys=False))
    r = run_snakemake(tree, *TARGETS)
    assert r.returncode == 0, r.stderr[-3000:]

    # the README's steps: the baseline is the workspace (built above), the variant the named run seed7
    (tree / "my-options.yaml").write_text(yaml.safe_dump({"options": {"robustness/montecarlo": {"seed": SEED_AFTER}}}))
    params = tree / "data" / "damaren2000" / "parameters.yaml"
    text = params.read_text()
    assert diff_page.J3_PUBLISHED in text
    params.write_text(text.replace(diff_page.J3_PUBLISHED, diff_page.J3_CHANGED, 1))
    # only the two targets (first: --configfile takes every path after it)
    before = _listing(tree / "results")
    r = run_snakemake(tree, *VARIANT, "--config", "run=seed7", "--configfile", "workflow/config.yaml", "my-options.yaml")
    assert r.returncode == 0, r.stderr[-3000:]
    assert _listing(tree / "results") == before  # the variant left the baseline as it was
    mc = [json.loads((tree / d / "robustness/montecarlo/summary.json").read_text())
          for d in ("results", "runs/seed7/results")]
    assert [s["provenance"]["options"]["seed"] for s in mc] == [SEED_BEFORE, SEED_AFTER]  # the overlay reached the job
    p = _diff(tree, "--html", "diff.html")
    assert p.returncode == 1, p.stderr
    assert p.stdout == _diff(tree).stdout  # the terminal output is the diff's own
    assert _listing(tree / "results") == before

    html = (tree / "diff.html").read_text()
    verdicts = _section(html, "verdicts", "status")
    assert "damaren2000/passive_below_mu_star" in verdicts and "not reproduced" in verdicts
    assert "computed from its summaries" in verdicts  # neither tree has a report.json: the targets build none
    assert "damaren2000/mu_star_nominal" in _section(html, "status", "summary")
    summary = _section(html, "summary", "series")
    assert ">damaren2000/model</h3>" in summary and ">robustness/montecarlo</h3>" in summary
    moved = sorted(k for k, v in mc[1]["values"].items() if isinstance(v, float) and v != mc[0]["values"].get(k))
    assert moved and all(f"<td>{k}</td>" in summary for k in moved)
    series = _section(html, "series", "provenance")
    assert "robustness/montecarlo/samples.mcap" in series and "damaren2000/model/rigid_step.mcap" in series
    prov = _section(html, "provenance", None)
    assert f"&quot;seed&quot;: {SEED_BEFORE}" in prov and f"&quot;seed&quot;: {SEED_AFTER}" in prov
