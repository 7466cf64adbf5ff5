"""Benchmark of ``replicate.io.mcaplog`` (issue 12: result and figure jobs on the Forbes 2011
DAG's critical path; a script, not a test).

Times, side by side in one run, the median of ``--repeat`` runs of each:

``read_log`` on ``results/forbes2011/table2/responses_published.mcap`` (10 channels x 2401
messages; run the DAG first) and a small log written here (2 channels x 200 messages):
  - ``old``: the reader read_log was before (kept here as the reference): mcap's pure-Python
    ``StreamReader`` breaking up every chunk, ``json.loads`` once per message, columns built
    key by key from the decoded messages;
  - ``new``: ``read_log``, i.e. the struct reader ``replicate.io.mcap_reader`` (chunks walked
    with ``struct``, one JSON pass per channel, columns built in one pass over the messages).
Both readers must return the same log, or the script fails. tests/io/test_mcap_reader.py
compares read_log with ``old_read_log`` (exactly) on the logs it writes and on results/.

``write_series`` on a series shaped like table2's logs (10 topics x 2401 samples x 4 float
fields, 24 010 messages) and the small one:
  - ``old``: the writer write_series was before (``old_write_series``, kept in
    tests/io/test_mcaplog.py as the reference): one ``json.dumps`` per message of its
    ``_clean`` values;
  - ``new``: ``write_series`` (each field's column encoded at once, joined per message).
Both writers must write the same bytes, or the script fails.

Usage: python benchmarks/bench_mcaplog.py [--repeat 5] [LOG ...]
"""
from __future__ import annotations

import argparse
import io
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

BIG = ROOT / "results" / "forbes2011" / "table2" / "responses_published.mcap"


def old_read_log(path, metadata: bool = False):
    """read_log before issue 12, the reference (tests/io/test_mcap_reader.py holds read_log to it):
    mcap's StreamReader breaking up the chunks, every CRC checked, ``json.loads`` per message,
    columns key by key; ``log_time`` minus the epoch of a ``time`` metadata record's
    ``time_epoch_ns`` (issue 32; 0 without one). Errors are not wrapped in ``LogError``."""
    from mcap.records import Attachment, Channel, DataEnd, Message, Metadata, Schema
    from mcap.stream_reader import StreamReader

    from replicate.io.mcap_reader import data_section_end
    from replicate.io.mcaplog import Log

    data = Path(path).read_bytes()
    data_end, crc_checked = data_section_end(data)
    raw, times, meta, att, channels, schema_ids, epoch = {}, {}, {}, {}, {}, set(), 0
    reader = StreamReader(io.BytesIO(data if not crc_checked else data[:data_end]), validate_crcs=True,
                          record_size_limit=len(data))
    for rec in reader.records:
        if isinstance(rec, Schema):
            schema_ids.add(rec.id)
        elif isinstance(rec, Channel):
            assert (rec.schema_id == 0 or rec.schema_id in schema_ids) and rec.message_encoding == "json"
            channels[rec.id] = rec
        elif isinstance(rec, Message):
            topic = channels[rec.channel_id].topic
            raw.setdefault(topic, []).append(json.loads(rec.data))
            times.setdefault(topic, []).append(rec.log_time)
        elif isinstance(rec, Metadata):
            if rec.name == "time" and "time_epoch_ns" in rec.metadata:
                epoch = int(rec.metadata["time_epoch_ns"])
            if metadata:
                meta[rec.name] = dict(rec.metadata)
        elif isinstance(rec, Attachment):
            if metadata:
                att[rec.name] = bytes(rec.data)
        elif isinstance(rec, DataEnd) and crc_checked:
            break
    cols = {}
    for topic, msgs in raw.items():
        keys = sorted(set().union(*[m.keys() for m in msgs])) if msgs else []
        c = {"log_time": np.asarray([t - epoch for t in times[topic]], dtype=np.int64)}
        for k in keys:
            vals = [m.get(k) for m in msgs]
            try:
                c[k] = np.asarray([np.nan if v is None else v for v in vals], dtype=float)
            except (TypeError, ValueError):
                try:
                    c[k] = np.asarray([[np.nan if x is None else x for x in v] for v in vals], dtype=float)
                except (TypeError, ValueError):
                    c[k] = np.asarray(vals, dtype=object)
        cols[topic] = c
    return Log(channels=cols, metadata=meta, attachments=att)


def small_series():
    from replicate.runtime.result import Series

    t = np.arange(200) * 1e-2
    return Series("bench", t, {"/plant": {"x": np.sin(t), "v": np.cos(t)}, "/ctrl": {"u": -t, "w": np.c_[t, 2 * t]}},
                  units={"x": "rad", "v": "rad/s", "u": "N m", "w": "m"}, solver={"method": "bench"})


def table2_series():
    """Shaped like results/forbes2011/table2's logs: 10 topics x 2401 samples of 4 float fields
    (decaying responses: values of every magnitude, full-length reprs)."""
    from replicate.runtime.result import Series

    rng = np.random.default_rng(0)
    t = np.arange(2401) * 5e-3
    decay = np.exp(-t / 3.0)
    channels = {f"/n{n}_{case}": {k: decay * np.cos((1 + n) * t + rng.random()) * 10.0 ** rng.integers(-3, 3)
                                 for k in ("rho", "rho_mu", "rhodot", "u")}
                for n in range(1, 6) for case in ("nominal", "tip_mass_x1p5")}
    return Series("responses", t, channels, units={"rho": "rad", "rho_mu": "rad", "rhodot": "rad/s", "u": "N m"},
                  solver={"method": "bench"})


META = {"provenance": {"git_commit": "bench"}}
ATTACHMENTS = {"config.yaml": b"a: 1\n"}


def small_log(dst: Path) -> Path:
    from replicate.io.mcaplog import write_series

    path = dst / "small.mcap"
    write_series(path, small_series(), META, ATTACHMENTS)
    return path


def old_write_series():
    """The writer before issue 12, from tests/io/test_mcaplog.py (the reference kept there)."""
    import importlib.util

    name = "test_mcaplog_reference"
    if name not in sys.modules:
        spec = importlib.util.spec_from_file_location(name, ROOT / "tests" / "io" / "test_mcaplog.py")
        sys.modules[name] = module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
    return sys.modules[name].old_write_series


def same(a, b) -> bool:
    if list(a.channels) != list(b.channels) or a.metadata != b.metadata or a.attachments != b.attachments:
        return False
    for topic, cols in a.channels.items():
        if list(cols) != list(b.channels[topic]):
            return False
        for k, x in cols.items():
            y = b.channels[topic][k]
            if x.dtype != y.dtype or not np.array_equal(x, y, equal_nan=x.dtype.kind == "f"):
                return False
    return True


def bench(path: Path, repeat: int) -> tuple[float, float]:
    from replicate.io.mcaplog import read_log

    if not same(old_read_log(path), read_log(path, metadata=False)):
        raise SystemExit(f"{path}: the two readers disagree")
    t_old, t_new = [], []
    for _ in range(repeat):  # interleaved, so a change of machine load hits both alike
        t0 = time.perf_counter()
        old_read_log(path)
        t_old.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        read_log(path, metadata=False)
        t_new.append(time.perf_counter() - t0)
    return statistics.median(t_old), statistics.median(t_new)


def bench_write(series, dst: Path, repeat: int) -> tuple[float, float]:
    from replicate.io.mcaplog import write_series

    old = old_write_series()
    a, b = dst / "old.mcap", dst / "new.mcap"
    old(a, series, META, ATTACHMENTS)
    write_series(b, series, META, ATTACHMENTS)
    if a.read_bytes() != b.read_bytes():
        raise SystemExit(f"{series.name}: the two writers disagree")
    t_old, t_new = [], []
    for _ in range(repeat):  # interleaved, as for the readers
        t0 = time.perf_counter()
        old(a, series, META, ATTACHMENTS)
        t_old.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        write_series(b, series, META, ATTACHMENTS)
        t_new.append(time.perf_counter() - t0)
    return statistics.median(t_old), statistics.median(t_new)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("logs", nargs="*", type=Path,
                    help=f"logs to time (default: {BIG.relative_to(ROOT)} and a small one)")
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory(prefix="bench-mcaplog-") as tmp:
        logs = args.logs or [BIG, small_log(Path(tmp))]
        missing = [p for p in logs if not p.is_file()]
        if missing:
            raise SystemExit(f"{missing[0]}: no such log (run the DAG first)")
        print(f"read_log, median of {args.repeat} (metadata=False, as the figures read):")
        print(f"  {'log':<58} {'size':>8} {'old [s]':>9} {'new [s]':>9} {'old/new':>8}")
        for p in logs:
            t_old, t_new = bench(p, args.repeat)
            name = p.relative_to(ROOT).as_posix() if p.is_relative_to(ROOT) else p.name
            print(f"  {name:<58} {p.stat().st_size / 1e6:6.2f}MB {t_old:9.4f} {t_new:9.4f} {t_old / t_new:8.2f}")
        print(f"write_series, median of {args.repeat}:")
        print(f"  {'series':<58} {'messages':>8} {'old [s]':>9} {'new [s]':>9} {'old/new':>8}")
        for label, s in [("table2-shaped (10 topics x 2401 samples x 4 fields)", table2_series()),
                         ("small (2 topics x 200 samples)", small_series())]:
            t_old, t_new = bench_write(s, Path(tmp), args.repeat)
            print(f"  {label:<58} {len(s.t) * len(s.channels):8d} {t_old:9.4f} {t_new:9.4f} {t_old / t_new:8.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
