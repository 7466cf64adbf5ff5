"""Run logs: one simulated run per MCAP file (DESIGN.md, File formats).

Each channel carries JSON messages with a ``jsonschema`` schema, one message per sample
with flat scalar fields (small arrays where a vector is natural); ``log_time`` is the
simulation time in integer nanoseconds; chunks are zstd-compressed; metadata records
``provenance`` and ``parameters`` (and ``solver``) describe the run; attachments carry the
exact config used. Files are written to a temporary name in the same directory and
renamed, so a final path never holds a half-written log.
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from replicate.errors import InputError
from replicate.io.atomic import atomic_write_bytes  # noqa: F401  (one writer; re-exported)

__all__ = ["LIBRARY", "LogError", "Log", "write_series", "read_log", "to_ns", "atomic_write_bytes"]

#: Fixed writer library string: no version, so two runs give identical bytes of records.
LIBRARY = "replicate-mcaplog"
PROFILE = ""


class LogError(InputError):
    """A log that cannot be read (missing, truncated, corrupt, not JSON)."""


def to_ns(t: float) -> int:
    """Simulation time [s] to integer nanoseconds (rounded, deterministic)."""
    return int(round(float(t) * 1e9))


def _clean(x):
    """JSON-safe value: non-finite floats become None (JSON has no infinity)."""
    if isinstance(x, (list, tuple, np.ndarray)):
        return [_clean(v) for v in x]
    if isinstance(x, (bool, np.bool_)):
        return bool(x)
    if isinstance(x, (int, np.integer)):
        return int(x)
    x = float(x)
    return x if math.isfinite(x) else None


def _schema(topic: str, fields: Mapping[str, np.ndarray], units: Mapping[str, str]) -> bytes:
    props = {}
    for key, arr in fields.items():
        unit = units.get(key, "")
        num = {"type": ["number", "null"]}
        if np.ndim(arr) > 1:
            props[key] = {"type": "array", "items": num, "description": unit}
        else:
            props[key] = dict(num, description=unit)
    schema = {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "title": topic,
        "type": "object",
        "properties": props,
        "required": sorted(props),
    }
    return json.dumps(schema, sort_keys=True).encode()


def write_series(path, series, metadata: Mapping[str, Mapping[str, Any]], attachments: Mapping[str, bytes] = ()):
    """Write one :class:`~replicate.core.result.Series` to an MCAP file, atomically.

    Parameters
    ----------
    path : path-like
    series : Series
    metadata : mapping
        ``{record name: {key: value}}``; values are JSON-encoded when not strings.
    attachments : mapping
        ``{name: bytes}`` (e.g. the config used), stored with ``create_time = 0``.
    """
    import io

    from mcap.writer import CompressionType, Writer

    buf = io.BytesIO()
    # data-section CRC on: every record before DataEnd (metadata and attachments included, not
    # only chunks) is covered, so read_log detects any corruption of what it returns
    writer = Writer(buf, compression=CompressionType.ZSTD, chunk_size=1 << 20, enable_data_crcs=True)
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


@dataclass(frozen=True)
class Log:
    """A decoded MCAP log.

    ``channels[topic]`` is ``{"log_time": int array [ns], field: array, ...}``.
    """

    channels: dict
    metadata: dict
    attachments: dict

    def field(self, topic: str, name: str) -> np.ndarray:
        try:
            return self.channels[topic][name]
        except KeyError:
            raise LogError(f"log has no field {topic}.{name}") from None


MAGIC = b"\x89MCAP0\r\n"
_OP_DATA_END, _OP_FOOTER = 0x0F, 0x02


def _data_section_end(data: bytes) -> tuple[int, bool]:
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


def read_log(path, *, metadata: bool = True) -> Log:
    """Read and decode an MCAP log with JSON messages (any producer, not only ours).

    One pass over the data section in file order. When the file carries a data-section
    CRC (ours always do) it is checked before anything is decoded, so every returned
    message, metadata record and attachment is exactly what was written; the summary
    section is not needed (a damaged summary or footer after an intact data section is
    recovered). Without that CRC, chunk CRCs are checked and the file must be complete
    through its footer.

    Raises
    ------
    LogError
        One-line message for a missing, truncated, corrupt or non-JSON file.
    """
    import io

    from mcap.records import Attachment, Channel, DataEnd, Message, Metadata, Schema
    from mcap.stream_reader import StreamReader

    path = Path(path)
    if not path.is_file():
        raise LogError(f"{path}: no such file")
    raw: dict[str, list] = {}
    times: dict[str, list] = {}
    meta, att = {}, {}
    try:
        data = path.read_bytes()
        data_end, crc_checked = _data_section_end(data)
        channels_by_id: dict[int, Channel] = {}
        schema_ids: set[int] = set()
        reader = StreamReader(io.BytesIO(data if not crc_checked else data[:data_end]), validate_crcs=True,
                              record_size_limit=len(data))
        records = reader.records
        for rec in records:
            if isinstance(rec, Schema):
                schema_ids.add(rec.id)
            elif isinstance(rec, Channel):
                if rec.schema_id != 0 and rec.schema_id not in schema_ids:
                    raise LogError(f"{path}: channel {rec.topic!r} refers to unknown schema {rec.schema_id}")
                if rec.message_encoding != "json":
                    raise LogError(f"{path}: channel {rec.topic} is {rec.message_encoding!r}, not json")
                channels_by_id[rec.id] = rec
            elif isinstance(rec, Message):
                channel = channels_by_id.get(rec.channel_id)
                if channel is None:
                    raise LogError(f"{path}: message refers to unknown channel {rec.channel_id}")
                raw.setdefault(channel.topic, []).append(json.loads(rec.data))
                times.setdefault(channel.topic, []).append(rec.log_time)
            elif isinstance(rec, Metadata):
                if metadata:
                    meta[rec.name] = dict(rec.metadata)
            elif isinstance(rec, Attachment):
                if metadata:
                    att[rec.name] = bytes(rec.data)
            elif isinstance(rec, DataEnd) and crc_checked:
                break
    except LogError:
        raise
    except Exception as exc:  # McapError, zstd, struct, decode, allocation errors: many types, one message
        msg = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise LogError(f"{path}: not a readable MCAP log ({type(exc).__name__}: {msg[:160]})") from None
    try:
        return Log(channels=_columns(raw, times, path), metadata=meta, attachments=att)
    except (TypeError, ValueError, OverflowError) as exc:  # only for logs without a CRC: ours are verified
        raise LogError(f"{path}: messages do not form columns ({type(exc).__name__}: {str(exc)[:160]})") from None


def _columns(raw: dict, times: dict, path) -> dict:
    """``{topic: {"log_time": int64 array, field: float (or object) array}}`` from decoded messages."""
    channels = {}
    for topic, msgs in raw.items():
        if not all(isinstance(m, dict) for m in msgs):
            raise LogError(f"{path}: channel {topic} has non-object JSON messages")
        keys = sorted(set().union(*[m.keys() for m in msgs])) if msgs else []
        cols = {"log_time": np.asarray(times[topic], dtype=np.int64)}
        for k in keys:
            vals = [m.get(k) for m in msgs]
            try:
                cols[k] = np.asarray([np.nan if v is None else v for v in vals], dtype=float)
            except (TypeError, ValueError):
                try:
                    cols[k] = np.asarray([[np.nan if x is None else x for x in v] for v in vals], dtype=float)
                except (TypeError, ValueError):
                    cols[k] = np.asarray(vals, dtype=object)
        channels[topic] = cols
    return channels
