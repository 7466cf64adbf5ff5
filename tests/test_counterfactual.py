"""The counterfactual engine (issue 31, replicate.runtime.counterfactual) on a synthetic paper
with planted typos, and the validation of its declarations."""
import math

import pytest

from replicate.check import PublishedError, load_published
from replicate.params import ParameterError, check_printed, printed_of
from replicate.runtime.counterfactual import Parameter, analyse, typo_variants

#: the synthetic paper's parameters.yaml: each printed value is what the paper prints
DOC = {
    "plant": {
        "k": {"value": 2.54, "unit": "N/m", "printed": "2.54", "printed_unit": "N/m", "source": "Table 1"},
        "m": {"value": 1.0, "unit": "kg", "printed": "1.0", "printed_unit": "kg", "source": "Table 1"},
        "J": {"value": 6.4e-2, "unit": "kg m^2", "printed": "6.4e-2", "printed_unit": "kg m^2", "source": "Sec. 2"},
        "M": {"value": 0.25, "unit": "kg", "printed": "250", "printed_unit": "g", "source": "Sec. 2"},
        "c": {"value": 2.0, "unit": "", "printed": "2", "printed_unit": "", "source": "Sec. 2"},
    },
}
#: the truth the paper computed its outputs with: k = 2.45 (printed 2.54: two digits swapped),
#: J = 6.4e-3 (printed 6.4e-2: the decimal point), M = 250 kg (printed 250 g: a unit slip)
TRUE = {"plant.k": 2.45, "plant.J": 6.4e-3, "plant.M": 250.0}


def evaluate(overrides):
    v = {p: overrides.get(p, DOC[p.split(".")[0]][p.split(".")[1]]["value"]) for p in
         ("plant.k", "plant.m", "plant.J", "plant.M", "plant.c")}
    return {"y": 3.0 * v["plant.k"] * v["plant.m"], "w": v["plant.c"] / v["plant.J"], "F": 9.81 * v["plant.M"],
            "z": v["plant.c"] * v["plant.m"], "q": v["plant.c"] ** 2 * v["plant.m"]}


def row(id_, key, value, tol, finding, params, **kw):
    return {"id": id_, "result": "res", "key": key, "quantity": key, "value": value, "printed": repr(value),
            "source": "synthetic", "kind": "prediction", "reason": "half a unit", "tolerance": {"abs": tol, "rel": 0},
            "tolerance_rule": "half-unit", "finding": finding, "deviation": "planted",
            "counterfactual": {"parameters": params}, **kw}


def parameter(path):
    p = printed_of(DOC, path)
    return Parameter(path, p["value"], p["printed"], p["printed_unit"], p["factor"], p["power"])


TRUTH = {k: v for k, v in evaluate(TRUE).items()}
ROWS = [
    row("y_row", "y", round(TRUTH["y"], 2), 0.005, "swap", ["plant.m", "plant.k"]),
    row("w_row", "w", round(TRUTH["w"], 2), 0.005, "decimal", ["plant.c", "plant.J"]),
    row("F_row", "F", round(TRUTH["F"], 1), 0.05, "slip", ["plant.M", "plant.c"]),
    row("z_row", "z", 2.0, 0.005, "consistent", ["plant.m"], deviation=""),
    row("q_row", "q", 5.0e6, 500.0, "far", ["plant.m"]),
]
FINDINGS = [{"id": f, "kind": "paper inconsistency"} for f in ("swap", "decimal", "slip", "consistent", "far")]


@pytest.fixture(scope="module")
def result():
    statuses = {r["id"]: ("reproduced" if r["id"] == "z_row" else "deviation") for r in ROWS}
    statuses["z_row"] = "deviation"  # searched anyway: a consistent row needs no change
    return analyse(FINDINGS, ROWS, statuses, {"res": evaluate}, parameter)["findings"]


def best(result, fid):
    return result[fid]["rows"][0]["candidates"][0]


def test_digit_swap_ranked_first(result):
    b = best(result, "swap")
    assert b["parameter"] == "plant.k" and b["pattern"]["kind"] == "adjacent digits swapped"
    assert b["pattern"]["meant"] == "2.45" and b["plausible"]
    assert math.isclose(b["needed"], 2.45, rel_tol=1e-3)


def test_power_of_ten_ranked_first(result):
    b = best(result, "decimal")
    assert b["parameter"] == "plant.J" and b["pattern"]["kind"] == "decimal point moved"
    assert math.isclose(b["pattern"]["value"], 6.4e-3, rel_tol=1e-12)


def test_unit_slip_found_beyond_the_range(result):
    b = best(result, "slip")
    assert b["parameter"] == "plant.M" and b["pattern"]["kind"] == "unit slip g/kg"
    assert math.isclose(b["needed"], 250.0, rel_tol=1e-9) and b["found_by_pattern"]


def test_consistent_row_needs_no_change(result):
    b = best(result, "consistent")
    assert b["status"] == "agrees as printed" and b["rel_change"] == 0.0
    assert "no change needed" in result["consistent"]["sentence"]


def test_planted_change_outside_the_range(result):
    c = best(result, "far")
    assert c["status"] == "outside the range" and c["side"] == "above" and c["needed"] is None
    assert "outside the range: plant.m" in result["far"]["sentence"]


def test_out_of_scope_kinds_are_not_searched():
    f = [{"id": "swap", "kind": "model limitation"}]
    assert analyse(f, ROWS, {"y_row": "deviation"}, {"res": evaluate}, parameter)["findings"] == {}


def test_also_moves_and_plausibility():
    """A candidate that turns a reproduced row into a deviation is not plausible."""
    rows = [row("y_row", "y", round(TRUTH["y"], 2), 0.005, "swap", ["plant.m", "plant.k"]),
            row("z_row", "z", 2.0, 0.005, None, ["plant.m"], deviation="")]
    res = analyse([{"id": "swap", "kind": "unstated choice"}], rows, {"y_row": "deviation", "z_row": "reproduced"},
                  {"res": evaluate}, parameter)["findings"]["swap"]["rows"][0]["candidates"]
    m = next(c for c in res if c["parameter"] == "plant.m")
    assert not m["plausible"] and m["breaks"] == ["z_row"]
    assert m["also_moves"][0]["row"] == "z_row" and m["also_moves"][0]["status"] == "deviation"
    assert res[0]["parameter"] == "plant.k"  # the plausible one first


def test_typo_variants():
    v = {(k, t) for k, t, _ in typo_variants("0.008", "g m^2")}
    assert ("one digit changed", "0.001") in v and ("digit dropped", "0.081") in {
        (k, t) for k, t, _ in typo_variants("0.0081", "")}
    assert any(k == "unit slip g/kg" for k, _ in v)
    assert ("adjacent digits swapped", "2.45") in {(k, t) for k, t, _ in typo_variants("2.54")}
    assert not any(k == "Hz vs rad/s (2 pi)" for k, _, _ in typo_variants("2.54", "kg"))


def test_printed_checked_against_the_value():
    assert check_printed(DOC, "p.yaml") == 5
    bad = {"a": {"x": {"value": 0.25, "unit": "kg", "printed": "25", "printed_unit": "g", "source": "s"}}}
    with pytest.raises(ParameterError, match="printed '25' g is 0.025 kg, not the value 0.25"):
        check_printed(bad, "p.yaml")
    bad["a"]["x"]["printed"] = "two"
    with pytest.raises(ParameterError, match="not a number as printed"):
        check_printed(bad, "p.yaml")
    del bad["a"]["x"]["printed_unit"]
    with pytest.raises(ParameterError, match="go together"):
        check_printed(bad, "p.yaml")


def test_bad_dotted_path_is_one_line():
    with pytest.raises(ParameterError, match=r"dotted path 'plant\.kk' names no parameter") as e:
        printed_of(DOC, "plant.kk", "p.yaml")
    assert "\n" not in str(e.value)


def test_declaration_shape_validated(tmp_path):
    base = ("paper: x\nentries:\n  - {id: a, result: r, key: k, quantity: q, value: 1.0, printed: '1.0', source: s,"
            " kind: prediction, tolerance: {abs: 0.05, rel: 0}, reason: r, %s}\n")
    f = tmp_path / "published.yaml"
    f.write_text(base % "counterfactual: {parameters: [plant.k]}")
    assert load_published(f)[0]["counterfactual"]["parameters"] == ["plant.k"]
    for decl, msg in (("counterfactual: {parameters: k}", "non-empty list of dotted paths"),
                      ("counterfactual: {parameters: [plant.k], extra: 1}", "unknown key 'extra'"),
                      ("counterfactual: {parameters: [plant.k], pairs: [[plant.k, plant.m]]}", "pairs must be"),
                      ("counterfactual: {parameters: [plant.k], outputs: digits}", "outputs must be"),
                      ("compare: bool, counterfactual: {parameters: [plant.k]}", "needs 'residual'")):
        f.write_text(base % decl)
        with pytest.raises(PublishedError, match=msg) as e:
            load_published(f)
        assert "\n" not in str(e.value)


def test_declared_paths_resolve_in_the_papers():
    """Every committed declaration names parameters of its paper and an evaluating result
    (replicate.validate.validate_counterfactual: a bad path stops the DAG build in one line)."""
    from pathlib import Path

    from replicate.validate import validate_counterfactual

    root = Path(__file__).resolve().parents[1]
    n = 0
    for paper in ("damaren2000", "forbes2012", "forbes2011"):
        path = root / "data" / paper / "published.yaml"
        declared = [r for r in load_published(path) if "counterfactual" in r]
        for r in declared:
            validate_counterfactual(paper, r, f"{path}: entry '{r['id']}'", path)
            n += 1
        bad = dict(declared[0], counterfactual={"parameters": ["link.no_such"]})
        with pytest.raises(ParameterError, match="no_such"):
            validate_counterfactual(paper, bad, "x", path)
    assert n >= 10


def _paper_rows(paper, result):
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    return root / "data" / paper, [r for r in load_published(root / "data" / paper / "published.yaml")
                                   if r["kind"] != "design input"]


def _parameter_of(data_dir):
    from replicate.params import paper_path

    docs = {}

    def parameter(path):
        doc, inner, _ = paper_path(data_dir, path, docs)
        p = printed_of(doc, inner)
        return Parameter(path, p["value"], p["printed"], p["printed_unit"], p["factor"], p["power"])

    return parameter


def test_forbes2012_finds_the_hub_inertia_reading():
    """The Forbes 2012 pass documents a hub inertia ten times smaller (6.4e-3, a misprint
    reading, parameters.yaml link_solutions) that makes mu = 0.6 passive: the engine finds it as
    a moved decimal point of the printed 6.4e-2, plausible (no reproduced row breaks)."""
    from replicate.forbes2012.counterfactual import model_result

    data_dir, rows = _paper_rows("forbes2012", "model")
    res = analyse([{"id": "g1star_not_pr", "kind": "paper inconsistency"}], rows, {"g1star_pr": "deviation"},
                  {"model": model_result(data_dir, {})}, _parameter_of(data_dir))
    (entry,) = res["findings"]["g1star_not_pr"]["rows"]
    hub = next(c for c in entry["candidates"] if c["parameter"] == "link.hub_inertia")
    reading = [m for m in hub["patterns"] if m["kind"] == "decimal point moved" and math.isclose(m["value"], 6.4e-3)]
    assert reading and hub["plausible"] and hub["status"] == "agrees"


def test_damaren2000_omega2_needs_the_models_J2():
    """The J2 the engine needs for 113 Hz is the one the model result finds by its own root
    search (J2_for_printed_omega2), to the search's resolution."""
    from replicate.damaren2000.counterfactual import model_result
    from replicate.damaren2000.results import model as model_res

    data_dir, rows = _paper_rows("damaren2000", "model")
    res = analyse([{"id": "omega2_table1", "kind": "paper inconsistency"}], rows, {"model_omega2": "deviation"},
                  {"model": model_result(data_dir, {})}, _parameter_of(data_dir), pairs=False)
    j2 = next(c for c in res["findings"]["omega2_table1"]["rows"][0]["candidates"] if c["parameter"] == "apparatus.J2")
    assert math.isclose(j2["needed"], model_res.compute({}, data_dir).values["J2_for_printed_omega2"], rel_tol=1e-4)


def test_evaluations_agree_with_the_results():
    """Each evaluation at the printed values gives the numbers its result computes."""
    from replicate.damaren2000 import counterfactual as d
    from replicate.damaren2000.results import model as dm
    from replicate.forbes2012 import counterfactual as f
    from replicate.forbes2012.results import model as fm

    for paper, ev, res in (("damaren2000", d.model_result, dm), ("forbes2012", f.model_result, fm)):
        data_dir, _ = _paper_rows(paper, "model")
        want = res.compute({}, data_dir).values
        got = ev(data_dir, {})({})
        import numpy as np

        for k in got:
            if k in want:
                a, b = got[k], want[k]
                if isinstance(a, list) and None in np.ravel(np.array(a, dtype=object)):
                    assert a == b, (paper, k)
                else:
                    np.testing.assert_allclose(np.array(a, dtype=float), np.array(b, dtype=float), rtol=1e-9,
                                               atol=1e-12, err_msg=f"{paper} {k}")
