"""The struct MCAP reader (replicate.io.mcap_reader, behind mcaplog.read_log) against its
reference: mcap's own StreamReader (chunks broken up by mcap, every CRC checked),
``json.loads`` message by message and the column rules read_log always had (float with
None -> nan, equal-length lists -> 2-D float, else object), kept as ``old_read_log`` in
benchmarks/bench_mcaplog.py (which times the two side by side).

Tolerance: none, exact equality. Both readers decode the same payload bytes with the same
JSON scanner (json.loads' defaults) and build the columns by the same rules, with no
arithmetic in between: the same topics and fields in the same order, the same dtypes and
shapes, bit-identical floats (NaN where the reference has NaN), equal object entries
(compared by repr), equal metadata and attachments. Files: logs written by mcap's Writer
(every compression, with and without the data-section CRC, without chunks), hand-made
files a Writer never writes (records inside and between chunks, redefined channel ids,
white space, BOM and UTF-8 payloads), random mixtures of JSON values, and every log under
results/; and the one-line LogError for what the reference would reject.
"""
import json

import numpy as np
import pytest

from replicate.io.mcap_reader import MAGIC, LogError, data_section_end
from replicate.io.mcaplog import read_log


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
    assert data_section_end(p.read_bytes())[1] is data_crc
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
