"""Errata of the two-link part (data/forbes2011/errata.yaml)."""
import pytest

from replicate.params import load_yaml

from pathlib import Path

DATA = Path(__file__).resolve().parents[3] / "data" / "forbes2011"


def test_table3_width_printed_fails(TP):
    t = TP.table3
    rho = TP.choices.density
    # printed w = 4 mm: neither I nor m agrees
    assert t.h * t.w**3 / 12 == pytest.approx(2.6667e-10, rel=1e-4)
    assert t.h * t.w**3 / 12 != pytest.approx(t.I, rel=0.1)
    assert rho * t.L * t.h * t.w != pytest.approx(t.m_link, rel=0.1)
    # w = 5 mm: both agree
    assert t.h * 0.005**3 / 12 == pytest.approx(t.I, rel=1e-4)
    assert rho * t.L * t.h * 0.005 == pytest.approx(t.m_link, rel=1e-9)


def test_errata_file_lists_the_two_link_errata():
    doc = load_yaml(DATA / "errata.yaml")["errata"]
    ids = {e["id"] for e in doc}
    assert {"table3_second_moment", "marquez_damaren_n1_symbol", "two_orders_of_magnitude"} <= ids
    for e in doc:
        assert {"id", "source", "printed", "right", "evidence"} <= set(e)
