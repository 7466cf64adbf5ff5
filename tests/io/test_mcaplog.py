"""MCAP run logs: round trip, determinism, atomic writes, one-line errors; the naming rule of
topics, the time epoch and the units of the schemas (issue 32)."""
import json

import numpy as np
import pytest
from numpy.testing import assert_allclose

from replicate.runtime.result import Series
from replicate.io.mcaplog import (LIBRARY, TIME_EPOCH_NS, LogError, TopicError, check_topic, read_log, to_ns,
                                   topic_name, write_series)


def _series(n=50):
    t = np.linspace(0, 1, n)
    return Series("run", t, {"/plant": {"x": np.sin(t), "v": np.cos(t)}, "/ctrl": {"u": -t, "w": np.c_[t, 2 * t]}},
                  units={"x": "rad", "v": "rad/s", "u": "N m", "w": "m"}, solver={"method": "test"})


def test_round_trip(tmp_path):
    s = _series()
    write_series(tmp_path / "a.mcap", s, {"provenance": {"git_commit": "abc"}, "parameters": {"k": 1.0}},
                 {"config.yaml": b"a: 1\n"})
    log = read_log(tmp_path / "a.mcap")
    assert_allclose(log.field("/plant", "x"), np.sin(s.t), rtol=0, atol=0)
    assert_allclose(log.field("/ctrl", "w"), np.c_[s.t, 2 * s.t], rtol=0, atol=0)
    assert list(log.channels["/plant"]["log_time"]) == [to_ns(t) for t in s.t]  # simulation time, as written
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
    assert set(schemas) == {"/plant", "/ctrl"}
    assert all(s.encoding == "jsonschema" for s in schemas.values())
    props = json.loads(schemas["/plant"].data)["properties"]
    assert props["x"] == {"type": "number", "unit": "rad"}  # one type name: Foxglove reads no type lists
    assert json.loads(schemas["/ctrl"].data)["properties"]["w"] == {"type": "array", "items": {"type": "number"},
                                                                   "unit": "m"}


def test_deterministic_bytes(tmp_path):
    write_series(tmp_path / "a.mcap", _series(), {"provenance": {"x": "1"}})
    write_series(tmp_path / "b.mcap", _series(), {"provenance": {"x": "1"}})
    assert (tmp_path / "a.mcap").read_bytes() == (tmp_path / "b.mcap").read_bytes()


def test_non_finite_becomes_null(tmp_path):
    t = np.arange(3.0)
    write_series(tmp_path / "a.mcap", Series("r", t, {"/c": {"x": np.array([1.0, np.inf, np.nan])}}, units={"x": "m"}),
                 {})
    x = read_log(tmp_path / "a.mcap").field("/c", "x")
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


# ------------------------------------------------------------------ the column writer against the old one
# write_series encodes each field's column of JSON at once and joins the columns per message;
# these tests hold it to the writer it replaced (old_write_series, kept here): a json.dumps per
# message of its _clean values, byte for byte, file for file; and every log under results/,
# re-written from its own content, to its stored bytes.

def old_write_series(path, series, metadata, attachments=(), chunk_size=1 << 20):
    """write_series before issue 12 (the reference; benchmarks/bench_mcaplog.py times it):
    mcap's Writer, one ``json.dumps(sort_keys=True)`` of the ``_clean`` values per message."""
    import io
    from pathlib import Path

    from mcap.writer import CompressionType, Writer

    from replicate.io.mcaplog import (LIBRARY, PROFILE, TIME_EPOCH_NS, _clean, _metadata_records, _schema,
                                      atomic_write_bytes)

    buf = io.BytesIO()
    writer = Writer(buf, compression=CompressionType.ZSTD, chunk_size=chunk_size, enable_data_crcs=True)
    writer.start(profile=PROFILE, library=LIBRARY)
    # issue 32: the file layout of today (epoch, the time record, units); the messages as before
    t_ns = [TIME_EPOCH_NS + to_ns(t) for t in np.asarray(series.t, dtype=float)]
    for topic in sorted(series.channels):
        fields = series.channels[topic]
        keys = sorted(fields)
        sid = writer.register_schema(name=topic, encoding="jsonschema",
                                     data=_schema(topic, fields, series.units, series.descriptions))
        cid = writer.register_channel(topic=topic, message_encoding="json", schema_id=sid)
        cols = {k: np.asarray(fields[k]).tolist() for k in keys}
        for i, ns in enumerate(t_ns):
            msg = {k: _clean(cols[k][i]) for k in keys}
            writer.add_message(cid, log_time=ns, publish_time=ns, sequence=i,
                               data=json.dumps(msg, sort_keys=True, allow_nan=False).encode())
    for name, rec in _metadata_records(series, metadata).items():
        writer.add_metadata(name, rec)
    for name in sorted(attachments):
        writer.add_attachment(create_time=TIME_EPOCH_NS, log_time=TIME_EPOCH_NS, name=name,
                              media_type="application/yaml", data=attachments[name])
    writer.finish()
    atomic_write_bytes(Path(path), buf.getvalue())


SPECIAL = [-0.0, 0.0, 1e-320, 5e-324, 2.2250738585072014e-308, 1e300, 1.7976931348623157e308, np.nan, np.inf,
           -np.inf, 3.0, -7.0, 1e16, 1e22, 0.1, 1 / 3, -1e-5, 123456789012345678.0, 2.0 ** 53 + 2]


def _adversarial_columns(n=len(SPECIAL)):
    """Fields of every kind write_series may be given, ``n`` samples each."""
    f = np.resize(np.array(SPECIAL), n)
    ints = np.resize(np.array([0, -1, 7, 2 ** 63 - 1, -2 ** 63], dtype=np.int64), n)
    obj = np.empty(n, dtype=object)
    pool = [np.float64(np.nan), np.float32(0.1), np.int32(-3), np.uint64(2 ** 64 - 1), np.bool_(True), False,
            1.5, 2, -0.0, np.inf, "1.5", [1.0, np.nan], (np.int8(1), np.bool_(False)), np.array([2.5, -np.inf])]
    for i in range(n):
        obj[i] = pool[i % len(pool)]
    with np.errstate(over="ignore"):
        f32, f16 = f.astype(np.float32), f.astype(np.float16)  # 1e300 -> inf
    return {
        "f64": f, "f32": f32, "f16": f16, "ld": f.astype(np.longdouble),
        "i64": ints, "u64": np.resize(np.array([0, 2 ** 64 - 1], dtype=np.uint64), n), "i8": ints.astype(np.int8),
        "b": np.resize(np.array([True, False, False]), n), "obj": obj,
        "ints_as_floats": np.arange(n, dtype=float) - 3, "list_ints": list(range(n)), "list_floats": f.tolist(),
        "f2d": np.c_[f, f[::-1], -f], "f2d_one": f[:, None], "f2d_none": np.zeros((n, 0)),
        "i2d": np.c_[ints, ints], "b2d": np.c_[np.resize([True, False], n), np.ones(n, bool)],
        "f3d": np.stack([np.c_[f, f], np.c_[-f, f]], axis=1), "f2d_f32": np.c_[f32, f32],
        "noncontig": np.c_[f, -f, f][:, ::2], "fortran": np.asfortranarray(np.c_[f, -f]),
    }


@pytest.mark.parametrize("name", sorted(_adversarial_columns()))
def test_json_column_is_json_dumps_of_clean(name):
    from replicate.io.mcaplog import _clean, _json_column

    arr = np.asarray(_adversarial_columns()[name])
    want = [json.dumps(_clean(v), allow_nan=False) for v in arr.tolist()]
    assert _json_column(arr) == want


def test_messages_are_json_dumps_of_clean():
    """Keys that need escaping or contain %, a channel without fields, every field kind."""
    from replicate.io.mcaplog import _clean, _json_messages

    odd_keys = {"%s": np.arange(19.0), 'q"u\\o%te': np.ones(19), "Größe μ": np.zeros(19), "": np.full(19, np.nan),
                "%%d": np.zeros(19, int)}
    fields = dict(_adversarial_columns(), **odd_keys)
    cols = {k: np.asarray(v).tolist() for k, v in fields.items()}
    want = [json.dumps({k: _clean(cols[k][i]) for k in sorted(fields)}, sort_keys=True, allow_nan=False).encode()
            for i in range(19)]
    assert _json_messages("t", fields, 19) == want
    assert _json_messages("t", {}, 3) == [b"{}"] * 3
    with pytest.raises(ValueError, match="t.x has 2 samples, t has 3"):
        _json_messages("t", {"x": np.zeros(2)}, 3)


def test_random_columns_are_json_dumps_of_clean():
    from replicate.io.mcaplog import _clean, _json_column

    rng = np.random.default_rng(12)
    special = np.array(SPECIAL)
    for _ in range(300):
        shape = (int(rng.integers(0, 30)),) + ((int(rng.integers(0, 4)),) if rng.random() < 0.4 else ())
        x = rng.standard_normal(shape) * 10.0 ** rng.integers(-310, 300, size=shape)
        mask = rng.random(shape) < 0.2
        x[mask] = rng.choice(special, size=int(mask.sum()))
        dtype = rng.choice(["f8", "f4", "f2", "i8", "u2", "?"])
        with np.errstate(all="ignore"):
            arr = x.astype(dtype) if dtype[0] == "f" else np.nan_to_num(x, posinf=9, neginf=-9).astype(dtype)
        assert _json_column(arr) == [json.dumps(_clean(v), allow_nan=False) for v in arr.tolist()], (shape, dtype)


def _synthetic(n, topics=3, seed=0):
    """A series like the results' (float fields per topic, a 2-D field, non-finite values) plus
    the odd fields (ints, bools, objects, a topic without fields)."""
    rng = np.random.default_rng(seed)
    t = np.cumsum(rng.random(n)) * 1e-3
    channels = {}
    for j in range(topics):
        x = rng.standard_normal((n, 4)) * 10.0 ** rng.integers(-5, 5, size=(n, 4))
        x[rng.random((n, 4)) < 0.01] = np.nan
        x[rng.random((n, 4)) < 0.005] = -np.inf
        channels[f"/topic{j}"] = {"rho": x[:, 0], "rhodot": x[:, 1], "u": x[:, 2], "w": x[:, 2:], "k": np.arange(n)}
    cols = _adversarial_columns(n)
    odd = ("b", "obj", "i2d", "f2d_none", "ld", "f16")
    channels["/odd"] = {k: cols[k] for k in odd}
    channels["/empty"] = {}
    units = dict({"rho": "rad", "rhodot": "rad/s", "u": "N m", "w": "N m", "k": "1"}, **{k: "1" for k in odd})
    return Series("syn", t, channels, units=units, solver={"method": "syn"}, descriptions={"k": "sample count"})


def _chunk_count(path) -> int:
    from mcap.reader import make_reader

    with open(path, "rb") as fh:
        return len(make_reader(fh).get_summary().chunk_indexes)


META = {"provenance": {"git_commit": "abc", "dirty": False}, "parameters": {"k": 1.5, "s": "x"}, "solver": {}}


@pytest.mark.parametrize("n, chunk_size", [(0, 1 << 20), (1, 1 << 20), (300, 1 << 20), (300, 3000), (500, 64)])
def test_same_bytes_as_old_writer(tmp_path, monkeypatch, n, chunk_size):
    """One chunk, many chunks (a small chunk size for both writers), a chunk per message, no samples."""
    from replicate.io import mcaplog

    monkeypatch.setattr(mcaplog, "CHUNK_SIZE", chunk_size)
    s = _synthetic(n)
    write_series(tmp_path / "new.mcap", s, META, {"config.yaml": b"a: 1\n", "data/x.yaml": b"b: 2\n"})
    old_write_series(tmp_path / "old.mcap", s, META, {"config.yaml": b"a: 1\n", "data/x.yaml": b"b: 2\n"},
                     chunk_size=chunk_size)
    new, old = (tmp_path / "new.mcap").read_bytes(), (tmp_path / "old.mcap").read_bytes()
    assert new == old
    if n > 1:
        chunks = _chunk_count(tmp_path / "old.mcap")
        assert chunks == 1 if chunk_size == 1 << 20 else chunks > 10


def test_same_bytes_as_old_writer_past_the_default_chunk_size(tmp_path):
    """Over 1 MB of messages: several chunks at the real chunk size; no channels at all."""
    s = _synthetic(5000, topics=2, seed=3)
    write_series(tmp_path / "new.mcap", s, META)
    old_write_series(tmp_path / "old.mcap", s, META)
    new = (tmp_path / "new.mcap").read_bytes()
    assert new == (tmp_path / "old.mcap").read_bytes() and _chunk_count(tmp_path / "new.mcap") >= 3
    empty = Series("e", np.zeros(0), {})
    write_series(tmp_path / "e1.mcap", empty, META)
    old_write_series(tmp_path / "e2.mcap", empty, META)
    assert (tmp_path / "e1.mcap").read_bytes() == (tmp_path / "e2.mcap").read_bytes()


@pytest.mark.parametrize("bad", [np.array([1 + 2j, 3j]), np.array(["1.5", "x"]), np.array([{"a": 1}, None])])
def test_unencodable_fields_fail_as_before(tmp_path, bad):
    s = Series("bad", np.arange(2.0), {"/c": {"x": bad}}, units={"x": "1"})
    with pytest.raises((TypeError, ValueError)) as old:
        old_write_series(tmp_path / "old.mcap", s, {})
    with pytest.raises(type(old.value)):
        write_series(tmp_path / "new.mcap", s, {})
    assert not list(tmp_path.iterdir())


def _rebuilt_series(path):
    """The Series, metadata and attachments a log of write_series was written from, recovered
    from the log: JSON floats are exact reprs, null was non-finite, metadata values are the
    strings stored (the writer's own ``time`` record gives the time axis), units and
    descriptions are the schemas' and t is read_log's log_time (exact in [ns])."""
    from pathlib import Path

    from mcap.reader import make_reader

    log = read_log(path)
    with open(path, "rb") as fh:
        schemas = make_reader(fh).get_summary().schemas.values()
    props = {k: p for s in schemas for k, p in json.loads(s.data)["properties"].items()}
    units = {k: p["unit"] for k, p in props.items()}
    notes = {k: p["description"] for k, p in props.items() if "description" in p}
    channels, t = {}, np.zeros(0)
    for topic, cols in log.channels.items():
        cols = dict(cols)
        t = cols.pop("log_time") / 1e9
        channels[topic] = cols
    meta = dict(log.metadata)
    axis = meta.pop("time")["time_axis"]
    return (Series(Path(path).stem, t, channels, units=units, descriptions=notes, time_axis=axis), meta,
            log.attachments)


@pytest.mark.slow
def test_results_rewritten_byte_for_byte(root, tmp_path):
    """Every log under results/ (written by the writer of its day), re-written by write_series
    from its own content: the same bytes."""
    files = [p for p in sorted((root / "results").rglob("*.mcap")) if not p.name.startswith(".")]
    if not files:
        pytest.skip("no results/ logs (run the DAG first)")
    for p in files:
        series, meta, att = _rebuilt_series(p)
        assert all(np.array_equal(c["log_time"], [to_ns(t) for t in series.t]) for c in read_log(p).channels.values())
        assert _raw_times(p) == {(TIME_EPOCH_NS + to_ns(t),) * 2 for t in series.t}, p
        write_series(tmp_path / "a.mcap", series, meta, att)
        assert (tmp_path / "a.mcap").read_bytes() == p.read_bytes(), p


# ------------------------------------------------------------------ issue 32: topics, time epoch, units
def _raw_times(path) -> set:
    """``{(log_time, publish_time)}`` of every message as stored in the file (mcap's own reader)."""
    from mcap.reader import make_reader

    with open(path, "rb") as fh:
        return {(m.log_time, m.publish_time) for _, _, m in make_reader(fh).iter_messages()}


@pytest.mark.parametrize("name, topic", [("n1_tip_mass_x1.5", "/n1_tip_mass_x1p5"), ("nominal", "/nominal"),
                                         ("/forbes2011", "/forbes2011"), ("a.b.c", "/apbpc"), ("/x/y_2", "/x/y_2")])
def test_topic_name_adds_the_slash_and_turns_dots_into_p(name, topic):
    assert topic_name(name) == topic
    assert check_topic(topic) == topic and topic_name(topic) == topic  # the rule is idempotent


@pytest.mark.parametrize("bad", ["tip", "/tip.x", "/a b", "//a", "/a/", "/", "", "/a-b", "/Größe", 3])
def test_check_topic_refuses_a_name_off_the_rule_in_one_line(bad):
    with pytest.raises(TopicError, match="naming rule") as exc:
        check_topic(bad)
    assert "\n" not in str(exc.value)


@pytest.mark.parametrize("name", ["a b", "x-1", "é"])
def test_topic_name_refuses_what_the_rule_cannot_map(name):
    with pytest.raises(TopicError, match="naming rule"):
        topic_name(name)


@pytest.mark.parametrize("channels, units, match", [
    ({"plant": {"x": np.zeros(3)}}, {"x": "m"}, "topic 'plant' breaks the naming rule"),
    ({"/tip_mass_x1.5": {"x": np.zeros(3)}}, {"x": "m"}, "topic '/tip_mass_x1.5' breaks"),
    ({"/p": {"x": np.zeros(3)}}, {}, r"field /p.x has no unit"),
    ({"/p": {"x": np.zeros(3)}}, {"x": ""}, r"field /p.x has no unit"),
    ({"/p": {"x": np.zeros(3)}}, {"x": "-"}, r"field /p.x has no unit"),
    ({"/p": {"a.b": np.zeros(3)}}, {"a.b": "m"}, "field /p.a.b: a field name is an identifier"),
    ({"/p": {"log_time": np.zeros(3)}}, {"log_time": "s"}, "other than log_time"),
])
def test_writer_refuses_a_bad_topic_field_or_unit_and_writes_nothing(tmp_path, channels, units, match):
    with pytest.raises(TopicError, match=match) as exc:
        write_series(tmp_path / "a.mcap", Series("r", np.arange(3.0), channels, units=units), {})
    assert "\n" not in str(exc.value) and not list(tmp_path.iterdir())


def test_time_record_is_the_writers_own(tmp_path):
    with pytest.raises(ValueError, match="'time' is the writer's own"):
        write_series(tmp_path / "a.mcap", _series(), {"time": {"x": 1}})
    assert not list(tmp_path.iterdir())


def test_log_time_is_the_epoch_plus_simulation_time(tmp_path):
    """In the file: log_time = publish_time = 2000-01-01T00:00:00Z + t, the record ``time`` says
    so, attachments sit at the epoch; read_log returns t again."""
    from mcap.reader import make_reader

    s = _series(7)
    write_series(tmp_path / "a.mcap", s, {"provenance": {"x": "1"}}, {"config.yaml": b"a: 1\n"})
    assert TIME_EPOCH_NS == 946_684_800_000_000_000  # 2000-01-01T00:00:00Z (docs/formats.md)
    assert _raw_times(tmp_path / "a.mcap") == {(TIME_EPOCH_NS + to_ns(t),) * 2 for t in s.t}
    with open(tmp_path / "a.mcap", "rb") as fh:
        r = make_reader(fh)
        stats = r.get_summary().statistics
        (att,) = list(r.iter_attachments())
    assert stats.message_start_time == TIME_EPOCH_NS and stats.message_end_time == TIME_EPOCH_NS + to_ns(s.t[-1])
    assert att.log_time == att.create_time == TIME_EPOCH_NS
    log = read_log(tmp_path / "a.mcap")
    assert log.metadata["time"] == {"time_epoch_ns": "946684800000000000", "time_axis": "simulation time [s]"}
    assert list(log.channels["/ctrl"]["log_time"]) == [to_ns(t) for t in s.t]
    assert list(read_log(tmp_path / "a.mcap", metadata=False).channels["/ctrl"]["log_time"]) == [to_ns(t) for t in s.t]
    s2 = Series("s", np.arange(3.0), {"/p": {"x": np.zeros(3)}}, units={"x": "1"}, time_axis="sample index")
    write_series(tmp_path / "b.mcap", s2, {})
    assert read_log(tmp_path / "b.mcap").metadata["time"]["time_axis"] == "sample index"


def _foreign_log(path, meta=None, times=(0, 10, 20)):
    """A log written by mcap's Writer alone (an older log of ours, or another producer)."""
    from mcap.writer import Writer

    with open(path, "wb") as fh:
        w = Writer(fh)
        w.start(profile="", library="other")
        cid = w.register_channel(topic="plain", message_encoding="json", schema_id=0)
        for i, t in enumerate(times):
            w.add_message(cid, log_time=t, publish_time=t, sequence=i, data=json.dumps({"x": i}).encode())
        if meta is not None:
            w.add_metadata("time", meta)
        w.finish()
    return path


def test_a_log_without_the_time_record_has_epoch_zero(tmp_path):
    log = read_log(_foreign_log(tmp_path / "old.mcap"))
    assert log.channels["plain"]["log_time"].tolist() == [0, 10, 20] and log.metadata == {}
    other = read_log(_foreign_log(tmp_path / "o.mcap", {"time_axis": "x"}, times=(5, 6, 7)))
    assert other.channels["plain"]["log_time"].tolist() == [5, 6, 7]  # no time_epoch_ns: epoch 0
    shifted = read_log(_foreign_log(tmp_path / "s.mcap", {"time_epoch_ns": "1000"}, times=(1000, 1010, 1500)))
    assert shifted.channels["plain"]["log_time"].tolist() == [0, 10, 500]


@pytest.mark.parametrize("bad", ["", "abc", "1.5e9", "-5", "99999999999999999999", " 12x"])
def test_a_malformed_epoch_is_a_one_line_error(tmp_path, bad):
    p = _foreign_log(tmp_path / "b.mcap", {"time_epoch_ns": bad})
    for metadata in (True, False):
        with pytest.raises(LogError, match="time_epoch_ns") as exc:
            read_log(p, metadata=metadata)
        assert "\n" not in str(exc.value) and str(p) in str(exc.value)


def _built_logs(root):
    files = [p for p in sorted((root / "results").rglob("*.mcap")) if not p.name.startswith(".")]
    if not files:
        pytest.skip("no results/ logs (run the DAG first)")
    return files


def test_every_built_log_follows_the_topic_rule_and_the_epoch(root):
    """Every log under results/: topics obey the rule, fields are identifiers, the time record
    states the epoch (and samples.mcap its sample-index axis), messages sit at epoch + t."""
    import re

    from mcap.reader import make_reader

    for p in _built_logs(root):
        with open(p, "rb") as fh:
            r = make_reader(fh)
            summary = r.get_summary()
            meta = {m.name: dict(m.metadata) for m in r.iter_metadata()}
        topics = [c.topic for c in summary.channels.values()]
        assert all(check_topic(t) == t for t in topics), (p, topics)
        for s in summary.schemas.values():
            assert all(re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", k) for k in json.loads(s.data)["properties"]), p
        assert meta["time"]["time_epoch_ns"] == str(TIME_EPOCH_NS), p
        want = "sample index" if p.name == "samples.mcap" else "simulation time [s]"
        assert meta["time"]["time_axis"] == want, p
        if summary.statistics.message_count:
            assert summary.statistics.message_start_time >= TIME_EPOCH_NS, p
