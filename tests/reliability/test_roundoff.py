"""Round-off robustness (issue 23, item 3): the decisions the pipeline takes on computed
numbers must not depend on the last bits of those numbers.

Two BLAS kernels (OpenBLAS Haswell and SkylakeX) differ by one ulp in the model matrices; CI
must not change the kernel (the machines set ``OPENBLAS_CORETYPE`` where older OpenBLAS
builds compute wrong results), so this test makes the same kind of difference itself: it
rebuilds Forbes 2011 (single and two link) and the synthesis in three fresh copies of the
tree, one as committed and two with the plants' stiffness E and payload mass perturbed by
+1e-12 and -1e-12 relative (M and K then differ by ~1e-12, a thousand times a kernel's ulp),
and requires, between the unperturbed copy and each perturbed one:

* every decision in :data:`DECISIONS` identical (the winning candidate of each warm-start
  chain and full-order search, the "no improvement" flags, the escape test, the strict
  decreases and the exact non-increasing / not-worse / certified constructions);
* every published row's status identical (``report.json`` rows; not the 'design input'
  rows, which echo the perturbed inputs themselves at zero tolerance);
* every claim's verdict identical.

Numbers themselves may move at round-off level; only what is decided from them is compared.
"""
from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml

import reliability_support as rs

pytestmark = pytest.mark.slow

#: relative perturbation of the plants (both signs)
DELTA = 1e-12
#: (data file, section, keys) perturbed by (1 + sign DELTA)
PERTURBED = (("forbes2011/parameters.yaml", "link", ("E", "m_tip")),
             ("forbes2011/twolink.yaml", "table3", ("E", "m_tip2")))

#: every decision on a computed number that issue 23 lists, as (paper/result, path in values)
DECISIONS = (
    ("forbes2011/table2", "optimized_start"),              # the winner of each order (core.decide.select)
    ("forbes2011/table2", "no_improvement"),               # the stall, as the padded h_n = 0 design
    ("forbes2011/table2", "J2_nonincreasing"),             # exact, by the padded reference
    ("forbes2011/table2", "optimized_not_worse_than_published"),
    ("forbes2011/full_order", "winning_start"),            # full-order search's winner (families._best_of)
    ("forbes2011/ritz_escape", "escape_lowers"),           # band J2_BAND, was 1e-6
    ("forbes2011/ritz_escape", "strictly_decreasing_with_escape"),
    ("forbes2011/ordering", "ritz_strictly_decreasing"),
    ("forbes2011/ordering", "full_order_le_third_order"),  # exact, by the embedded reference
    ("forbes2011/full_order", "eq7_best_start_by_family"),  # the better eq. (7) start (core.decide.select)
    ("forbes2011/full_order", "eq7_below_third_by_family"),  # issue 29 item 3 (rows: resolution, J2_BAND)
    ("forbes2011/ordering", "eq7_below_third_order"),
    ("forbes2011/twolink_model", "residue_rank_one_identity"),  # issue 29 item 4: IDENTITY_TOL
    ("forbes2011/twolink_model", "residue_worst_theta_decreases"),  # ANGLE_BAND (core.decide.improves)
    ("forbes2011/twolink_model", "residue_rate_consistent"),  # RATE_FACTOR
    ("forbes2011/twolink_model", "residue_limit_passive"),  # LIMIT_BAND
    ("forbes2011/twolink_model", "residue_pencil_limit_consistent"),
    ("forbes2011/table4", "optimized_start"),              # the winner of each order, incl. the padded start
    ("forbes2011/table4", "J2_optimized_nonincreasing"),
    ("forbes2011/table4", "J2_optimized_chain_nonincreasing"),
    ("forbes2011/table4", "J2_optimized_le_at_published"),
    ("forbes2011/twolink_ordering", "ritz_strictly_decreasing"),
    ("forbes2011/twolink_ordering", "ritz_chain_strictly_decreasing"),
    ("synthesis/forbes2011_spr_h2", "certified"),          # KYP threshold relative to the design's margin
    ("synthesis/forbes2011_spr_h2", "warm_design"),        # the warm start is a candidate
    ("synthesis/forbes2011_spr_h2", "warm_le_best_nlp"),
)


def perturb(tree: Path, sign: int) -> None:
    """Scale the :data:`PERTURBED` parameters of ``tree/data`` by ``1 + sign * DELTA``."""
    for rel, section, keys in PERTURBED:
        p = tree / "data" / rel
        d = yaml.safe_load(p.read_text())
        for k in keys:
            d[section][k]["value"] = float(d[section][k]["value"]) * (1.0 + sign * DELTA)
        p.write_text(yaml.safe_dump(d, sort_keys=False))


def build(tmp: Path, name: str, sign: int) -> dict:
    """A fresh copy of the tree with papers forbes2011 and synthesis, perturbed by ``sign``,
    built; returns its report and the summaries' values."""
    tree = rs.copy_tree(tmp / name, keep_figures=False)
    cfg = tree / "workflow" / "config.yaml"
    c = yaml.safe_load(cfg.read_text())
    c["papers"] = ["forbes2011", "synthesis"]
    cfg.write_text(yaml.safe_dump(c, sort_keys=False))
    if sign:
        perturb(tree, sign)
    r = rs.run_snakemake(tree, timeout=900)
    assert r.returncode == 0, f"{name}: snakemake failed\n{r.stderr[-3000:]}"
    report = json.loads((tree / "results" / "report.json").read_text())
    values = {}
    for paper_result, _ in DECISIONS:
        s = json.loads((tree / "results" / paper_result / "summary.json").read_text())
        values[paper_result] = s["values"]
    return {"report": report, "values": values}


@pytest.fixture(scope="module")
def builds(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("roundoff")
    return {sign: build(tmp, f"tree{sign:+d}", sign) for sign in (0, 1, -1)}


def _decisions(b):
    return {f"{pr}:{key}": b["values"][pr].get(key, "<missing>") for pr, key in DECISIONS}


def test_perturbation_reaches_the_model(tmp_path):
    """The perturbed copy really differs: its data file carries the scaled values."""
    tree = rs.copy_tree(tmp_path / "t", keep_figures=False)
    before = yaml.safe_load((tree / "data/forbes2011/parameters.yaml").read_text())["link"]["E"]["value"]
    perturb(tree, 1)
    after = yaml.safe_load((tree / "data/forbes2011/parameters.yaml").read_text())["link"]["E"]["value"]
    assert after != before and after == pytest.approx(before * (1 + DELTA), rel=1e-15)


@pytest.mark.parametrize("sign", [1, -1])
def test_decisions_unchanged(builds, sign):
    base, other = _decisions(builds[0]), _decisions(builds[sign])
    assert all(v != "<missing>" for v in base.values()), {k: v for k, v in base.items() if v == "<missing>"}
    changed = {k: (base[k], other[k]) for k in base if base[k] != other[k]}
    assert not changed, f"decisions changed under a {sign * DELTA:+g} relative perturbation: {changed}"


@pytest.mark.parametrize("sign", [1, -1])
def test_row_statuses_unchanged(builds, sign):
    def statuses(b):
        # 'design input' rows echo the inputs at zero tolerance: the perturbed E and payload
        # masses are meant to differ from the printed values, so those rows are left out
        return {(r["paper"], r["id"]): r["status"] for r in b["report"]["rows"] if r["kind"] != "design input"}

    base, other = statuses(builds[0]), statuses(builds[sign])
    assert base.keys() == other.keys()
    changed = {k: (base[k], other[k]) for k in base if base[k] != other[k]}
    assert not changed, f"row statuses changed under a {sign * DELTA:+g} relative perturbation: {changed}"
    assert not [k for k, s in base.items() if s == "failed"], "a row failed in the unperturbed build"


@pytest.mark.parametrize("sign", [1, -1])
def test_claim_verdicts_unchanged(builds, sign):
    def verdicts(b):
        return {(c.get("paper"), c["id"]): c["verdict"] for c in b["report"]["claims"]}

    base, other = verdicts(builds[0]), verdicts(builds[sign])
    changed = {k: (base[k], other.get(k)) for k in base if base[k] != other.get(k)}
    assert not changed, f"claim verdicts changed under a {sign * DELTA:+g} relative perturbation: {changed}"
