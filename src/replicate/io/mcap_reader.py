"""The struct reader of MCAP logs behind :func:`replicate.io.mcaplog.read_log` (issue 12:
the reader of every result and figure job that reads a run log).

One pass over the data section in file order: the top-level records are walked by their
``(opcode, length)`` headers (:func:`data_section_end`, which also checks the data-section
CRC before anything is decoded), Message records are unpacked with one ``struct`` call each
(the hot path), every other record is parsed by mcap's own record classes from its bytes
alone, chunks are decompressed and CRC-checked as mcap does; each channel's JSON payloads
are decoded in one scan (``json.loads``' scanner from each payload's known offset, falling
back to ``json.loads`` per message), and the columns are built in one pass over the
messages. ``log_time`` is returned relative to the epoch the file states in its metadata
record ``time`` (key ``time_epoch_ns``, :data:`TIME_RECORD`, :data:`EPOCH_KEY`; the pipeline's
logs are written at 2000-01-01T00:00:00Z plus simulation time, :mod:`replicate.io.mcaplog`);
a file without that record has epoch 0 (older logs, other producers), and is read as before.

Reference: mcap's pure-Python ``mcap.stream_reader.StreamReader`` (every record and CRC
checked by mcap), ``json.loads`` once per message, and the column rules read_log always
had (float with None -> nan, equal-length lists -> 2-D float, else object), kept as
``old_read_log`` in benchmarks/bench_mcaplog.py. tests/io/test_mcap_reader.py holds this
reader to it exactly (the same channels, fields, dtypes, shapes, values, metadata and
attachments, in the same order); the benchmark times the two side by side.
"""
from __future__ import annotations

import gc
import io
import itertools
import json
import operator
import struct
from pathlib import Path

import numpy as np

from replicate.errors import InputError

__all__ = ["LogError", "MAGIC", "TIME_RECORD", "EPOCH_KEY", "data_section_end", "read"]

#: The metadata record, and its key, that states the epoch of a log's ``log_time`` [ns since
#: 1970-01-01T00:00:00Z, a decimal integer string]; ``read`` subtracts it from every log_time.
TIME_RECORD, EPOCH_KEY = "time", "time_epoch_ns"


class LogError(InputError):
    """A log that cannot be read (missing, truncated, corrupt, not JSON)."""


MAGIC = b"\x89MCAP0\r\n"
_OP_DATA_END, _OP_FOOTER = 0x0F, 0x02


def data_section_end(data: bytes) -> tuple[int, bool]:
    """Walk the top-level records (opcode, length) up to DataEnd without decoding them.

    Returns the offset just past DataEnd and whether its data-section CRC was checked
    (it is 0 when the producer did not compute one). Raises ``ValueError`` for a bad
    magic, a record that overruns the file (truncation) or a CRC mismatch, before any
    chunk is decompressed, so a corrupted length field cannot trigger a huge allocation.
    """
    import struct
    import zlib

    if len(data) < len(MAGIC) or data[:len(MAGIC)] != MAGIC:
        raise ValueError("bad magic (not an MCAP file)")
    pos, n = len(MAGIC), len(data)
    while True:
        if pos + 9 > n:
            raise ValueError(f"truncated at byte {pos} of {n} (no DataEnd record)")
        opcode = data[pos]
        (length,) = struct.unpack_from("<Q", data, pos + 1)
        end = pos + 9 + length
        if end > n:
            raise ValueError(f"record (opcode 0x{opcode:02x}) at byte {pos} runs past the end of the file ({n} bytes)")
        if opcode == _OP_FOOTER:
            raise ValueError(f"footer at byte {pos} before any DataEnd record")
        if opcode == _OP_DATA_END:
            if length < 4:
                raise ValueError(f"DataEnd record at byte {pos} is {length} bytes long")
            (crc,) = struct.unpack_from("<I", data, pos + 9)
            if crc != 0 and zlib.crc32(data[:pos]) != crc:
                raise ValueError(f"data section CRC mismatch (stored {crc:#010x}, computed {zlib.crc32(data[:pos]):#010x})")
            return end, crc != 0
        pos = end


def read(path, *, metadata: bool = True) -> tuple[dict, dict, dict]:
    """Read and decode an MCAP log with JSON messages (any producer, not only ours):
    ``(channels, metadata, attachments)``, the fields of :class:`replicate.io.mcaplog.Log`.

    One pass over the data section in file order. When the file carries a data-section
    CRC (ours always do) it is checked before anything is decoded, so every returned
    message, metadata record and attachment is exactly what was written; the summary
    section is not needed (a damaged summary or footer after an intact data section is
    recovered). Without that CRC, chunk CRCs are checked and the file must be complete
    through its footer. Message indexes are not read (messages are taken in file order).

    ``channels[topic]`` is ``{"log_time": int64 array [ns], field: array, ...}`` (``log_time``
    minus the epoch of the metadata record ``time``, key ``time_epoch_ns``: 0 without one), in
    the order of each topic's first message, fields sorted; a field is float (JSON null -> nan), else a
    2-D float array of equal-length lists, else object; ``metadata`` and ``attachments`` are
    empty unless ``metadata``.

    Raises
    ------
    LogError
        One-line message for a missing, truncated, corrupt or non-JSON file.
    """
    path = Path(path)
    if not path.is_file():
        raise LogError(f"{path}: no such file")
    gc_enabled = gc.isenabled()
    gc.disable()  # a log decodes to many acyclic dicts and lists: collecting would only rescan them
    try:
        return _read(path, metadata)
    finally:
        if gc_enabled:
            gc.enable()


def _read(path: Path, metadata: bool) -> tuple[dict, dict, dict]:
    try:
        data = path.read_bytes()
        data_end, crc_checked = data_section_end(data)
        walk = _Walk(path, data, crc_checked, metadata)
        walk.top_level(data_end)
        raw = {topic: _decode_json(path, topic, payloads) for topic, (_, payloads) in walk.topics.items()}
        times = {topic: t for topic, (t, _) in walk.topics.items()}
    except LogError:
        raise
    except Exception as exc:  # McapError, zstd, struct, decode, allocation errors: many types, one message
        msg = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise LogError(f"{path}: not a readable MCAP log ({type(exc).__name__}: {msg[:160]})") from None
    try:
        return _columns(raw, times, path, walk.epoch), walk.meta, walk.att
    except (TypeError, ValueError, OverflowError) as exc:  # only for logs without a CRC: ours are verified
        raise LogError(f"{path}: messages do not form columns ({type(exc).__name__}: {str(exc)[:160]})") from None


# --------------------------------------------------------------------------- record walk
# Message records are unpacked here (the hot path: one struct call per message); every other
# record is parsed with mcap's own record classes, from its bytes alone (a body that claims
# more than its record length is an error, not a read into the next record).
_OP_SCHEMA, _OP_CHANNEL, _OP_MESSAGE, _OP_MESSAGE_INDEX = 0x03, 0x04, 0x05, 0x07
_RECORD = struct.Struct("<BQ")  # opcode, record length
_MESSAGE = struct.Struct("<BQHIQQ")  # opcode, length, channel_id, sequence, log_time, publish_time
_MESSAGE_HEAD = 22  # bytes of a Message record before its data


class _Walk:
    """One pass over an MCAP file's records: messages gathered per topic, in file order.

    ``topics[topic] = (log_times, payloads)`` (lists, in the order of each topic's first
    message, as a reader going message by message would build them); ``meta`` and ``att``
    hold metadata records and attachments when ``metadata`` is true; ``epoch`` is the
    ``time_epoch_ns`` of a ``time`` metadata record (read whether or not ``metadata``), else 0.
    """

    def __init__(self, path: Path, data: bytes, crc_checked: bool, metadata: bool):
        self.path, self.data, self.crc_checked, self.metadata = path, data, crc_checked, metadata
        self.schema_ids: set[int] = set()
        self.channel_topic: dict[int, str] = {}
        self.by_channel: dict[int, tuple[list, list]] = {}  # channel id -> its topic's lists
        self.topics: dict[str, tuple[list, list]] = {}
        self.meta: dict = {}
        self.att: dict = {}
        self.epoch = 0
        from mcap import records as r

        #: the record types mcap's StreamReader parses (MessageIndex aside), by opcode
        self.classes = {0x01: r.Header, 0x02: r.Footer, 0x03: r.Schema, 0x04: r.Channel, 0x06: r.Chunk,
                        0x08: r.ChunkIndex, 0x09: r.Attachment, 0x0A: r.AttachmentIndex, 0x0B: r.Statistics,
                        0x0C: r.Metadata, 0x0D: r.MetadataIndex, 0x0E: r.SummaryOffset, 0x0F: r.DataEnd}

    def top_level(self, data_end: int) -> None:
        """Walk the data section (through DataEnd when its CRC was checked, else through
        the footer, which must be followed by the closing magic)."""
        data = self.data
        if self.crc_checked:
            self.records(data, len(MAGIC), data_end, "file")
            return
        footer_end = self.records(data, len(MAGIC), len(data), "file")
        if footer_end is None:
            raise ValueError(f"no footer record in {len(data)} bytes")
        if data[footer_end:footer_end + len(MAGIC)] != MAGIC:
            raise ValueError(f"no closing magic after the footer (byte {footer_end} of {len(data)})")

    def records(self, buf: bytes, pos: int, stop: int, where: str, in_chunk: bool = False) -> int | None:
        """Records of ``buf[pos:stop]``; returns the offset past a top-level Footer, if any."""
        unpack_message, unpack_record = _MESSAGE.unpack_from, _RECORD.unpack_from
        by_channel, op_message, head = self.by_channel, _OP_MESSAGE, 9 + _MESSAGE_HEAD
        while pos < stop:
            if pos + head <= stop:
                opcode, length, channel_id, _, log_time, _ = unpack_message(buf, pos)
            elif pos + 9 <= stop:
                opcode, length = unpack_record(buf, pos)
            else:
                raise ValueError(f"record header at byte {pos} runs past the end of the {where} ({stop} bytes)")
            end = pos + 9 + length
            if end > stop:
                raise ValueError(f"record (opcode 0x{opcode:02x}) at byte {pos} runs past the end of the {where} "
                                 f"({stop} bytes)")
            if opcode == op_message:
                if length < _MESSAGE_HEAD:
                    raise ValueError(f"message record at byte {pos} of the {where} is {length} bytes long")
                try:
                    log_times, payloads = by_channel[channel_id]
                except KeyError:
                    log_times, payloads = self._sink(channel_id)
                log_times.append(log_time)
                payloads.append(buf[pos + head:end])
            elif in_chunk:
                if opcode in (_OP_SCHEMA, _OP_CHANNEL):  # a chunk holds no other record type mcap reads
                    self._record(opcode, buf, pos, end)
            elif opcode == _OP_FOOTER:
                self._record(opcode, buf, pos, end)
                return end
            elif opcode != _OP_MESSAGE_INDEX:  # message indexes: not needed for a pass in file order
                self._record(opcode, buf, pos, end)
            pos = end
        return None

    def _sink(self, channel_id: int) -> tuple[list, list]:
        topic = self.channel_topic.get(channel_id)
        if topic is None:
            raise LogError(f"{self.path}: message refers to unknown channel {channel_id}")
        sink = self.topics.get(topic)
        if sink is None:
            sink = self.topics[topic] = ([], [])
        self.by_channel[channel_id] = sink
        return sink

    def _record(self, opcode: int, buf: bytes, pos: int, end: int) -> None:
        from mcap import records as r
        from mcap.data_stream import ReadDataStream

        cls = self.classes.get(opcode)
        if cls is None:
            return  # unknown record type: skipped, as the spec asks
        rec = cls.read(ReadDataStream(_Body(buf[pos + 9:end])))
        if isinstance(rec, r.Schema):
            self.schema_ids.add(rec.id)
        elif isinstance(rec, r.Channel):
            if rec.schema_id != 0 and rec.schema_id not in self.schema_ids:
                raise LogError(f"{self.path}: channel {rec.topic!r} refers to unknown schema {rec.schema_id}")
            if rec.message_encoding != "json":
                raise LogError(f"{self.path}: channel {rec.topic} is {rec.message_encoding!r}, not json")
            self.channel_topic[rec.id] = rec.topic
            self.by_channel.pop(rec.id, None)  # a redefined id: later messages go to its new topic
        elif isinstance(rec, r.Chunk):
            chunk = _chunk_data(rec)
            self.records(chunk, 0, len(chunk), f"chunk at byte {pos}", in_chunk=True)
        elif isinstance(rec, r.Metadata):
            if rec.name == TIME_RECORD and EPOCH_KEY in rec.metadata:
                self.epoch = _epoch(self.path, rec.metadata[EPOCH_KEY])
            if self.metadata:
                self.meta[rec.name] = dict(rec.metadata)
        elif isinstance(rec, r.Attachment):
            if self.metadata:
                self.att[rec.name] = bytes(rec.data)
        elif isinstance(rec, r.DataEnd) and not self.crc_checked and rec.data_section_crc != 0:
            import zlib  # a second DataEnd of a file whose first one carried no CRC

            crc = zlib.crc32(self.data[:pos])
            if crc != rec.data_section_crc:
                raise ValueError(f"data section CRC mismatch (stored {rec.data_section_crc:#010x}, "
                                 f"computed {crc:#010x})")


def _epoch(path: Path, text: str) -> int:
    """``time_epoch_ns`` of a ``time`` metadata record: a decimal integer in [0, 2**63)."""
    try:
        epoch = int(text) if text.strip().isdigit() else None
    except ValueError:
        epoch = None
    if epoch is None or epoch >= 2 ** 63:
        raise LogError(f"{path}: metadata record {TIME_RECORD!r}: {EPOCH_KEY} = {text[:40]!r} is not an integer "
                       "number of ns in [0, 2**63)")
    return epoch


class _Body(io.BytesIO):
    """One record's bytes; a field that claims more bytes than the record has is an error
    (a plain stream would return fewer bytes, or read on into the next record)."""

    def read(self, size=-1):
        out = super().read(size)
        if size is not None and 0 <= size != len(out):
            raise EOFError(f"record field of {size} bytes runs past the end of its record")
        return out


def _chunk_data(chunk) -> bytes:
    """A chunk's records, decompressed and CRC-checked as ``mcap.stream_reader.get_chunk_data_stream``
    does (zstd, lz4, else stored; the uncompressed CRC when it is not 0)."""
    import zlib

    from mcap.exceptions import UnsupportedCompressionError
    from mcap.stream_reader import CRCValidationError

    if chunk.compression == "zstd":
        try:
            import zstandard
        except ImportError:
            raise UnsupportedCompressionError("zstandard") from None
        data = zstandard.decompress(chunk.data, chunk.uncompressed_size)
    elif chunk.compression == "lz4":
        try:
            import lz4.frame
        except ImportError:
            raise UnsupportedCompressionError("lz4") from None
        data = lz4.frame.decompress(chunk.data)
    else:
        data = chunk.data
    if chunk.uncompressed_crc != 0:
        crc = zlib.crc32(data)
        if crc != chunk.uncompressed_crc:
            raise CRCValidationError(expected=chunk.uncompressed_crc, actual=crc, record=chunk)
    return data


# --------------------------------------------------------------------------- JSON, columns
_SCAN = json.JSONDecoder().scan_once  # the scanner json.loads uses, with json.loads' defaults


def _decode_json(path, topic: str, payloads: list) -> list:
    """The messages of one channel, each exactly as ``json.loads(payload)`` decodes it.

    Fast path: the payloads joined by commas (ASCII text, as ours always are), scanned
    message by message from its known offset; a message whose value does not end exactly
    at its payload's end (leading or trailing white space, a non-JSON payload) sends the
    whole channel to ``json.loads`` message by message, which also names a bad message.
    """
    n = len(payloads)
    joined = b",".join(payloads)
    if joined.isascii():
        lens = np.fromiter(map(len, payloads), dtype=np.int64, count=n)
        ends = np.cumsum(lens) + np.arange(n)
        starts = (ends - lens).tolist()
        text = joined.decode("ascii")
        try:
            # a StopIteration from the scanner (no value at an offset) ends the map early
            scanned = list(map(_SCAN, itertools.repeat(text, n), starts))
        except (ValueError, RecursionError):
            scanned = []
        if len(scanned) == n:
            objs, got = zip(*scanned) if n else ((), ())
            if list(got) == ends.tolist():
                return list(objs)
    objs = []
    for i, payload in enumerate(payloads):
        try:
            objs.append(json.loads(payload))
        except Exception as exc:  # JSONDecodeError, UnicodeDecodeError, RecursionError
            msg = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
            raise LogError(f"{path}: not a readable MCAP log (channel {topic}, message {i}: "
                           f"{type(exc).__name__}: {msg[:160]})") from None
    return objs


def _column(vals: list) -> np.ndarray:
    """One field over all messages: float (None -> nan), else a 2-D float array of equal-length
    lists, else object."""
    try:
        return np.asarray(vals, dtype=float)  # numpy turns None into nan
    except (TypeError, ValueError):
        try:
            return np.asarray([[np.nan if x is None else x for x in v] for v in vals], dtype=float)
        except (TypeError, ValueError):
            return np.asarray(vals, dtype=object)


def _columns(raw: dict, times: dict, path, epoch: int = 0) -> dict:
    """``{topic: {"log_time": int64 array, field: float (or object) array}}`` from decoded messages,
    ``log_time`` minus ``epoch``."""
    channels = {}
    for topic, msgs in raw.items():
        if not set(map(type, msgs)) <= {dict}:
            raise LogError(f"{path}: channel {topic} has non-object JSON messages")
        log_time = np.asarray(times[topic], dtype=np.int64)
        cols = {"log_time": log_time - epoch if epoch else log_time}
        keys = sorted(msgs[0]) if msgs else []
        try:  # every message with the same keys (ours): one pass over the messages for all fields
            if set(map(len, msgs)) != {len(keys)} or not keys:
                raise KeyError
            rows = list(map(operator.itemgetter(*keys), msgs))
            fields = zip(*rows) if len(keys) > 1 else (rows,)
        except KeyError:  # a field missing from some message: None there
            keys = sorted(set().union(*[m.keys() for m in msgs])) if msgs else []
            fields = ([m.get(k) for m in msgs] for k in keys)
        for k, vals in zip(keys, fields):
            cols[k] = _column(list(vals))
        channels[topic] = cols
    return channels
