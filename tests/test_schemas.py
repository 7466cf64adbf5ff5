"""The JSON Schemas of workflow/schemas/ and the write-time validation of every results file
(issue 14, "One format per file, checked"): summary.json, systems.json, check.json."""
import json
import re
from pathlib import Path

import numpy as np
import pytest
import yaml
from numpy.testing import assert_allclose

from replicate.io import schemas
from replicate.io.schemas import SchemaError
from replicate.io.systems import controller, generalized_plant, matrices, read_systems, split_plant, system
from replicate.io.tables import read_summary, write_json

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "results"
SCHEMAS = ROOT / "workflow" / "schemas"


def _results_files(name):
    files = sorted(RESULTS.glob(f"*/*/{name}"))
    if not files:
        pytest.skip(f"no results/*/*/{name} (results/ not built)")
    return files


@pytest.mark.parametrize("path", sorted(SCHEMAS.glob("*.schema.*")), ids=lambda p: p.name)
def test_every_schema_is_a_valid_draft_2020_12_schema(path):
    import jsonschema

    doc = json.loads(path.read_text()) if path.suffix == ".json" else yaml.safe_load(path.read_text())
    assert doc["$schema"] == "https://json-schema.org/draft/2020-12/schema"
    jsonschema.Draft202012Validator.check_schema(doc)


def test_committed_data_files_validate():
    """Every committed data file that has a schema: the workflow config (config.schema.yaml)."""
    from replicate.validate import load_config

    cfg = load_config(ROOT / "workflow" / "config.yaml")
    assert cfg["papers"]


@pytest.mark.parametrize("name", ["summary.json", "systems.json", "check.json"])
def test_every_results_file_validates(name):
    for path in _results_files(name):
        schemas.validate(schemas.kind_of(path), json.loads(path.read_text()), path)


def test_every_produced_summary_has_a_unit_for_every_value():
    """No paper is exempt from the unit check: every key of every built summary has a unit."""
    missing = {}
    for path in _results_files("summary.json"):
        doc = json.loads(path.read_text())
        keys = [k for k in doc["values"] if k not in doc["units"]]
        if keys:
            missing[f"{doc['paper']}/{doc['result']}"] = keys
    assert missing == {}, missing
    assert not hasattr(schemas, "UNITS_INCOMPLETE")


def _schema_units(data: bytes) -> dict:
    """``{field: unit or None}`` of one MCAP channel schema; None: no usable ``unit`` keyword."""
    props = json.loads(data)["properties"]
    return {k: p.get("unit") if isinstance(p.get("unit"), str) and p["unit"].strip() not in ("", "-") else None
            for k, p in props.items()}


def test_every_field_of_every_built_log_has_a_unit():
    """Issue 32: every field of every channel schema of every built MCAP log carries its unit in
    the custom keyword ``unit`` ('1' for a dimensionless field); a field without one fails."""
    from mcap.reader import make_reader

    files = [p for p in sorted(RESULTS.rglob("*.mcap")) if not p.name.startswith(".")]
    if not files:
        pytest.skip("no results/ logs (results/ not built)")
    missing, fields = [], 0
    for path in files:
        with open(path, "rb") as fh:
            summary = make_reader(fh).get_summary()
        for ch in summary.channels.values():
            units = _schema_units(summary.schemas[ch.schema_id].data)
            fields += len(units)
            missing += [f"{path.relative_to(RESULTS)}:{ch.topic}.{k}" for k, u in units.items() if u is None]
    assert fields and not missing, missing


def test_the_unit_check_fails_a_field_without_a_unit():
    assert _schema_units(b'{"properties": {"x": {"type": "number", "unit": "rad"}, "y": {"type": "number"}, '
                         b'"z": {"type": "number", "unit": ""}, "w": {"type": "number", "unit": "-"}}}') == \
        {"x": "rad", "y": None, "z": None, "w": None}


# ---------------------------------------------------------------- units by construction


def test_values_builder_stores_value_and_unit_together():
    from replicate.runtime.result import Result, Values

    v = Values()
    assert v.add("omega", 12.5, "rad/s") == 12.5
    v.update({"J2": 2.8, "J2_printed": 2.8049}, "")
    v.update({"Kp": 3.0, "a": 40.0}, {"Kp": "N/m", "a": "1/s", "unused": "m"})
    assert v["omega"] == 12.5 and "J2" in v and len(v) == 5 and list(v) == ["omega", "J2", "J2_printed", "Kp", "a"]
    other = Values()
    other.add("flag", True, "bool (a description)")
    v.extend(other)
    r = Result(v, status="ok")
    assert r.values == {"omega": 12.5, "J2": 2.8, "J2_printed": 2.8049, "Kp": 3.0, "a": 40.0, "flag": True}
    assert r.units == {"omega": "rad/s", "J2": "", "J2_printed": "", "Kp": "N/m", "a": "1/s",
                       "flag": "bool (a description)"}
    assert type(r.values) is dict and type(r.units) is dict


def test_values_builder_refuses_a_key_twice_a_non_string_unit_and_a_mapping_without_the_key():
    from replicate.runtime.result import MissingUnitError, Values

    v = Values()
    v.add("J2", 1.0, "")
    with pytest.raises(KeyError, match="'J2' added twice"):
        v.add("J2", 2.0, "")
    with pytest.raises(TypeError, match="unit of values key 'x' is None, not a string"):
        v.add("x", 1.0, None)
    with pytest.raises(MissingUnitError, match="values key 'y' has no unit"):
        v.update({"y": 1.0}, {"z": "m"})
    assert list(v) == ["J2"]


def _compute_missing_a_unit():
    from replicate.runtime.result import Result

    return Result({"J2": 1.0, "omega": 2.0, "flag": True}, {"J2": ""})


def test_result_without_a_unit_is_refused_naming_the_caller_and_the_keys():
    from replicate.runtime.result import MissingUnitError

    with pytest.raises(MissingUnitError) as exc:
        _compute_missing_a_unit()
    msg = str(exc.value)
    assert "\n" not in msg
    assert "Result values without a unit: omega, flag" in msg
    assert "_compute_missing_a_unit" in msg  # the function that built it (a result module's compute in use)


def test_result_names_the_result_module_that_built_it():
    """The error names the outermost ``replicate.<paper>`` frame: the compute(), not a shared helper."""
    import types

    from replicate.runtime.result import MissingUnitError, Result

    mod = types.ModuleType("replicate.forbes2011._units_probe")
    exec("def helper(R):\n    return R({'x': 1.0})\n"
         "def compute(options, data_dir, R):\n    return helper(R)\n", mod.__dict__)
    with pytest.raises(MissingUnitError, match=r"^replicate\.forbes2011\._units_probe\.compute: .*: x "):
        mod.compute({}, None, Result)


def test_result_takes_units_from_the_builder_or_the_dict_not_both():
    from replicate.runtime.result import Result, Values

    v = Values()
    v.add("J2", 1.0, "")
    with pytest.raises(TypeError, match="not both"):
        Result(v, {"J2": ""})
    assert Result({"J2": 1.0}, {"J2": ""}).units == {"J2": ""}
    assert Result({}, status="failed", message="solver failed").values == {}  # cli's failed summary


# ---------------------------------------------------------------- summaries


def _summary(**kw):
    doc = {"paper": "damaren2000", "result": "table2", "status": "ok", "message": "",
           "values": {"mu_star": [0.973, 0.886], "J2": 1.5, "flag": True},
           "units": {"mu_star": "-", "J2": "", "flag": "bool"}, "provenance": {"options": {}}}
    doc.update(kw)
    return doc


def test_valid_summary_written_and_read(tmp_path):
    p = tmp_path / "summary.json"
    write_json(p, _summary(values={"J2": np.float64(1.5)}, units={"J2": ""}))
    assert read_summary(p)["values"] == {"J2": 1.5}


def _refused(tmp_path, name, doc, match):
    p = tmp_path / name
    with pytest.raises(SchemaError, match=match) as exc:
        write_json(p, doc)
    msg = str(exc.value)
    assert "\n" not in msg and str(p) in msg
    assert not p.exists() and list(tmp_path.iterdir()) == []  # nothing written, no temporary left
    return msg


def test_summary_without_values_is_refused(tmp_path):
    doc = _summary()
    del doc["values"]
    _refused(tmp_path, "summary.json", doc, r"missing key 'values'")


def test_summary_missing_a_unit_is_refused(tmp_path):
    doc = _summary(units={"mu_star": "-", "J2": ""})
    _refused(tmp_path, "summary.json", doc, r"at 'values\.flag': no unit")


def test_summary_unit_not_a_string_is_refused(tmp_path):
    _refused(tmp_path, "summary.json", _summary(units={"mu_star": "-", "J2": 1, "flag": "bool"}),
             r"at 'units\.J2': 1 is not of type 'string'")


def test_summary_bad_status_and_failed_without_message_are_refused(tmp_path):
    _refused(tmp_path, "summary.json", _summary(status="done"), r"at 'status'")
    _refused(tmp_path, "summary.json", _summary(status="failed", values={}, units={}), r"at 'message'")


def test_an_existing_file_is_kept_when_the_new_document_is_refused(tmp_path):
    p = tmp_path / "summary.json"
    write_json(p, _summary())
    before = p.read_bytes()
    with pytest.raises(SchemaError):
        write_json(p, _summary(units={}))
    assert p.read_bytes() == before and sorted(tmp_path.iterdir()) == [p]


def test_other_file_names_are_not_validated(tmp_path):
    write_json(tmp_path / "shard_000.json", {"anything": [1, 2]})
    assert json.loads((tmp_path / "shard_000.json").read_text()) == {"anything": [1, 2]}


# ---------------------------------------------------------------- systems


class _Plant:
    """A generalized plant with the attributes of core.h2.GeneralizedPlant (n = 2, w 2, u 1, z 2, y 1)."""

    A = np.array([[0.0, 1.0], [-2.0, -0.3]])
    B1 = np.array([[0.1, 0.0], [1.0, 0.0]])
    B2 = np.array([[0.0], [1.0]])
    C1 = np.array([[1.0, 0.0], [0.0, 0.0]])
    C2 = np.array([[0.0, 1.0]])
    D12 = np.array([[0.0], [0.5]])
    D21 = np.array([[0.0, 0.2]])


def _systems():
    return {"plant": generalized_plant(_Plant(), parameters={"Kp": 2.0}, description="test plant"),
            "controller": controller([[-1.0]], [[1.0]], [[3.0]]),
            "designs": [{"g": system([[-1.0]], [[1.0]], [[1.0]], [[0.0]])}]}


def test_generalized_plant_round_trip(tmp_path):
    p = tmp_path / "systems.json"
    write_json(p, _systems())
    doc = read_systems(p)
    pl = doc["plant"]
    assert pl["inputs"] == {"w": 2, "u": 1} and pl["outputs"] == {"z": 2, "y": 1}
    assert pl["parameters"] == {"Kp": 2.0}
    b = split_plant(pl)
    for k in ("A", "B1", "B2", "C1", "C2", "D12", "D21"):
        assert_allclose(getattr(b, k), getattr(_Plant, k), rtol=0, atol=0)
    assert b.D11.shape == (2, 2) and not b.D11.any() and b.D22.shape == (1, 1) and not b.D22.any()
    A, B, C, D = matrices(doc["controller"])
    assert (A, B, C, D) == (np.array([[-1.0]]), np.array([[1.0]]), np.array([[3.0]]), np.array([[0.0]]))


def test_systems_matrix_not_a_list_is_refused(tmp_path):
    doc = _systems()
    doc["controller"]["B"] = 1.0
    _refused(tmp_path, "systems.json", doc, r"at 'controller\.B': 1\.0 is not of type 'array'")


def test_systems_nan_entry_is_refused(tmp_path):
    doc = _systems()
    doc["controller"]["A"] = [[float("nan")]]
    _refused(tmp_path, "systems.json", doc, r"at 'controller\.A\.0\.0': None is not of type 'number'")


def test_systems_old_controller_keys_are_refused(tmp_path):
    doc = {"controller": {"Ac": [[-1.0]], "Bc": [[1.0]], "Cc": [[1.0]], "sign": "u = -G y"}}
    _refused(tmp_path, "systems.json", doc, r"at 'controller'")


def test_systems_partition_that_does_not_add_up_is_refused(tmp_path):
    doc = _systems()
    doc["plant"]["inputs"] = {"w": 1, "u": 1}
    _refused(tmp_path, "systems.json", doc, r"at 'plant\.inputs': w \+ u = 1 \+ 1 = 2, but B and D have 3 columns")
    doc = _systems()
    doc["plant"]["outputs"] = {"z": 3, "y": 1}
    _refused(tmp_path, "systems.json", doc, r"at 'plant\.outputs': z \+ y = 3 \+ 1 = 4, but C and D have 3 rows")
    doc = _systems()
    del doc["plant"]["outputs"]
    _refused(tmp_path, "systems.json", doc, r"at 'plant'.*outputs")


@pytest.mark.parametrize("key,value,match", [
    ("B", [[1.0], [1.0], [1.0]], "B has 3 rows, A has 2"),
    ("C", [[1.0, 0.0, 0.0]] * 3, "C has 3 columns, A has 2"),
    ("D", [[0.0]], r"D is 1 x 1, C and B need 3 x 3"),
    ("A", [[0.0, 1.0], [1.0]], "rows of unequal length"),
])
def test_systems_inconsistent_shapes_are_refused(tmp_path, key, value, match):
    doc = _systems()
    doc["plant"][key] = value
    _refused(tmp_path, "systems.json", doc, rf"at 'plant\.{key}': {match}")


def test_split_plant_refuses_a_bad_partition():
    d = generalized_plant(_Plant())
    with pytest.raises(ValueError, match="does not add up"):
        split_plant(dict(d, inputs={"w": 1, "u": 1}))
    with pytest.raises(ValueError, match="not a generalized plant"):
        split_plant(system(_Plant.A, _Plant.B2, _Plant.C2))


def test_read_systems_refuses_a_malformed_file(tmp_path):
    p = tmp_path / "systems.json"
    p.write_text(json.dumps({"g": {"A": [[1.0]], "B": [[1.0]], "C": [[1.0]]}}))
    with pytest.raises(SchemaError, match=r"systems\.json: .* at 'g': missing key 'D'"):
        read_systems(p)


# ---------------------------------------------------------------- check files


def test_check_row_missing_a_field_is_refused(tmp_path):
    from replicate.check import check_entry

    e = {"id": "x", "result": "table2", "key": "J2", "quantity": "J2", "value": 1.0, "printed": "1.0",
         "source": "Table 2", "kind": "prediction", "tolerance": {"abs": 0.1, "rel": 0}, "reason": "printed"}
    row = dict(check_entry(e, 1.05), paper="damaren2000")
    write_json(tmp_path / "check.json", {"paper": "damaren2000", "result": "table2", "rows": [row]})
    del row["status"]
    (tmp_path / "check.json").unlink()
    _refused(tmp_path, "check.json", {"paper": "damaren2000", "result": "table2", "rows": [row]},
             r"at 'rows\.0': missing key 'status'")


def test_validators_are_compiled_once():
    assert schemas.validator("summary") is schemas.validator("summary")


# --- parameter files (workflow/schemas/parameters.schema.json) ---------------------------

def test_every_committed_parameter_file_matches_its_part():
    from replicate.io.schemas import parameter_files, validate_parameters
    from replicate.params import load_yaml
    from replicate.registry import papers

    root = Path(__file__).resolve().parents[1]
    seen = []
    for paper in papers():
        for rel in parameter_files(paper):
            validate_parameters(load_yaml(root / "data" / rel), rel)
            seen.append(rel)
    # every YAML parameter file under data/ has a part (published, claims, errata, criteria and findings have
    # their own checks)
    on_disk = {p.relative_to(root / "data").as_posix() for p in (root / "data").glob("*/*.yaml")
               if p.name not in ("published.yaml", "claims.yaml", "errata.yaml", "criteria.yaml", "findings.yaml")}
    assert on_disk == set(seen)


@pytest.mark.parametrize("edit,message", [
    (lambda d: d["link"].__setitem__("Lx", d["link"].pop("L")), "at 'link': missing key 'L'"),
    (lambda d: d.__setitem__("extra", {}), "unknown key 'extra'"),
    (lambda d: d["link"]["m"].pop("source"), "at 'link.m': a parameter needs 'source'"),
    (lambda d: d["link"]["m"].pop("value"), "at 'link.m'"),
])
def test_a_malformed_parameter_file_is_one_line(edit, message):
    from replicate.io.schemas import SchemaError, validate_parameters
    from replicate.params import load_yaml

    root = Path(__file__).resolve().parents[1]
    doc = load_yaml(root / "data" / "forbes2011" / "parameters.yaml")
    edit(doc)
    with pytest.raises(SchemaError, match=re.escape(message)) as exc:
        validate_parameters(doc, "forbes2011/parameters.yaml")
    assert "\n" not in str(exc.value) and "data/forbes2011/parameters.yaml" in str(exc.value)
