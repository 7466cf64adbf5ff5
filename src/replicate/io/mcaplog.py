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
import os
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping

import numpy as np

__all__ = ["LIBRARY", "LogError", "Log", "write_series", "read_log", "to_ns", "atomic_write_bytes"]

#: Fixed writer library string: no version, so two runs give identical bytes of records.
LIBRARY = "replicate-mcaplog"
PROFILE = ""


class LogError(ValueError):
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


def atomic_write_bytes(path: Path, data: bytes) -> None:
    """Write ``data`` to ``path`` via a temporary file in the same directory + rename."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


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
    writer = Writer(buf, compression=CompressionType.ZSTD, chunk_size=1 << 20)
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


def read_log(path, *, metadata: bool = True) -> Log:
    """Read and decode an MCAP log with JSON messages (any producer, not only ours).

    Raises
    ------
    LogError
        One-line message for a missing, truncated, corrupt or non-JSON file.
    """
    from mcap.exceptions import McapError
    from mcap.reader import make_reader

    path = Path(path)
    if not path.is_file():
        raise LogError(f"{path}: no such file")
    try:
        data = path.read_bytes()
        import io

        reader = make_reader(io.BytesIO(data), validate_crcs=True)
        raw: dict[str, list] = {}
        times: dict[str, list] = {}
        for schema, channel, message in reader.iter_messages(log_time_order=False):
            if channel.message_encoding != "json":
                raise LogError(f"{path}: channel {channel.topic} is {channel.message_encoding!r}, not json")
            raw.setdefault(channel.topic, []).append(json.loads(message.data))
            times.setdefault(channel.topic, []).append(message.log_time)
        meta, att = {}, {}
        if metadata:
            for rec in reader.iter_metadata():
                meta[rec.name] = dict(rec.metadata)
            for a in reader.iter_attachments():
                att[a.name] = bytes(a.data)
    except LogError:
        raise
    except (McapError, ValueError, KeyError, TypeError, EOFError, OSError, IndexError, AttributeError,
            AssertionError, OverflowError, MemoryError, UnicodeDecodeError) as exc:
        msg = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise LogError(f"{path}: not a readable MCAP log ({type(exc).__name__}: {msg[:160]})") from None
    except Exception as exc:  # zstd and struct errors come in many types
        msg = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise LogError(f"{path}: not a readable MCAP log ({type(exc).__name__}: {msg[:160]})") from None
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
    return Log(channels=channels, metadata=meta, attachments=att)
