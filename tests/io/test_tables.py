"""summary.json writing and reading."""
import json

import numpy as np
import pytest

from replicate.io.tables import SummaryError, jsonable, read_summary, write_json


def test_jsonable_numpy_complex_nonfinite():
    out = jsonable({"a": np.float64(1.5), "b": np.arange(2), "c": 1 + 2j, "d": np.inf, "e": np.bool_(True)})
    assert out == {"a": 1.5, "b": [0, 1], "c": [1.0, 2.0], "d": None, "e": True}


def test_write_and_read(tmp_path):
    s = {"paper": "p", "result": "r", "status": "ok", "message": "", "values": {"x": 1.0}, "units": {"x": "m"},
         "provenance": {}}
    write_json(tmp_path / "summary.json", s)
    assert read_summary(tmp_path / "summary.json") == s
    assert json.loads((tmp_path / "summary.json").read_text()) == s


@pytest.mark.parametrize("text,match", [
    ("{", "not valid JSON"),
    ("[]", "top level"),
    ('{"paper": "p", "result": "r", "status": "weird", "message": "", "values": {}, "units": {}, "provenance": {}}',
     "status"),
    ('{"paper": "p", "result": "r", "status": "ok", "message": "", "units": {}, "provenance": {}}', "values"),
])
def test_malformed_summary(tmp_path, text, match):
    (tmp_path / "s.json").write_text(text)
    with pytest.raises(SummaryError, match=match):
        read_summary(tmp_path / "s.json")


def test_a_check_job_does_not_import_numpy(tmp_path):
    # the check rule runs 15+ times per DAG: its process needs no numpy (~0.1 s each), and
    # jsonable still converts plain values (inf to null, complex to [re, im], keys to str)
    import subprocess
    import sys

    from pathlib import Path

    code = ("import sys, json; import replicate.cli, replicate.check; from replicate.io.tables import jsonable; "
            "print(json.dumps(jsonable({1: (float('inf'), 2j, True, [3])}))); print('numpy' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                         env={"PYTHONPATH": str(Path(__file__).resolve().parents[2] / "src")}).stdout.split("\n")
    assert out[0] == '{"1": [null, [0.0, 2.0], true, [3]]}' and out[1] == "False"
