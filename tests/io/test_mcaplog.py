"""MCAP run logs: round trip, determinism, atomic writes, one-line errors."""
import json

import numpy as np
import pytest
from numpy.testing import assert_allclose

from replicate.core.result import Series
from replicate.io.mcaplog import LIBRARY, LogError, read_log, to_ns, write_series


def _series(n=50):
    t = np.linspace(0, 1, n)
    return Series("run", t, {"plant": {"x": np.sin(t), "v": np.cos(t)}, "ctrl": {"u": -t, "w": np.c_[t, 2 * t]}},
                  units={"x": "rad", "v": "rad/s", "u": "N m", "w": "m"}, solver={"method": "test"})


def test_round_trip(tmp_path):
    s = _series()
    write_series(tmp_path / "a.mcap", s, {"provenance": {"git_commit": "abc"}, "parameters": {"k": 1.0}},
                 {"config.yaml": b"a: 1\n"})
    log = read_log(tmp_path / "a.mcap")
    assert_allclose(log.field("plant", "x"), np.sin(s.t), rtol=0, atol=0)
    assert_allclose(log.field("ctrl", "w"), np.c_[s.t, 2 * s.t], rtol=0, atol=0)
    assert list(log.channels["plant"]["log_time"]) == [to_ns(t) for t in s.t]
    assert json.loads(log.metadata["parameters"]["k"]) == 1.0
    assert log.metadata["provenance"]["git_commit"] == "abc"
    assert log.attachments["config.yaml"] == b"a: 1\n"


def test_schema_and_library(tmp_path):
    from mcap.reader import make_reader

    write_series(tmp_path / "a.mcap", _series(), {})
    with open(tmp_path / "a.mcap", "rb") as fh:
        r = make_reader(fh)
        assert r.get_header().library == LIBRARY
        schemas = {s.name: s for s in r.get_summary().schemas.values()}
    assert set(schemas) == {"plant", "ctrl"}
    assert all(s.encoding == "jsonschema" for s in schemas.values())
    props = json.loads(schemas["plant"].data)["properties"]
    assert props["x"]["description"] == "rad"


def test_deterministic_bytes(tmp_path):
    write_series(tmp_path / "a.mcap", _series(), {"provenance": {"x": "1"}})
    write_series(tmp_path / "b.mcap", _series(), {"provenance": {"x": "1"}})
    assert (tmp_path / "a.mcap").read_bytes() == (tmp_path / "b.mcap").read_bytes()


def test_non_finite_becomes_null(tmp_path):
    t = np.arange(3.0)
    write_series(tmp_path / "a.mcap", Series("r", t, {"c": {"x": np.array([1.0, np.inf, np.nan])}}), {})
    x = read_log(tmp_path / "a.mcap").field("c", "x")
    assert x[0] == 1.0 and np.isnan(x[1]) and np.isnan(x[2])


def test_truncated_file_is_one_line_error(tmp_path):
    write_series(tmp_path / "a.mcap", _series(), {})
    data = (tmp_path / "a.mcap").read_bytes()
    (tmp_path / "b.mcap").write_bytes(data[: len(data) // 2])
    with pytest.raises(LogError) as exc:
        read_log(tmp_path / "b.mcap")
    assert "\n" not in str(exc.value)


def test_missing_file(tmp_path):
    with pytest.raises(LogError, match="no such file"):
        read_log(tmp_path / "nope.mcap")


def test_series_rejects_decreasing_time():
    with pytest.raises(ValueError, match="non-decreasing"):
        Series("r", np.array([0.0, 2.0, 1.0]), {"c": {"x": np.zeros(3)}})


def test_series_rejects_length_mismatch():
    with pytest.raises(ValueError, match="samples"):
        Series("r", np.arange(3.0), {"c": {"x": np.zeros(4)}})


def test_no_temp_file_left(tmp_path):
    write_series(tmp_path / "a.mcap", _series(), {})
    assert [p.name for p in tmp_path.iterdir()] == ["a.mcap"]
