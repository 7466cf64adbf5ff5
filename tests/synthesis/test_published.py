"""data/synthesis/published.yaml loads and its rows hold on the hand-run summary."""
import json

import pytest

from replicate.check import check_entry, load_published


def test_published_rows(root):
    entries = load_published(root / "data" / "synthesis" / "published.yaml")
    assert {e["id"] for e in entries} >= {"certified", "nonincreasing", "cold_within_goal"}
    p = root / "results" / "synthesis" / "forbes2011_spr_h2" / "summary.json"
    if not p.is_file():
        pytest.skip("results/synthesis/forbes2011_spr_h2 not built (python -m replicate.synthesis)")
    v = json.loads(p.read_text())["values"]
    for e in entries:
        assert check_entry(e, v[e["key"]])["status"] == "reproduced", e["id"]
