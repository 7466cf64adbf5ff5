"""Issue 31 on Forbes & Damaren 2011 (replicate.forbes2011.counterfactual): the engine finds Table
3's width slip as one changed digit for the second moment and the link mass together, finds no
printed payload or mu that makes the mu-tip map passive, and reads the printed decoupled J2
against its output patterns."""
import json
import math
from pathlib import Path

import pytest

from replicate.check import load_published
from replicate.params import ParameterError, paper_path, printed_of
from replicate.runtime.counterfactual import Parameter, analyse, search_row

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "data" / "forbes2011"


def _rows():
    return [r for r in load_published(DATA / "published.yaml") if r["kind"] != "design input"]


def _parameter():
    docs = {}

    def parameter(path):
        doc, inner, _ = paper_path(DATA, path, docs)
        p = printed_of(doc, inner)
        return Parameter(path, p["value"], p["printed"], p["printed_unit"], p["factor"], p["power"])

    return parameter


@pytest.fixture(scope="module")
def model_search():
    from replicate.forbes2011.counterfactual import twolink_model
    from replicate.runtime.counterfactual import statuses_today

    rows = _rows()
    ev = twolink_model(DATA, {})
    statuses = statuses_today(rows, {"twolink_model": dict(ev({}).items())})
    findings = [{"id": "table3_width", "kind": "paper inconsistency"},
                {"id": "passivity_large_payload", "kind": "paper inconsistency"}]
    return analyse(findings, rows, statuses, {"twolink_model": ev}, _parameter())["findings"], statuses


def test_table3_width_is_one_digit(model_search):
    """I = h w^3/12 and m = rho L h w with the printed w = 4 mm miss the printed I and m; the
    best single change of either row is w 4 -> 5 mm, one digit, and it brings the other row
    along (also_moves: reproduced) while breaking none."""
    res, statuses = model_search
    assert statuses["twolink_I_from_printed_w"] == "deviation" and statuses["twolink_m_from_printed_w"] == "deviation"
    entries = {e["row"]: e for e in res["table3_width"]["rows"]}
    for row, other in (("twolink_I_from_printed_w", "twolink_m_from_printed_w"),
                       ("twolink_m_from_printed_w", "twolink_I_from_printed_w")):
        best = entries[row]["candidates"][0]
        assert best["parameter"] == "twolink.table3.w" and best["plausible"]
        assert best["pattern"]["kind"] == "one digit changed" and best["pattern"]["meant"] == "5"
        assert math.isclose(best["needed"], 0.005, rel_tol=1e-4)
        moved = {m["row"]: m["status"] for m in best["also_moves"]}
        assert moved == {other: "reproduced"}
        # the height would need a factor no pattern gives, and breaks the w = 5 mm rows
        h = next(c for c in entries[row]["candidates"] if c["parameter"] == "twolink.table3.h")
        assert h["pattern"] is None and not h["plausible"] and "twolink_I_consistent" in h["breaks"]


def test_w_relation_is_the_cube_root(model_search):
    """The needed width of the I row is (12 I / h)^(1/3), the result's w_from_printed_I."""
    res, _ = model_search
    best = res["table3_width"]["rows"][0]["candidates"][0]
    assert math.isclose(best["needed"], (12 * 5.2083e-10 / 0.05) ** (1 / 3), rel_tol=1e-4)


def test_no_printed_payload_makes_the_map_passive(model_search):
    """The residue ratio stays negative over +-2 decades of every printed payload and mu; mu
    and the payload masses approach zero only toward an edge (outside the range)."""
    res, _ = model_search
    (entry,) = res["passivity_large_payload"]["rows"]
    by = {c["parameter"]: c for c in entry["candidates"]}
    assert not any(c["status"] == "agrees" for c in by.values())
    assert by["twolink.manoeuvre.mu"]["status"] == "outside the range" and by["twolink.manoeuvre.mu"]["side"] == "below"
    assert by["twolink.table3.m_tip2"]["status"] == "outside the range" and by["twolink.table3.m_tip2"]["side"] == "above"
    assert entry["best_pair"] is None


def test_decoupled_J2_output_patterns():
    """The printed decoupled J2 read through its output's scaling patterns against our design's
    J2 (the summary of twolink_decoupled at the printed inputs): none within the 3 %; the
    nearest is the J2-squared reading (sqrt 5538.3361 = 74.42), 10 % below our 81.9. The
    inputs (a redesign per evaluation) are not searched by default."""
    from replicate.forbes2011.counterfactual import twolink_decoupled

    J2 = 81.878
    needs = {"twolink_decoupled": {"J2": J2, "J2_squared": J2 ** 2},
             "twolink_ordering": {"decoupled_damping_corner": 1.78}}
    rows = _rows()
    row = next(r for r in rows if r["id"] == "twolink_decoupled_J2")
    res = analyse([{"id": "decoupled_J2_unexplained", "kind": "unstated choice"}], rows,
                  {"twolink_decoupled_J2": "deviation"}, {"twolink_decoupled": twolink_decoupled(DATA, needs)},
                  _parameter())
    (entry,) = res["findings"]["decoupled_J2_unexplained"]["rows"]
    assert entry["candidates"] == [] and entry["inputs_not_searched"]["parameters"] == row["counterfactual"]["parameters"]
    near = entry["output_nearest"]
    assert near["kind"] == "squared vs unsquared" and not near["matches"]
    assert math.isclose(near["value"], math.sqrt(5538.3361), rel_tol=1e-12)
    assert math.isclose(near["ratio"], J2 / math.sqrt(5538.3361), rel_tol=1e-12)
    assert "no typographic pattern" in entry["sentence"] and "inputs not searched" in entry["sentence"]
    # a planted printing slip is found: a J2 printed a hundred times too large
    planted = dict(row, value=100 * J2, printed=f"{100 * J2:.4f}")
    found = search_row(planted, [], {"twolink_decoupled": twolink_decoupled(DATA, needs)}, rows, {}, pairs=False)
    (out,) = found["candidates"]
    assert out["parameter"] == "output:twolink_decoupled_J2" and out["pattern"]["kind"] == "decimal point moved"


def test_evaluation_agrees_with_the_result():
    """The twolink_model evaluation at the printed inputs gives the numbers the result computes."""
    import numpy as np

    from replicate.forbes2011.counterfactual import twolink_model
    from replicate.forbes2011.results import twolink_model as res

    got = twolink_model(DATA, {})({})
    want = json.loads(json.dumps(res.compute({}, DATA).values, default=float))
    for k, a in got.items():
        np.testing.assert_allclose(np.array(a, dtype=float), np.array(want[k], dtype=float), rtol=1e-12, atol=0,
                                   err_msg=k)


def test_decoupled_redesign_matches_at_the_printed_inputs():
    """Without summaries the decoupled evaluation redesigns: at the printed inputs it is the
    result's J2 (the same optimizer from the same start)."""
    from replicate.forbes2011.counterfactual import twolink_decoupled
    from replicate.forbes2011.results.twolink_decoupled import optimize
    from replicate.forbes2011.twolink import evaluation

    got = twolink_decoupled(DATA, {})({})
    assert math.isclose(got["J2"], optimize(evaluation.setup(DATA, {})).J2, rel_tol=1e-12)


def test_twolink_paths_resolve_and_bad_ones_are_one_line():
    doc, inner, f = paper_path(DATA, "twolink.table3.w")
    assert inner == "table3.w" and f.name == "twolink.yaml"
    assert printed_of(doc, inner)["printed"] == "4" and printed_of(doc, inner)["factor"] == 1e-3
    assert paper_path(DATA, "link.w")[2].name == "parameters.yaml"
    with pytest.raises(ParameterError, match="no_such") as e:
        doc, inner, f = paper_path(DATA, "twolink.table3.no_such")
        from replicate.params import resolve_path

        resolve_path(doc, inner, str(f))
    assert "\n" not in str(e.value)
    from replicate.forbes2011.counterfactual import apply
    from replicate.forbes2011.twolink.params import load

    with pytest.raises(ValueError, match="no override"):
        apply(load(DATA), {"twolink.weights.q_p": 1.0})
