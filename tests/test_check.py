"""Published-vs-reproduced comparison (replicate.check)."""
import pytest

from replicate.check import PublishedError, check_entry, check_result, load_published

BASE = dict(id="x", result="r", key="k", quantity="q", printed="1.0", source="Table 1", kind="prediction",
            reason="printed to one decimal", value=1.0, tolerance={"abs": 0.05, "rel": 0.0})


def test_within_and_outside_tolerance():
    assert check_entry(BASE, 1.04)["status"] == "reproduced"
    assert check_entry(BASE, 1.06)["status"] == "failed"
    assert check_entry(dict(BASE, deviation="known reason"), 1.06)["status"] == "deviation"


def test_relative_tolerance():
    e = dict(BASE, value=100.0, tolerance={"abs": 0, "rel": 0.01})
    assert check_entry(e, 100.9)["status"] == "reproduced"
    assert check_entry(e, 101.1)["status"] == "failed"


def test_bounds_and_bool_and_null():
    assert check_entry(dict(BASE, compare="le"), 0.2)["status"] == "reproduced"
    assert check_entry(dict(BASE, compare="le"), 1.2)["status"] == "failed"
    assert check_entry(dict(BASE, compare="ge"), 1.2)["status"] == "reproduced"
    assert check_entry(dict(BASE, compare="bool", value=True), True)["status"] == "reproduced"
    assert check_entry(dict(BASE, compare="bool", value=True), 1)["status"] == "failed"
    assert check_entry(dict(BASE, value=None), None)["status"] == "reproduced"
    assert check_entry(dict(BASE, value=None), 3.0)["status"] == "failed"


def test_non_finite_never_reproduced():
    assert check_entry(BASE, float("nan"))["status"] == "failed"
    assert check_entry(BASE, None)["status"] == "failed"


def _write(tmp_path, text):
    p = tmp_path / "published.yaml"
    p.write_text(text)
    return p


def test_missing_field_named(tmp_path):
    p = _write(tmp_path, "paper: p\nentries:\n  - {id: a, result: r, key: k, value: 1}\n")
    with pytest.raises(PublishedError, match="entry 'a': missing 'quantity'"):
        load_published(p)


def test_bad_kind(tmp_path):
    import yaml

    e = dict(BASE, kind="guessed")
    p = _write(tmp_path, yaml.safe_dump({"paper": "p", "entries": [e]}))
    with pytest.raises(PublishedError, match="kind"):
        load_published(p)


def test_missing_summary_gives_missing_rows(tmp_path):
    import yaml

    p = _write(tmp_path, yaml.safe_dump({"paper": "p", "entries": [BASE]}))
    rows = check_result("p", "r", p, tmp_path / "nope" / "summary.json")
    assert [r["status"] for r in rows] == ["missing"]


def test_summary_without_key_is_an_error(tmp_path):
    import json

    import yaml

    p = _write(tmp_path, yaml.safe_dump({"paper": "p", "entries": [BASE]}))
    s = tmp_path / "summary.json"
    s.write_text(json.dumps({"paper": "p", "result": "r", "status": "ok", "values": {}, "units": {}}))
    with pytest.raises(PublishedError, match="no key 'k'"):
        check_result("p", "r", p, s)


def test_failed_summary_gives_failed_rows(tmp_path):
    import json

    import yaml

    p = _write(tmp_path, yaml.safe_dump({"paper": "p", "entries": [BASE]}))
    s = tmp_path / "summary.json"
    s.write_text(json.dumps({"paper": "p", "result": "r", "status": "failed", "message": "SLSQP: iteration limit",
                             "values": {}, "units": {}}))
    (row,) = check_result("p", "r", p, s)
    assert row["status"] == "failed" and "iteration limit" in row["deviation"]


def test_every_published_file_loads(root):
    for p in sorted((root / "data").glob("*/published.yaml")):
        assert load_published(p), p


def test_exponent_without_decimal_point_named(tmp_path):
    import yaml

    text = yaml.safe_dump({"paper": "p", "entries": [dict(BASE, value=1.0)]}).replace("value: 1.0", "value: 8e-06")
    p = _write(tmp_path, text)
    with pytest.raises(PublishedError, match="decimal point"):
        load_published(p)


def test_index_steps_into_mappings_and_lists(tmp_path):
    from replicate.check import _pick

    values = {"k": {"zero_delay0": [0.1, 0.2], "converged_delay1": [0.3, 0.4]}}
    assert _pick(values, {"id": "x", "key": "k", "index": ["converged_delay1", 1]}, "s.json") == 0.4
    assert _pick(values, {"id": "x", "key": "k", "index": "zero_delay0"}, "s.json") == [0.1, 0.2]
    for bad in (["nope", 0], ["zero_delay0", 5], [0]):
        with pytest.raises(PublishedError, match=r"s.json: values\['k'\] has no index"):
            _pick(values, {"id": "x", "key": "k", "index": bad}, "s.json")


# ------------------------------------------------------------------ unresolved (issue 27, item 3)
from replicate.check import inconclusive, order, ref_results  # noqa: E402

CERT = dict(BASE, compare="bool", value=True, key="kyp_pr", certificate={"key": "kyp_status"})


@pytest.mark.parametrize("status, expected", [
    ("solver error: Clarabel stopped with NumericalError", True),
    ("optimal_inaccurate", True),
    ("infeasible_inaccurate", True),
    ("user_limit", True),
    ("optimal", False),
    ("infeasible", False),
    ("not run: Re g(j 40.27) = -3.83 < 0", False),  # decided before the solver, by a frequency test
    ("optimal (modal coordinates; given coordinates: optimal_inaccurate)", False),  # the retry certified
])
def test_inconclusive_solver_statuses(status, expected):
    assert inconclusive(status) is expected


def test_a_solver_without_a_certificate_leaves_the_row_unresolved_with_its_message():
    values = {"r": {"kyp_pr": False, "kyp_status": "solver error: Clarabel stopped with NumericalError"}}
    row = check_entry(dict(CERT, deviation="no certificate"), False, values)
    # without the rule the False the solver left behind would be a deviation
    assert row["status"] == "unresolved"
    assert row["why"] == "inconclusive: solver error: Clarabel stopped with NumericalError (r:kyp_status)"
    # a certificate either way decides as usual, and says which
    row = check_entry(dict(CERT, deviation="no certificate"), False, {"r": {"kyp_pr": False, "kyp_status": "infeasible"}})
    assert row["status"] == "deviation" and row["why"] == "certified: infeasible"
    assert check_entry(CERT, True, {"r": {"kyp_pr": True, "kyp_status": "optimal"}})["status"] == "reproduced"


def test_order_is_decided_only_beyond_the_band_and_the_spreads():
    assert order((1.0, 1.0), (2.0, 2.0), 0.1) is True
    assert order((2.0, 2.0), (1.0, 1.0), 0.1) is False
    assert order((1.0, 1.0), (1.05, 1.05), 0.1) is None          # inside the band
    assert order((1.0, 1.2), (1.15, 1.3), 0.0) is None            # spreads overlap
    # the tie at the band's edge is not decided (the deterministic tie-break)
    assert order((0.9, 0.9), (1.0, 1.0), 0.1) is None
    assert order((0.8999, 0.8999), (1.0, 1.0), 0.1) is True


def _ordering(less, value=True, **kw):
    return dict(BASE, compare="bool", value=value, key="a_below_b",
                resolution={"band": {"rel": 1e-4, "reason": "the searches' resolution"}, "less": less}, **kw)


A_B = [{"a": {"key": "Ja", "spreads": [{"result": "spread", "key": "a_set"}]}, "b": {"key": "Jb"}}]


def test_an_ordering_inside_resolution_is_unresolved():
    e = _ordering(A_B, deviation="explained")
    values = {"r": {"a_below_b": True, "Ja": 2.7994, "Jb": 2.8003}, "spread": {"a_set": [2.79935, 2.79945]}}
    row = check_entry(e, True, values)
    assert row["status"] == "reproduced" and row["why"].startswith("resolved: r:Ja < r:Jb")
    # 4e-5 relative apart: the summary's True is not a decision (without the rule: reproduced)
    values["r"].update(Ja=2.80019)
    values["spread"]["a_set"] = [2.80018, 2.80020]
    row = check_entry(e, True, values)
    assert row["status"] == "unresolved" and row["why"].startswith("below resolution: r:Ja < r:Jb")
    # a point value far enough, but a member of its near-optimal set inside the band: unresolved too
    values["r"].update(Ja=2.7994)
    values["spread"]["a_set"] = [2.7994, 2.8002]
    assert check_entry(e, True, values)["status"] == "unresolved"


def test_every_a_below_b_fails_on_one_decided_failure_and_the_summary_must_agree():
    less = [{"a": {"key": "J4"}, "b": {"key": "J3"}}, {"a": {"key": "J5"}, "b": {"key": "J3"}}]
    e = _ordering(less, deviation="n = 4 stays above")
    values = {"r": {"a_below_b": False, "J3": 2.8003, "J4": 2.8010, "J5": 2.8002}}  # J4 above, J5 undecided
    row = check_entry(e, False, values)
    assert row["status"] == "deviation" and "fails" in row["why"] and "not decided" in row["why"]
    # a summary whose boolean contradicts the decided sign is a failure (wrong keys, or a wrong result)
    values["r"]["a_below_b"] = True
    row = check_entry(e, True, values)
    assert row["status"] == "failed" and "resolution decides False, the summary says True" in row["deviation"]


def test_resolution_reads_sibling_summaries_missing_and_failed(tmp_path):
    import json

    import yaml

    e = _ordering(A_B)
    p = _write(tmp_path, yaml.safe_dump({"paper": "p", "entries": [e]}))
    assert ref_results(load_published(p)[0]) == ["spread"]
    res = tmp_path / "results" / "p"
    (res / "r").mkdir(parents=True)
    s = res / "r" / "summary.json"
    s.write_text(json.dumps({"paper": "p", "result": "r", "status": "ok", "units": {},
                             "values": {"a_below_b": True, "Ja": 2.7994, "Jb": 2.8003}}))
    (row,) = check_result("p", "r", p, s)
    assert row["status"] == "missing" and "needs spread" in row["deviation"]
    (res / "spread").mkdir()
    other = res / "spread" / "summary.json"
    other.write_text(json.dumps({"paper": "p", "result": "spread", "status": "failed", "message": "diverged",
                                 "values": {}, "units": {}}))
    (row,) = check_result("p", "r", p, s)
    assert row["status"] == "failed" and "spread: diverged" in row["deviation"]
    other.write_text(json.dumps({"paper": "p", "result": "spread", "status": "ok", "units": {},
                                 "values": {"a_set": [2.80018, 2.80020]}}))
    (row,) = check_result("p", "r", p, s)
    assert row["status"] == "unresolved"


@pytest.mark.parametrize("change, match", [
    (dict(kind="consistency"), None),
    (dict(kind="illustration"), None),
    (dict(proxy=True, why="the model's H2 cost stands in for the measured performance"), None),
    (dict(proxy=True), "proxy: true needs 'why'"),
    (dict(proxy=True, why="x", kind="calibrated", fit="damaren2000/table2"), "proxy is for kinds"),
    (dict(proxy="yes", why="x"), "proxy must be true"),
    (dict(why="no proxy"), "'why' is the reason of 'proxy: true'"),
    (dict(certificate="kyp_status"), "certificate: must be a mapping"),
    (dict(resolution={"band": {"rel": 1e-4, "reason": "r"}, "less": A_B}), "resolution: is for a boolean row"),
    (dict(compare="bool", value=True, resolution={"band": {"rel": 1e-4}, "less": A_B}), "band must be"),
    (dict(compare="bool", value=True, resolution={"band": {"rel": 1e-4, "reason": "r"}, "less": []}),
     "less must be a non-empty list"),
    (dict(compare="bool", value=True, resolution={"band": {"rel": 1e-4, "reason": "r"},
                                                  "less": [{"a": {"key": "x", "spread": []}, "b": {"key": "y"}}]}),
     r"less\[0\]\.a: must be a mapping"),
])
def test_new_row_fields_validated_one_line(tmp_path, change, match):
    import yaml

    p = _write(tmp_path, yaml.safe_dump({"paper": "p", "entries": [dict(BASE, **change)]}))
    if match is None:
        assert load_published(p)[0]["id"] == "x"
    else:
        with pytest.raises(PublishedError, match=match) as exc:
            load_published(p)
        assert "published.yaml: entry 'x'" in str(exc.value) and "\n" not in str(exc.value)


def test_proxy_row_counts_as_a_prediction_and_carries_its_why():
    row = check_entry(dict(BASE, proxy=True, why="  H2 cost for\n measured performance "), 1.0)
    assert row["status"] == "reproduced" and row["kind"] == "prediction"
    assert row["proxy"] == "H2 cost for measured performance"
    assert check_entry(BASE, 1.0)["proxy"] is None


def test_every_resolution_band_that_names_J2_BAND_is_J2_BAND(root):
    """A band is a number typed in a yaml text: held to the constant it names."""
    from replicate.core.decide import J2_BAND

    bands = [(p.parent.name, e["id"], e["resolution"]["band"]) for p in sorted((root / "data").glob("*/published.yaml"))
             for e in load_published(p) if "resolution" in e]
    assert bands, "no published row has a resolution"
    for paper, rid, band in bands:
        assert "J2_BAND" in band["reason"], (paper, rid, "a band names the resolution it is")
        assert band["rel"] == J2_BAND, (paper, rid)


def test_forbes2011_orderings_read_design_spread_and_the_dag_makes_it_an_input(root):
    """The ordering rows read design_spread's J2 spreads and the weight calibration's
    near-optimal set (member by member), and the check rule of ``ordering`` waits for both
    summaries (a stale spread would decide otherwise)."""
    from replicate import dag, registry

    by_id = {e["id"]: e for e in load_published(root / "data" / "forbes2011" / "published.yaml")}
    for rid in ("ordering_full_third", "ordering_ritz45_third"):
        assert ref_results(by_id[rid]) == ["design_spread", "near_optimal"], rid
    entries = registry.entries(("forbes2011",))
    ordering = next(e for e in entries if e.result == "ordering")
    assert dag.check_inputs(ordering, entries, root) == ["results/forbes2011/design_spread/summary.json",
                                                         "results/forbes2011/near_optimal/summary.json"]
    assert dag.check_inputs(ordering, [e for e in entries if e.result not in ("design_spread", "near_optimal")],
                            root) == []
    assert by_id["twolink_mu08_passive_kyp"]["certificate"] == {"key": "passivity", "index": ["0.8", "kyp_status"]}
