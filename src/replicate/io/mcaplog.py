"""Run logs: one simulated run per MCAP file (DESIGN.md, File formats; docs/formats.md,
"MCAP run logs").

Each channel carries JSON messages with a ``jsonschema`` schema, one message per sample
with flat scalar fields (small arrays where a vector is natural); every schema field names
its unit in the custom keyword ``"unit"``. Topic names follow one rule (:func:`topic_name`,
:func:`check_topic`): a leading ``/``, then ``[A-Za-z0-9_]`` segments separated by ``/``, no
dots (Foxglove's message paths read ``/topic.field``). ``log_time`` and ``publish_time`` are
the fixed epoch :data:`TIME_EPOCH_NS` (2000-01-01T00:00:00Z) plus the simulation time in
integer nanoseconds, and the metadata record ``time`` says so (``time_epoch_ns``,
``time_axis``); :func:`read_log` subtracts the epoch again and returns simulation time. Chunks
are zstd-compressed; metadata records ``provenance`` and ``parameters`` (and ``solver``)
describe the run; attachments carry the exact config used. Files are written to a temporary
name in the same directory and renamed, so a final path never holds a half-written log.
Logs are read by the struct reader :mod:`replicate.io.mcap_reader` (:func:`read_log`; its
:class:`LogError` is re-exported here).
"""
from __future__ import annotations

import io
import json
import math
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from replicate.errors import InputError
from replicate.io.atomic import atomic_write_bytes  # noqa: F401  (one writer; re-exported)
from replicate.io import mcap_reader
from replicate.io.mcap_reader import EPOCH_KEY, TIME_RECORD, LogError

__all__ = ["LIBRARY", "LogError", "TopicError", "Log", "write_series", "read_log", "to_ns", "log_time_ns",
           "topic_name", "check_topic", "TIME_EPOCH_NS", "TIME_RECORD", "EPOCH_KEY", "SIMULATION_TIME",
           "atomic_write_bytes"]

#: Fixed writer library string: no version, so two runs give identical bytes of records.
LIBRARY = "replicate-mcaplog"
PROFILE = ""

#: The epoch of every log's ``log_time`` and ``publish_time``: 2000-01-01T00:00:00Z in ns since
#: 1970-01-01T00:00:00Z (946 684 800 s). Fixed, so two runs on the same input give the same
#: bytes and two runs opened together start at the same instant; a round date that no viewer
#: mistakes for "no time" (1970-01-01) nor for the wall-clock time of a recording.
TIME_EPOCH_NS = 946_684_800 * 10 ** 9

#: ``time_axis`` of a :class:`~replicate.runtime.result.Series` whose ``t`` is simulation time.
SIMULATION_TIME = "simulation time [s]"

_TOPIC = re.compile(r"(?:/[A-Za-z0-9_]+)+")
_FIELD = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


class TopicError(InputError):
    """A topic or field name that breaks the naming rule of the logs (one line)."""


def topic_name(name: str) -> str:
    """The topic of a channel named ``name``, by the one rule of the logs: a leading ``/`` is
    added when missing and every ``.`` becomes ``p`` (a decimal point: ``tip_mass_x1.5`` ->
    ``/tip_mass_x1p5``); the result must then pass :func:`check_topic`.

    Raises
    ------
    TopicError
        Any other character outside ``[A-Za-z0-9_/]``, or an empty segment.
    """
    name = str(name).replace(".", "p")
    return check_topic(name if name.startswith("/") else "/" + name)


def check_topic(topic: str) -> str:
    """``topic`` when it obeys the rule (``/`` then segments of ``[A-Za-z0-9_]`` separated by
    ``/``: no dot, which Foxglove's message path ``/topic.field`` reads as a field); else a
    one-line :class:`TopicError`."""
    if not isinstance(topic, str) or not _TOPIC.fullmatch(topic):
        raise TopicError(f"MCAP topic {topic!r} breaks the naming rule: a leading '/', then segments of "
                         f"[A-Za-z0-9_] separated by '/', no dots (build it with mcaplog.topic_name)")
    return topic


def to_ns(t: float) -> int:
    """Simulation time [s] to integer nanoseconds (rounded, deterministic)."""
    return int(round(float(t) * 1e9))


def log_time_ns(t) -> list[int]:
    """The ``log_time`` (and ``publish_time``) of each sample: :data:`TIME_EPOCH_NS` plus
    :func:`to_ns` of its time [s]."""
    return [TIME_EPOCH_NS + to_ns(x) for x in np.asarray(t, dtype=float)]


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


#: The ``$comment`` of every channel schema: what ``null`` in a number field means.
NULL_COMMENT = ("null in a number field is a non-finite value (NaN, +-inf), which JSON cannot write; "
                "'unit' is the field's unit ('1': dimensionless)")


def _json_type(arr) -> str:
    kind = np.asarray(arr).dtype.kind
    return "boolean" if kind == "b" else "integer" if kind in "iu" else "number"


def _schema(topic: str, fields: Mapping[str, np.ndarray], units: Mapping[str, str],
            descriptions: Mapping[str, str] = {}) -> bytes:
    """The JSON Schema of one channel: per field its type (one type name, as Foxglove's schema
    reader requires: ``number``, ``integer`` or ``boolean``, or an array of them), its unit
    (the custom keyword ``unit``) and its description when the series gives one."""
    props = {}
    for key, arr in fields.items():
        item = {"type": _json_type(arr)}
        prop = {"type": "array", "items": item} if np.ndim(arr) > 1 else dict(item)
        prop["unit"] = units[key]
        if descriptions.get(key):
            prop["description"] = descriptions[key]
        props[key] = prop
    schema = {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "$comment": NULL_COMMENT,
        "title": topic,
        "type": "object",
        "properties": props,
        "required": sorted(props),
    }
    return json.dumps(schema, sort_keys=True).encode()


def _check_series(series) -> None:
    """Topic names (:func:`check_topic`), field names (identifiers, not ``log_time``, which the
    reader adds) and units (a non-empty string other than ``-`` for every field; ``1`` for a
    dimensionless one) of a series about to be written; one-line :class:`TopicError`."""
    units = series.units
    for topic, fields in series.channels.items():
        check_topic(topic)
        for key in fields:
            if not isinstance(key, str) or not _FIELD.fullmatch(key) or key == "log_time":
                raise TopicError(f"MCAP field {topic}.{key}: a field name is an identifier ([A-Za-z_][A-Za-z0-9_]*) "
                                 "other than log_time")
            unit = units.get(key)
            if not isinstance(unit, str) or unit.strip() in ("", "-"):
                raise TopicError(f"MCAP field {topic}.{key} has no unit (Series.units[{key!r}] = {unit!r}; "
                                 "'1' for a dimensionless field)")


def _metadata_records(series, metadata: Mapping[str, Mapping[str, Any]]) -> dict:
    """The metadata records of a log, sorted by name, values as stored (strings): the caller's
    records and the writer's own ``time`` record (``time_epoch_ns``, ``time_axis``)."""
    if TIME_RECORD in metadata:
        raise ValueError(f"metadata record {TIME_RECORD!r} is the writer's own (time_epoch_ns, time_axis)")
    records = {name: {k: v if isinstance(v, str) else json.dumps(v, sort_keys=True, default=str)
                      for k, v in sorted(rec.items())} for name, rec in metadata.items()}
    records[TIME_RECORD] = {EPOCH_KEY: str(TIME_EPOCH_NS),
                            "time_axis": getattr(series, "time_axis", SIMULATION_TIME)}
    return dict(sorted(records.items()))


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

    Before anything is encoded, every topic must obey the naming rule (:func:`check_topic`;
    build names with :func:`topic_name`) and every field have a unit (``series.units``): a
    one-line :class:`TopicError` otherwise, and nothing is written. ``log_time`` and
    ``publish_time`` are :func:`log_time_ns` (the epoch :data:`TIME_EPOCH_NS` plus the time);
    the metadata record ``time`` holds ``time_epoch_ns`` and ``time_axis``
    (``series.time_axis``).

    Parameters
    ----------
    path : path-like
    series : Series
    metadata : mapping
        ``{record name: {key: value}}``; values are JSON-encoded when not strings. The name
        ``time`` is the writer's own.
    attachments : mapping
        ``{name: bytes}`` (e.g. the config used), stored with ``create_time`` and ``log_time``
        at the epoch.
    """
    from mcap.writer import CompressionType, Writer

    _check_series(series)
    records = _metadata_records(series, metadata)
    buf = io.BytesIO()
    # data-section CRC on: every record before DataEnd (metadata and attachments included, not
    # only chunks) is covered, so read_log detects any corruption of what it returns
    writer = Writer(buf, compression=CompressionType.ZSTD, chunk_size=CHUNK_SIZE, enable_data_crcs=True)
    writer.start(profile=PROFILE, library=LIBRARY)
    t_ns = log_time_ns(series.t)
    descriptions = getattr(series, "descriptions", {})
    add = writer.add_message
    for topic in sorted(series.channels):
        fields = series.channels[topic]
        sid = writer.register_schema(name=topic, encoding="jsonschema",
                                     data=_schema(topic, fields, series.units, descriptions))
        cid = writer.register_channel(topic=topic, message_encoding="json", schema_id=sid)
        for i, (ns, data) in enumerate(zip(t_ns, _json_messages(topic, fields, len(t_ns)))):
            add(cid, ns, data, ns, i)  # (channel_id, log_time, data, publish_time, sequence)
    for name, rec in records.items():
        writer.add_metadata(name, rec)
    for name in sorted(attachments):
        writer.add_attachment(create_time=TIME_EPOCH_NS, log_time=TIME_EPOCH_NS, name=name,
                              media_type="application/yaml", data=attachments[name])
    writer.finish()
    atomic_write_bytes(Path(path), buf.getvalue())


@dataclass(frozen=True)
class Log:
    """A decoded MCAP log.

    ``channels[topic]`` is ``{"log_time": int array [ns], field: array, ...}``, ``log_time``
    the time since the file's epoch (simulation time for the pipeline's logs).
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
    written (metadata records and attachments only with ``metadata``). ``log_time`` is
    returned relative to the epoch in the file's metadata record ``time``
    (``time_epoch_ns``; 0 when absent, as in older logs): simulation time, as written.

    Raises
    ------
    LogError
        One-line message for a missing, truncated, corrupt or non-JSON file.
    """
    channels, meta, att = mcap_reader.read(path, metadata=metadata)
    return Log(channels=channels, metadata=meta, attachments=att)
