"""MCAP run logs: round trip, determinism, atomic writes, one-line errors."""
import json

import numpy as np
import pytest
from numpy.testing import assert_allclose

from replicate.runtime.result import Series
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


# ------------------------------------------------------------------ the fast reader against mcap's own
# read_log walks chunks itself and decodes each channel's JSON in one pass; these tests hold it to
# the reader it replaced, kept in benchmarks/bench_mcaplog.py: mcap's reference StreamReader
# (chunks broken up by mcap, every CRC checked), json.loads message by message, and the column
# rules read_log always had (float with None -> nan, equal-length lists -> 2-D float, else object).

def _reference_log(path, metadata=True):
    import importlib.util
    import sys
    from pathlib import Path

    name = "bench_mcaplog"
    if name not in sys.modules:
        spec = importlib.util.spec_from_file_location(
            name, Path(__file__).resolve().parents[2] / "benchmarks" / "bench_mcaplog.py")
        sys.modules[name] = module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
    return sys.modules[name].old_read_log(path, metadata=metadata)


def _assert_same_log(log, ref):
    assert list(log.channels) == list(ref.channels)
    for topic, cols in ref.channels.items():
        assert list(log.channels[topic]) == list(cols), topic
        for k, want in cols.items():
            got = log.channels[topic][k]
            assert got.dtype == want.dtype and got.shape == want.shape, (topic, k, got.dtype, want.dtype)
            if want.dtype == object:
                assert repr(got.tolist()) == repr(want.tolist()), (topic, k)
            else:
                assert np.array_equal(got, want, equal_nan=want.dtype.kind == "f"), (topic, k)
    assert log.metadata == ref.metadata and list(log.metadata) == list(ref.metadata)
    assert log.attachments == ref.attachments and list(log.attachments) == list(ref.attachments)


def _payload(topic, i, rng):
    """One message of each test channel: scalars with nulls, arrays (a null inside), ragged
    lists, keys missing from some messages, strings and objects, non-ASCII text."""
    x = float(rng.standard_normal())
    if topic == "scalars":
        return {"x": x, "y": None if i % 7 == 3 else x * 1e-300, "n": i, "big": 10 ** 20 + i}
    if topic == "arrays":
        return {"w": [x, None if i % 5 == 0 else -x], "q": [x, 2 * x, 3 * x], "s": x}
    if topic == "ragged":
        return {"v": [x] * (i % 3), "flag": bool(i % 2)}
    if topic == "sparse":
        m = {"a": x}
        if i % 3:
            m["b"] = "text" if i % 4 else 1.5
        if i % 5 == 0:
            m["c"] = {"k": [1, None]}
        return m
    return {"label": "Größe μ" if i % 2 else "plain", "x": x}


TOPICS = ("scalars", "arrays", "ragged", "sparse", "text")


def _messages(n, seed=0):
    """``n`` interleaved ``(topic, log_time, bytes)`` messages over :data:`TOPICS`."""
    rng = np.random.default_rng(seed)
    out = []
    for i in range(n):
        topic = TOPICS[int(rng.integers(0, len(TOPICS)))]
        data = json.dumps(_payload(topic, i, rng), ensure_ascii=topic != "text").encode()
        out.append((topic, 1000 * i + int(rng.integers(0, 999)), data))
    return out


def _write_with_mcap(path, compression, data_crc, n=400, use_chunking=True):
    """A log written by mcap's own Writer: small chunks, one channel without a schema, two
    channels sharing a topic, metadata and an attachment."""
    from mcap.writer import CompressionType, Writer

    with open(path, "wb") as fh:
        w = Writer(fh, chunk_size=700, compression=getattr(CompressionType, compression),
                   enable_data_crcs=data_crc, use_chunking=use_chunking)
        w.start(profile="", library="test-producer")
        cids = {}
        for topic in TOPICS:
            sid = 0 if topic == "text" else w.register_schema(name=topic, encoding="jsonschema", data=b"{}")
            cids[topic] = [w.register_channel(topic=topic, message_encoding="json", schema_id=sid)]
        cids["scalars"].append(w.register_channel(topic="scalars", message_encoding="json", schema_id=0))
        for i, (topic, t, data) in enumerate(_messages(n)):
            w.add_message(cids[topic][i % len(cids[topic])], log_time=t, publish_time=t, data=data, sequence=i)
        w.add_metadata("parameters", {"k": "1.0", "name": "x"})
        w.add_attachment(create_time=0, log_time=0, name="config.yaml", media_type="application/yaml", data=b"a: 1\n")
        w.finish()


@pytest.mark.parametrize("compression", ["ZSTD", "LZ4", "NONE"])
@pytest.mark.parametrize("data_crc", [True, False])
def test_same_log_as_mcap_reference_reader(tmp_path, compression, data_crc):
    p = tmp_path / "a.mcap"
    _write_with_mcap(p, compression, data_crc)
    from replicate.io.mcaplog import _data_section_end

    assert _data_section_end(p.read_bytes())[1] is data_crc
    _assert_same_log(read_log(p), _reference_log(p))
    _assert_same_log(read_log(p, metadata=False), _reference_log(p, metadata=False))
    log = read_log(p)
    assert log.channels["arrays"]["w"].ndim == 2 and log.channels["ragged"]["v"].dtype == object
    assert log.channels["sparse"]["b"].dtype == object and np.isnan(log.channels["scalars"]["y"]).any()


def test_same_log_without_chunks(tmp_path):
    p = tmp_path / "a.mcap"
    _write_with_mcap(p, "NONE", False, use_chunking=False)
    _assert_same_log(read_log(p), _reference_log(p))


# a hand-made file: what mcap's Writer never writes, but other producers may
def _record_bytes(rec):
    from mcap.data_stream import RecordBuilder

    b = RecordBuilder()
    rec.write(b)
    return b.end()


def _chunk(records, compression):
    import zlib

    from mcap.records import Chunk

    body = b"".join(_record_bytes(r) for r in records)
    if compression == "zstd":
        import zstandard

        data = zstandard.compress(body)
    elif compression == "lz4":
        import lz4.frame

        data = lz4.frame.compress(body)
    else:
        data = body
    return Chunk(compression=compression, data=data, message_start_time=0, message_end_time=0,
                 uncompressed_crc=zlib.crc32(body), uncompressed_size=len(body))


def _handmade(path, items, data_crc=True, footer=True):
    """``items``: records (written at the top level) and lists ``[compression, record, ...]`` (a chunk)."""
    import zlib

    from mcap.records import DataEnd, Footer, Header

    from replicate.io.mcaplog import MAGIC

    out = MAGIC + _record_bytes(Header(profile="", library="handmade"))
    for it in items:
        out += _record_bytes(_chunk(it[1:], it[0]) if isinstance(it, list) else it)
    out += _record_bytes(DataEnd(data_section_crc=zlib.crc32(out) if data_crc else 0))
    if footer:
        out += _record_bytes(Footer(summary_start=0, summary_offset_start=0, summary_crc=0)) + MAGIC
    path.write_bytes(out)
    return path


def _ch(cid, topic, schema_id=0, encoding="json"):
    from mcap.records import Channel

    return Channel(id=cid, topic=topic, message_encoding=encoding, metadata={}, schema_id=schema_id)


def _msg(cid, t, data):
    from mcap.records import Message

    return Message(channel_id=cid, log_time=t, data=data if isinstance(data, bytes) else json.dumps(data).encode(),
                   publish_time=t, sequence=0)


@pytest.mark.parametrize("data_crc", [True, False])
def test_messages_inside_and_outside_chunks(tmp_path, data_crc):
    """Channels declared inside a chunk, messages before, between and after chunks, an id
    redefined to another topic, payloads with white space, a BOM or UTF-8 text (the
    per-message path), and metadata between chunks."""
    from mcap.records import Metadata, Schema

    items = [Schema(id=1, name="s", encoding="jsonschema", data=b"{}"), _ch(1, "a", 1), _msg(1, 0, {"x": 1.0}),
             ["zstd", _ch(2, "b"), _msg(2, 1, {"y": [1, 2]}), _msg(1, 2, {"x": None}), _msg(2, 3, {"y": [3, None]})],
             _msg(2, 4, {"y": [5, 6]}), Metadata(name="m", metadata={"k": "v"}),
             ["lz4", _msg(1, 5, b' {"x": 2.5} '), _msg(1, 6, b'\xef\xbb\xbf{"x": 3}'), _ch(1, "c")],
             ["", _msg(1, 7, '{"z": "\u00e9t\u00e9"}'.encode()), _msg(1, 8, {"z": "ascii"})],
             _msg(1, 9, {"z": "last"})]
    p = _handmade(tmp_path / "h.mcap", items, data_crc=data_crc)
    log = read_log(p)
    _assert_same_log(log, _reference_log(p))
    assert list(log.channels) == ["a", "b", "c"]
    x = log.channels["a"]["x"]
    assert x[[0, 2, 3]].tolist() == [1.0, 2.5, 3.0] and np.isnan(x[1])
    assert log.channels["c"]["z"].tolist() == ["été", "ascii", "last"]
    assert log.metadata == {"m": {"k": "v"}}


def test_random_values_follow_the_column_rules(tmp_path):
    """Many channels, each one field of a random mix of JSON values (absent in some messages):
    the same dtypes, shapes and values as the reference rules."""
    rng = np.random.default_rng(7)
    pool = [1.5, -2, None, True, [1.0, 2.0], [1, None], [3.0], [[1.0]], [], "s", "1.5", {"k": 1}, {"1": 2},
            10 ** 30, 1e300, "ab", [1, "x"], [None, None]]
    items, cid = [], 0
    for _ in range(300):
        cid += 1
        kinds = rng.choice(len(pool), size=int(rng.integers(1, 4)), replace=False)
        chunk = ["none", _ch(cid, f"t{cid}")]
        for i in range(int(rng.integers(1, 6))):
            j = int(rng.choice(kinds))
            chunk.append(_msg(cid, i, {} if rng.random() < 0.15 else {"v": pool[j]}))
        items.append(chunk)
    p = _handmade(tmp_path / "r.mcap", items)
    _assert_same_log(read_log(p), _reference_log(p))


def _rejected(path, match):
    with pytest.raises(LogError, match=match) as exc:
        read_log(path)
    assert "\n" not in str(exc.value) and str(path) in str(exc.value)
    return str(exc.value)


def test_non_json_message_is_named(tmp_path):
    p = _handmade(tmp_path / "j.mcap", [["zstd", _ch(1, "a"), _msg(1, 0, {"x": 1}), _msg(1, 1, b'{"x": 1,}')]])
    assert "channel a, message 1" in _rejected(p, "not a readable MCAP log")


def test_payloads_valid_only_when_joined_are_rejected(tmp_path):
    """Each payload is invalid alone, but joined with commas they read as three objects."""
    bad = [b'{"a":1},{"a":2}', b'{"s":"}', b'{"}']
    p = _handmade(tmp_path / "j.mcap", [["none", _ch(1, "a")] + [_msg(1, i, b) for i, b in enumerate(bad)]])
    assert "channel a, message 0" in _rejected(p, "JSONDecodeError")
    p = _handmade(tmp_path / "k.mcap", [["none", _ch(1, "a"), _msg(1, 0, b"1"), _msg(1, 1, b"{}")]])
    _rejected(p, "non-object JSON")


@pytest.mark.parametrize("items, match", [
    ([_ch(1, "a", schema_id=4)], "unknown schema 4"),
    ([_ch(1, "a", encoding="ros1msg")], "not json"),
    ([["zstd", _msg(3, 0, {"x": 1})]], "unknown channel 3"),
    ([_msg(3, 0, {"x": 1})], "unknown channel 3"),
])
def test_bad_channels_are_rejected(tmp_path, items, match):
    _rejected(_handmade(tmp_path / "c.mcap", items), match)


def test_without_data_crc_chunk_crc_and_footer_are_checked(tmp_path):
    items = [["none", _ch(1, "a"), _msg(1, 0, {"x": 1.0}), _msg(1, 1, {"x": 2.0})]]
    data = _handmade(tmp_path / "a.mcap", items, data_crc=False).read_bytes()
    i = data.index(b'{"x": 2.0}')
    (tmp_path / "b.mcap").write_bytes(data[:i + 6] + b"3" + data[i + 7:])
    _rejected(tmp_path / "b.mcap", "crc validation failed in Chunk")
    _rejected(_handmade(tmp_path / "c.mcap", items, data_crc=False, footer=False), "no footer")
    (tmp_path / "d.mcap").write_bytes(data[:-3])
    _rejected(tmp_path / "d.mcap", "magic")
    with_crc = _handmade(tmp_path / "e.mcap", items, footer=False)
    assert read_log(with_crc).channels["a"]["x"].tolist() == [1.0, 2.0]  # the summary is not needed


def test_record_longer_than_its_field_claims_is_rejected(tmp_path):
    """A metadata record whose map length runs past the record: an error, not a read into the
    next record."""
    import struct

    from mcap.records import Metadata

    data = bytearray(_handmade(tmp_path / "a.mcap", [Metadata(name="m", metadata={"k": "v"})],
                               data_crc=False).read_bytes())
    i = data.index(b"\x01\x00\x00\x00m") + 5  # the map's byte length follows the name
    data[i:i + 4] = struct.pack("<I", 200)
    (tmp_path / "b.mcap").write_bytes(bytes(data))
    _rejected(tmp_path / "b.mcap", "not a readable")


@pytest.mark.slow
def test_results_read_as_mcap_reads_them(root):
    """Every log under results/ (when the DAG has run): the same Log as mcap's reference reader."""
    files = [p for p in sorted((root / "results").rglob("*.mcap")) if not p.name.startswith(".")]
    if not files:
        pytest.skip("no results/ logs (run the DAG first)")
    for p in files:
        _assert_same_log(read_log(p), _reference_log(p))
        assert read_log(p, metadata=False).metadata == {}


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

    from replicate.io.mcaplog import LIBRARY, PROFILE, _clean, _schema, atomic_write_bytes

    buf = io.BytesIO()
    writer = Writer(buf, compression=CompressionType.ZSTD, chunk_size=chunk_size, enable_data_crcs=True)
    writer.start(profile=PROFILE, library=LIBRARY)
    t_ns = [to_ns(t) for t in np.asarray(series.t, dtype=float)]
    for topic in sorted(series.channels):
        fields = series.channels[topic]
        keys = sorted(fields)
        sid = writer.register_schema(name=topic, encoding="jsonschema", data=_schema(topic, fields, series.units))
        cid = writer.register_channel(topic=topic, message_encoding="json", schema_id=sid)
        cols = {k: np.asarray(fields[k]).tolist() for k in keys}
        for i, ns in enumerate(t_ns):
            msg = {k: _clean(cols[k][i]) for k in keys}
            writer.add_message(cid, log_time=ns, publish_time=ns, sequence=i,
                               data=json.dumps(msg, sort_keys=True, allow_nan=False).encode())
    for name in sorted(metadata):
        rec = metadata[name]
        writer.add_metadata(name, {k: v if isinstance(v, str) else json.dumps(v, sort_keys=True, default=str)
                                   for k, v in sorted(rec.items())})
    for name in sorted(attachments):
        writer.add_attachment(create_time=0, log_time=0, name=name, media_type="application/yaml",
                              data=attachments[name])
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
        channels[f"topic{j}"] = {"rho": x[:, 0], "rhodot": x[:, 1], "u": x[:, 2], "w": x[:, 2:], "k": np.arange(n)}
    cols = _adversarial_columns(n)
    channels["odd"] = {k: cols[k] for k in ("b", "obj", "i2d", "f2d_none", "ld", "f16")}
    channels["empty"] = {}
    return Series("syn", t, channels, units={"rho": "rad", "u": "N m"}, solver={"method": "syn"})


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
    s = Series("bad", np.arange(2.0), {"c": {"x": bad}})
    with pytest.raises((TypeError, ValueError)) as old:
        old_write_series(tmp_path / "old.mcap", s, {})
    with pytest.raises(type(old.value)):
        write_series(tmp_path / "new.mcap", s, {})
    assert not list(tmp_path.iterdir())


def _rebuilt_series(path):
    """The Series, metadata and attachments a log of write_series was written from, recovered
    from the log: JSON floats are exact reprs, null was non-finite, metadata values are the
    strings stored, units are the schemas' descriptions and t is log_time (exact in [ns])."""
    from pathlib import Path

    from mcap.reader import make_reader

    log = read_log(path)
    with open(path, "rb") as fh:
        schemas = make_reader(fh).get_summary().schemas.values()
    units = {k: p["description"] for s in schemas for k, p in json.loads(s.data)["properties"].items()}
    channels, t = {}, np.zeros(0)
    for topic, cols in log.channels.items():
        cols = dict(cols)
        t = cols.pop("log_time") / 1e9
        channels[topic] = cols
    return Series(Path(path).stem, t, channels, units=units), log.metadata, log.attachments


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
        write_series(tmp_path / "a.mcap", series, meta, att)
        assert (tmp_path / "a.mcap").read_bytes() == p.read_bytes(), p
