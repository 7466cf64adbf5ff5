"""data/synthesis/published.yaml loads and its rows hold on the built summary
(results/synthesis/forbes2011_spr_h2, which reads the built Forbes 2011 designs): the shared
harness's per-row tests (replicate.testing) on ``built_values``, skipped while it is not built."""
from replicate.testing import Published

PUBLISHED = Published("synthesis")


def test_published_rows():
    assert {e["id"] for e in PUBLISHED.entries} >= {"certified", "nonincreasing", "cold_within_goal"}
    assert {e["result"] for e in PUBLISHED.entries} == {"forbes2011_spr_h2"}


test_published_number = PUBLISHED.number_test("built_values")
