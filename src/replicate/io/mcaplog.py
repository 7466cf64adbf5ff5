"""Run logs: one simulated run per MCAP file (DESIGN.md, File formats).

Each channel carries JSON messages with a ``jsonschema`` schema, one message per sample
with flat scalar fields (small arrays where a vector is natural); ``log_time`` is the
simulation time in integer nanoseconds; chunks are zstd-compressed; metadata records
``provenance`` and ``parameters`` (and ``solver``) describe the run; attachments carry the
exact config used. Files are written to a temporary name in the same directory and
renamed, so a final path never holds a half-written log. Logs are read by the struct
reader :mod:`replicate.io.mcap_reader` (:func:`read_log`; its :class:`LogError` is
re-exported here).
"""
from __future__ import annotations

import io
import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from replicate.io.atomic import atomic_write_bytes  # noqa: F401  (one writer; re-exported)
from replicate.io import mcap_reader
from replicate.io.mcap_reader import LogError

__all__ = ["LIBRARY", "LogError", "Log", "write_series", "read_log", "to_ns", "atomic_write_bytes"]

#: Fixed writer library string: no version, so two runs give identical bytes of records.
LIBRARY = "replicate-mcaplog"
PROFILE = ""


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


#: Uncompressed bytes of records after which mcap's Writer closes a chunk.
CHUNK_SIZE = 1 << 20


def _json_column(arr: np.ndarray) -> list[str]:
    """JSON text of each sample of one field: ``json.dumps(_clean(v), allow_nan=False)``.

    Float, int and bool fields of one or two dimensions are encoded a column at a time,
    the way json does it (``float.__repr__``, ``int.__repr__``, ``null`` for a non-finite
    float, ``true``/``false``, a row ``[a, b]``); any other field goes through
    :func:`_clean` and ``json.dumps`` value by value.

    Parameters
    ----------
    arr : ndarray, shape (N,) or (N, k)

    Returns
    -------
    list of str
        ``N`` JSON texts.
    """
    kind = arr.dtype.kind
    if arr.ndim not in (1, 2) or not (kind in "biu" or (kind == "f" and arr.dtype.itemsize <= 8)):
        dumps = json.dumps
        return [dumps(_clean(v), allow_nan=False) for v in arr.tolist()]
    flat = arr.reshape(-1)
    vals = flat.tolist()  # Python floats / ints / bools, as _clean would make them
    if kind == "f":
        text = list(map(float.__repr__, vals))
        for i in np.flatnonzero(~np.isfinite(flat)).tolist():
            text[i] = "null"
    elif kind == "b":
        text = ["true" if v else "false" for v in vals]
    else:
        text = list(map(int.__repr__, vals))
    if arr.ndim == 1:
        return text
    n, k = arr.shape
    if k == 0:
        return ["[]"] * n
    row, it = "[" + ", ".join(["%s"] * k) + "]", iter(text)
    return [row % r for r in zip(*[it] * k)]


def _json_messages(topic: str, fields: Mapping[str, Any], n: int) -> list[bytes]:
    """The ``n`` messages of one channel: ``json.dumps({k: _clean(fields[k][i])}, sort_keys=True,
    allow_nan=False).encode()`` for each sample ``i``, built from one encoded column per field
    and one format string (keys sorted, ``", "`` and ``": "`` separators, as json writes them)."""
    keys = sorted(fields)
    if not keys:
        return [b"{}"] * n
    cols = [_json_column(np.asarray(fields[k])) for k in keys]
    for k, col in zip(keys, cols):
        if len(col) != n:
            raise ValueError(f"series channel {topic}.{k} has {len(col)} samples, t has {n}")
    # a key's text as json writes it in an object (escapes, non-str keys), % doubled for the format
    fmt = "{" + ", ".join(json.dumps({k: 0})[1:-4].replace("%", "%%") + ": %s" for k in keys) + "}"
    return [(fmt % r).encode() for r in zip(*cols)]


def write_series(path, series, metadata: Mapping[str, Mapping[str, Any]], attachments: Mapping[str, bytes] = ()):
    """Write one :class:`~replicate.runtime.result.Series` to an MCAP file, atomically.

    mcap's ``Writer`` lays out the file (header, schemas, channels, zstd chunks, indexes,
    summary, CRCs); each message is ``json.dumps(msg, sort_keys=True, allow_nan=False)`` of
    the sample's ``_clean`` values, built column by column (:func:`_json_messages`). Two runs
    on the same input give identical bytes.

    Parameters
    ----------
    path : path-like
    series : Series
    metadata : mapping
        ``{record name: {key: value}}``; values are JSON-encoded when not strings.
    attachments : mapping
        ``{name: bytes}`` (e.g. the config used), stored with ``create_time = 0``.
    """
    from mcap.writer import CompressionType, Writer

    buf = io.BytesIO()
    # data-section CRC on: every record before DataEnd (metadata and attachments included, not
    # only chunks) is covered, so read_log detects any corruption of what it returns
    writer = Writer(buf, compression=CompressionType.ZSTD, chunk_size=CHUNK_SIZE, enable_data_crcs=True)
    writer.start(profile=PROFILE, library=LIBRARY)
    t_ns = [to_ns(t) for t in np.asarray(series.t, dtype=float)]
    add = writer.add_message
    for topic in sorted(series.channels):
        fields = series.channels[topic]
        sid = writer.register_schema(name=topic, encoding="jsonschema", data=_schema(topic, fields, series.units))
        cid = writer.register_channel(topic=topic, message_encoding="json", schema_id=sid)
        for i, (ns, data) in enumerate(zip(t_ns, _json_messages(topic, fields, len(t_ns)))):
            add(cid, ns, data, ns, i)  # (channel_id, log_time, data, publish_time, sequence)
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
    """Read and decode an MCAP log with JSON messages (any producer, not only ours) by the
    struct reader :func:`replicate.io.mcap_reader.read`: one pass over the data section in
    file order, the data-section CRC (ours always carry one) checked before anything is
    decoded, so every message, metadata record and attachment returned is exactly what was
    written (metadata records and attachments only with ``metadata``).

    Raises
    ------
    LogError
        One-line message for a missing, truncated, corrupt or non-JSON file.
    """
    channels, meta, att = mcap_reader.read(path, metadata=metadata)
    return Log(channels=channels, metadata=meta, attachments=att)
