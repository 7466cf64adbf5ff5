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
