"""Shared machinery of the reliability tests (issue 6) and ``benchmarks/reliability_figures.py``.

- the bad-input catalogue (``bad_inputs/*.yaml``): load a case, apply it to a tree, and the
  in-process form of what the Snakefile runs at DAG-build time;
- tree copies for DAG runs (never in the working tree: the Snakemake lock would collide);
- decoded views of a results tree (MCAP messages and summary values, never bytes);
- seeded MCAP mutations (truncate, bit flip, splice, ...) and their classification.
"""
from __future__ import annotations

import hashlib
import io
import json
import math
import os
import subprocess
import sys
import tarfile
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
BAD_INPUTS = Path(__file__).resolve().parent / "bad_inputs"
PY = Path(sys.executable)
SNAKEMAKE = PY.with_name("snakemake")
ERROR_PREFIX = "replicate: error: "

__all__ = ["ROOT", "BAD_INPUTS", "Case", "load_cases", "apply_case", "validate_in_process", "copy_tree",
           "small_config", "small_tree", "run_snakemake", "fuzz_seeds", "fuzz_logs", "cli_diff", "error_lines", "tree_hashes", "decoded_tree", "decode_log", "MUTATIONS",
           "mutate", "classify_read", "env"]


# ------------------------------------------------------------------ bad-input catalogue
@dataclass(frozen=True)
class Case:
    """One malformed input: the file it replaces or edits and the message it must produce."""

    name: str
    description: str
    target: str
    expect: tuple  # substrings the one-line message must contain (after "<target>: ")
    content: str | None = None
    encoding: str = "utf-8"
    edits: tuple = ()
    drop_section: str | None = None
    path: Path = field(default=Path(), compare=False)


def load_cases(directory: Path = BAD_INPUTS) -> list[Case]:
    """Every ``*.yaml`` case in the catalogue, sorted by name."""
    import yaml

    cases = []
    for p in sorted(Path(directory).glob("*.yaml")):
        doc = yaml.safe_load(p.read_text(encoding="utf-8"))
        first = p.read_text(encoding="utf-8").splitlines()[0]
        allowed = {"target", "expect", "content", "encoding", "edit", "drop_section"}
        assert isinstance(doc, dict) and set(doc) <= allowed, f"{p}: keys {sorted(doc)} not in {sorted(allowed)}"
        assert sum(k in doc for k in ("content", "edit", "drop_section")) == 1, f"{p}: one of content/edit/drop_section"
        cases.append(Case(
            name=p.stem, description=first.lstrip("# ").strip(), target=doc["target"],
            expect=tuple(doc["expect"]) if isinstance(doc["expect"], list) else (doc["expect"],),
            content=doc.get("content"), encoding=doc.get("encoding", "utf-8"),
            edits=tuple((e["old"], e["new"]) for e in doc.get("edit", ())), drop_section=doc.get("drop_section"),
            path=p))
    return cases


def apply_case(case: Case, root: Path) -> None:
    """Write the malformed version of ``case.target`` under ``root``."""
    target = Path(root) / case.target
    if case.content is not None:
        target.write_bytes(case.content.encode(case.encoding))
        return
    text = target.read_text(encoding="utf-8")
    for old, new in case.edits:
        if old not in text:
            raise AssertionError(f"{case.path.name}: anchor {old!r} not found in {case.target} (file changed?)")
        text = text.replace(old, new, 1)
    if case.drop_section is not None:
        lines = text.splitlines(keepends=True)
        head = f"{case.drop_section}:"
        starts = [i for i, ln in enumerate(lines) if ln.rstrip("\n").split("#")[0].rstrip() == head
                  or ln.startswith(head + " ")]
        if not starts:
            raise AssertionError(f"{case.path.name}: section {case.drop_section!r} not found in {case.target}")
        i = starts[0]
        j = i + 1
        while j < len(lines) and (not lines[j].strip() or lines[j][0] in " \t"):
            j += 1
        text = "".join(lines[:i] + lines[j:])
    target.write_text(text, encoding="utf-8")


def validate_in_process(root: Path) -> str | None:
    """The DAG-build-time validation of the tree at ``root``, in this process.

    Mirrors ``workflow/rules/preflight.smk`` and ``common.smk``: strict read of
    ``workflow/config.yaml``, then the config and every enabled paper's parameters.
    Returns the one-line error message (``None`` when valid). Any other exception escapes
    (a traceback in the Snakefile process would be a failure of the test).
    """
    from replicate.params import ParameterError, load_yaml
    from replicate.validate import preflight, validate_workflow

    cwd = os.getcwd()
    os.chdir(root)
    try:
        preflight("workflow/config.yaml")
        validate_workflow(load_yaml("workflow/config.yaml"), ["workflow/config.yaml"], ".")
    except ParameterError as exc:
        return str(exc)
    finally:
        os.chdir(cwd)
    return None


# ------------------------------------------------------------------ trees and DAG runs
EXCLUDE = {".venv", ".snakemake", ".git", ".pytest_cache", "__pycache__", ".ci"}
#: excluded at the top of the tree only (``src/replicate/<paper>/results/`` is source code); a
#: fresh clone has no ``runs/`` either (named runs are outputs: a user's ``runs/seed7`` would
#: otherwise be the README test's variant, already built)
EXCLUDE_TOP = {"results", "runs"}


def copy_tree(dst: Path, src: Path = ROOT, keep_figures: bool = True) -> Path:
    """Copy the source tree (no venv, results, Snakemake state or git) to ``dst``: a fresh clone."""
    dst = Path(dst)
    dst.mkdir(parents=True, exist_ok=True)

    def keep(info: tarfile.TarInfo):
        parts = Path(info.name).parts
        if any(p in EXCLUDE for p in parts) or parts[:1] and parts[0] in EXCLUDE_TOP:
            return None
        if not keep_figures and parts[:1] == ("figures",):
            return None
        return info

    buf = io.BytesIO()
    with tarfile.open(fileobj=buf, mode="w") as tar:
        for child in sorted(src.iterdir()):
            if child.name not in EXCLUDE | EXCLUDE_TOP:
                tar.add(child, arcname=child.name, filter=keep)
    buf.seek(0)
    with tarfile.open(fileobj=buf, mode="r") as tar:
        tar.extractall(dst, filter="data")
    return dst


BLAS_VARS = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")


def env() -> dict:
    """Environment for child processes: no inherited PYTHONPATH/REPLICATE_ROOT, and no BLAS
    thread settings (the package pins them itself; the tests check that it does)."""
    e = dict(os.environ)
    for k in ("PYTHONPATH", "REPLICATE_ROOT", "REPLICATE_FAULT_SLOW_WRITE", *BLAS_VARS):
        e.pop(k, None)
    return e


def small_tree(dst: Path) -> Path:
    """A fresh copy of the tree (no figures, results or Snakemake state) whose
    ``workflow/config.yaml`` is the small DAG's config."""
    tree = copy_tree(dst, keep_figures=False)
    small_config(tree / "workflow" / "config.yaml")
    return tree


def run_snakemake(cwd: Path, *args: str, timeout: float = 300, popen: bool = False, extra_env=None,
                  stdout=None):
    """``snakemake --cores 2 [args]`` in ``cwd`` (PYTHONPATH=src of that tree).

    With ``popen=True`` the process starts in its own session (process group), so the
    caller can SIGKILL it with every job it started (``os.killpg(proc.pid, SIGKILL)``).
    """
    e = env()
    e["PYTHONPATH"] = str(Path(cwd) / "src")
    e.update(extra_env or {})
    cmd = [str(SNAKEMAKE), "--cores", "2", *args]
    if popen:
        return subprocess.Popen(cmd, cwd=cwd, env=e, stdout=stdout or subprocess.DEVNULL, stderr=subprocess.STDOUT,
                                start_new_session=True)
    return subprocess.run(cmd, cwd=cwd, env=e, capture_output=True, text=True, timeout=timeout)


def error_lines(stderr: str) -> list[str]:
    return [ln for ln in stderr.splitlines() if ln.startswith(ERROR_PREFIX)]


def tree_hashes(root: Path) -> dict[str, str]:
    """``{relative path: sha256}`` of every file under ``root`` (empty if it does not exist)."""
    root = Path(root)
    if not root.exists():
        return {}
    return {p.relative_to(root).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(root.rglob("*")) if p.is_file()}


# ------------------------------------------------------------------ decoded views
def _plain(x):
    if isinstance(x, float):
        return None if math.isnan(x) else x
    if isinstance(x, list):
        return [_plain(v) for v in x]
    return x


def decode_log(path: Path) -> dict:
    """``{topic: {field: list}}`` of one MCAP file (NaN as None), for exact comparison."""
    from replicate.io.mcaplog import read_log

    log = read_log(path, metadata=False)
    return {t: {k: _plain(v.tolist()) for k, v in sorted(c.items())} for t, c in sorted(log.channels.items())}


def decoded_tree(results: Path) -> dict:
    """Decoded messages of every ``*.mcap`` and status/message/values of every ``summary.json``."""
    results = Path(results)
    out = {}
    for p in sorted(results.rglob("*")):
        rel = p.relative_to(results).as_posix()
        if p.suffix == ".mcap" and not p.name.startswith("."):
            out[rel] = decode_log(p)
        elif p.name == "summary.json":
            s = json.loads(p.read_text())
            out[rel] = {k: s.get(k) for k in ("status", "message", "values", "units")}
    return out


# ------------------------------------------------------------------ MCAP mutations
def _truncate(data: bytes, rng, other: bytes) -> bytes:
    return data[: int(rng.integers(0, len(data)))]


def _bitflip(data: bytes, rng, other: bytes) -> bytes:
    b = bytearray(data)
    for _ in range(int(rng.integers(1, 9))):
        i = int(rng.integers(0, len(b)))
        b[i] ^= 1 << int(rng.integers(0, 8))
    return bytes(b)


def _byteset(data: bytes, rng, other: bytes) -> bytes:
    b = bytearray(data)
    i = int(rng.integers(0, len(b)))
    n = int(rng.integers(1, 64))
    b[i:i + n] = bytes([int(rng.choice([0x00, 0xFF]))]) * len(b[i:i + n])
    return bytes(b)


def _splice(data: bytes, rng, other: bytes) -> bytes:
    """Prefix of this file + suffix of another (or the same) file."""
    i = int(rng.integers(0, len(data)))
    j = int(rng.integers(0, len(other)))
    return data[:i] + other[j:]


def _splice_insert(data: bytes, rng, other: bytes) -> bytes:
    """A piece of another file inserted in the middle of this one."""
    i = int(rng.integers(0, len(data)))
    j = int(rng.integers(0, len(other)))
    n = int(rng.integers(1, 4096))
    return data[:i] + other[j:j + n] + data[i:]


def _duplicate(data: bytes, rng, other: bytes) -> bytes:
    i = int(rng.integers(0, len(data)))
    n = int(rng.integers(1, 2048))
    return data[:i + n] + data[i:]


def _delete(data: bytes, rng, other: bytes) -> bytes:
    i = int(rng.integers(0, len(data)))
    n = int(rng.integers(1, 256))
    return data[:i] + data[i + n:]


MUTATIONS = {"truncate": _truncate, "bitflip": _bitflip, "byteset": _byteset, "splice": _splice,
             "splice_insert": _splice_insert, "duplicate": _duplicate, "delete": _delete}


def mutate(data: bytes, rng, other: bytes, kind: str | None = None) -> tuple[str, bytes]:
    """One seeded mutation of ``data``; ``other`` is the splice donor."""
    kinds = sorted(MUTATIONS)
    kind = kind or kinds[int(rng.integers(0, len(kinds)))]
    return kind, MUTATIONS[kind](data, rng, other)


def classify_read(path: Path, original: dict) -> tuple[str, str]:
    """Read a mutated log: ``("recovered", "")`` when it decodes to exactly ``original``,
    ``("rejected", message)`` for a one-line LogError, ``("wrong", ...)`` when it decodes
    to something else without error (a silently wrong read: must never happen)."""
    from replicate.io.mcaplog import LogError

    try:
        got = decode_log(path)
    except LogError as exc:
        msg = str(exc)
        return ("rejected", msg) if "\n" not in msg and msg else ("bad-message", msg)
    return ("recovered", "") if got == original else ("wrong", "decoded content differs from the original")


# ------------------------------------------------------------------ the small DAG
SMALL_CONFIG = Path(__file__).resolve().parent / "config-small.yaml"
#: results the small DAG keeps: one without simulation, one with a multi-log simulation
SMALL_KEEP = ("damaren2000/model", "damaren2000/fig4")
FAULT_HOOK = Path(__file__).resolve().parent / "fault_hook"


def small_config(dst: Path) -> Path:
    """Write the small DAG's config to ``dst``: ``config-small.yaml`` plus an ``exclude`` of
    every registered result of its papers that neither is in :data:`SMALL_KEEP` nor is
    needed by one that is. DAG tests write it over the copy's ``workflow/config.yaml`` (an
    overlay ``--configfile`` would mask a broken ``workflow/config.yaml``)."""
    import yaml

    from replicate import registry

    doc = yaml.safe_load(SMALL_CONFIG.read_text())
    entries = {f"{e.paper}/{e.result}": e for e in registry.entries(doc["papers"])}
    missing = [k for k in SMALL_KEEP if k not in entries]
    assert not missing, f"SMALL_KEEP names results that are not registered: {missing}"
    keep, todo = set(), list(SMALL_KEEP)
    while todo:  # and every result they read (Entry.needs), transitively
        k = todo.pop()
        if k not in keep:
            keep.add(k)
            e = entries[k]
            todo += [f"{e.paper}/{n}" for n in getattr(e, "needs", ())]
    doc["exclude"] = [n for n in entries if n not in keep]
    dst = Path(dst)
    dst.write_text(yaml.safe_dump(doc, sort_keys=True))
    return dst


# ------------------------------------------------------------------ the MCAP fuzz
def fuzz_seeds(workdir: Path) -> list[Path]:
    """Logs written by the pipeline's own code: the first registered result with logs,
    computed in-process by ``python -m replicate compute`` (``cli.main``), plus a
    synthetic multi-chunk log (two channels, a vector field, nulls) and a log without
    messages (what a failed result writes), both through ``write_series``."""
    import contextlib

    import numpy as np

    from replicate import cli, registry
    from replicate.runtime.result import Series
    from replicate.io.mcaplog import write_series

    workdir = Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    entry = next(e for e in registry.entries() if e.logs)
    out = workdir / f"{entry.paper}_{entry.result}"
    with contextlib.redirect_stderr(io.StringIO()):
        assert cli.main(["compute", entry.paper, entry.result, "--out", str(out)]) == 0
    seeds = sorted(out.glob("*.mcap"))[:2]
    rng = np.random.default_rng(0)
    n = 6000
    t = np.arange(n) * 1e-3
    x = rng.standard_normal((n, 3))
    x[::97, 1] = np.nan
    big = Series("synthetic", t, {"/state": {"x": x, "e": rng.standard_normal(n)},
                                  "/input": {"u": np.cumsum(rng.standard_normal(n))}},
                 units={"x": "rad", "e": "rad", "u": "N m"}, solver={"method": "none"})
    meta = {"provenance": {"git_commit": "0" * 40}, "parameters": {"J1": 1.0}}
    write_series(workdir / "synthetic.mcap", big, meta, {"config.yaml": b"papers: [x]\n"})
    write_series(workdir / "empty.mcap", Series("empty", np.zeros(0), {}), meta, {})
    return seeds + [workdir / "synthetic.mcap", workdir / "empty.mcap"]


class _Hang(Exception):
    pass


def _alarm(signum, frame):
    raise _Hang()


def fuzz_logs(seeds: list[Path], n: int, seed: int, workdir: Path, use_diff: bool = True,
              time_limit: float = 10.0) -> dict:
    """``n`` seeded mutations of ``seeds`` through ``read_log`` and (when it exists)
    ``replicate.diff.diff_paths`` against the original, in this process.

    Returns counts: ``recovered`` (decoded exactly as the original), ``rejected`` (one-line
    LogError), and the failures ``wrong`` (read without error but different), ``crash``
    (any other exception), ``hang`` (over ``time_limit`` s), ``diff_inconsistent`` (diff
    disagrees with read_log), with ``examples`` of each failure and ``by_kind``.
    """
    import collections
    import signal

    import numpy as np

    try:
        from replicate.diff import DiffError, diff_paths
    except ModuleNotFoundError:
        use_diff = False
    from replicate.io.mcaplog import LogError

    workdir = Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng(seed)
    datas = [Path(s).read_bytes() for s in seeds]
    originals = [decode_log(Path(s)) for s in seeds]
    counts = collections.Counter()
    by_kind = collections.Counter()
    examples = collections.defaultdict(list)
    files = []
    old = signal.signal(signal.SIGALRM, _alarm)
    try:
        for i in range(n):
            k = i % len(seeds)
            donor = datas[int(rng.integers(0, len(datas)))]
            kind, mutated = mutate(datas[k], rng, donor)
            path = workdir / f"m{i:05d}_{kind}.mcap"
            path.write_bytes(mutated)
            signal.setitimer(signal.ITIMER_REAL, time_limit)
            try:
                verdict, msg = classify_read(path, originals[k])
                if use_diff:
                    try:
                        doc = diff_paths(path, seeds[k])  # mutated side first: rejected before decoding the seed
                        diff_verdict = "equal" if doc["equal"] else "different"
                    except DiffError as exc:
                        diff_verdict = "rejected" if "\n" not in str(exc) and str(exc) else "bad-message"
                    ok = (verdict == "recovered" and diff_verdict in ("equal", "rejected")) or \
                         (verdict == "rejected" and diff_verdict == "rejected")
                    if not ok:
                        counts["diff_inconsistent"] += 1
                        examples["diff_inconsistent"].append(f"{path.name}: read {verdict}, diff {diff_verdict}")
                counts["diffed"] += use_diff
            except _Hang:
                verdict, msg = "hang", f"over {time_limit} s"
            except LogError as exc:  # only classify_read catches these; here it escaped from diff
                verdict, msg = "crash", f"LogError escaped diff: {exc}"
            except Exception as exc:  # noqa: BLE001 - any other exception is the failure we count
                verdict, msg = "crash", f"{type(exc).__name__}: {exc}"
            finally:
                signal.setitimer(signal.ITIMER_REAL, 0)
            counts[verdict] += 1
            by_kind[(kind, verdict)] += 1
            if verdict not in ("recovered", "rejected"):
                examples[verdict].append(f"{path.name}: {msg}")
            files.append((path, seeds[k], verdict))
    finally:
        signal.signal(signal.SIGALRM, old)
    return {"n": n, "counts": dict(counts), "by_kind": {f"{a}/{b}": v for (a, b), v in sorted(by_kind.items())},
            "examples": {k: v[:5] for k, v in examples.items()}, "files": files}


def cli_diff(a: Path, b: Path) -> subprocess.CompletedProcess:
    """``python -m replicate diff A B`` in a fresh process (this tree's src)."""
    e = env()
    e["PYTHONPATH"] = str(ROOT / "src")
    return subprocess.run([str(PY), "-m", "replicate", "diff", str(a), str(b)], capture_output=True, text=True,
                          env=e, timeout=60)


# ------------------------------------------------------------------ interruption helpers
def partial_outputs(tree: Path) -> list[str]:
    """Final-path files under ``results/`` and ``figures/`` that are not complete (a
    truncated MCAP, JSON, PNG, PDF or HTML). Run logs (``results/logs``) are streams, and
    dot-files are temporary names, so neither is a final path."""
    from replicate.io.mcaplog import LogError, read_log

    bad = []
    for top in ("results", "figures"):
        base = Path(tree) / top
        for p in sorted(base.rglob("*")) if base.exists() else []:
            rel = p.relative_to(tree).as_posix()
            if not p.is_file() or p.name.startswith(".") or rel.startswith("results/logs/") \
                    or "/.snakemake" in rel:
                continue
            data = p.read_bytes()
            ok = True
            if p.suffix == ".mcap":
                try:
                    read_log(p)
                except LogError:
                    ok = False
            elif p.suffix == ".json":
                try:
                    json.loads(data)
                except ValueError:
                    ok = False
            elif p.suffix == ".png":
                ok = data.endswith(b"IEND\xaeB`\x82")
            elif p.suffix == ".pdf":
                ok = data.rstrip().endswith(b"%%EOF")
            elif p.suffix == ".html":
                ok = b"</html>" in data[-400:].lower()
            else:
                ok = len(data) > 0
            if not ok:
                bad.append(rel)
    return bad


def wait_until(proc, predicate, timeout: float = 120.0, poll: float = 0.01) -> bool:
    """Poll ``predicate()`` while ``proc`` runs; True as soon as it holds, False if the
    process ended (or ``timeout`` passed) first."""
    import time

    t0 = time.monotonic()
    while proc.poll() is None and time.monotonic() - t0 < timeout:
        try:
            if predicate():
                return True
        except OSError:  # a file vanished between listing and reading
            pass
        time.sleep(poll)
    return False


def kill_group(proc) -> None:
    """SIGKILL the process group the test started (snakemake and every job it spawned)."""
    import signal

    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    proc.wait(timeout=30)


def temp_files(tree: Path, top: str = "results", pattern: str = ".*.tmp") -> list[Path]:
    base = Path(tree) / top
    return sorted(base.rglob(pattern)) if base.exists() else []


# ------------------------------------------------------------------ parameter-file fuzz
_REPLACEMENTS = (None, "text", True, [], {}, -1, 0, float("nan"), float("inf"), -1.0e300, 1.0e300, 0.5,
                 10**20, "1e-3", [1.0, "x"], {"value": None}, {"value": "1.0"}, {"vaule": 1.0})


def _leaves(node, path=()):
    if isinstance(node, dict):
        for k, v in node.items():
            yield path + (k,)
            yield from _leaves(v, path + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield path + (i,)
            yield from _leaves(v, path + (i,))


def fuzz_parameters(paper: str, n: int, seed: int, workdir: Path) -> dict:
    """``n`` seeded mutations of ``data/<paper>/parameters.yaml`` (a value replaced by a
    wrong type, NaN, inf, an extreme or a misspelt node; a key deleted) through the
    paper's ``params.validate``. Counts ``accepted`` (may be harmless: a changed source
    text), ``rejected`` (one-line ParameterError) and ``crash`` (any other exception: a
    traceback in the Snakefile process), with examples."""
    import collections
    import copy
    import importlib
    import shutil

    import numpy as np
    import yaml

    from replicate.params import ParameterError

    src = ROOT / "data" / paper
    doc = yaml.safe_load((src / "parameters.yaml").read_text())
    params = importlib.import_module(f"replicate.{paper}.params")
    leaves = list(_leaves(doc))
    rng = np.random.default_rng(seed)
    data_dir = Path(workdir) / paper
    if data_dir.exists():
        shutil.rmtree(data_dir)
    shutil.copytree(src, data_dir)
    counts, examples = collections.Counter(), collections.defaultdict(list)
    for _ in range(n):
        d = copy.deepcopy(doc)
        where = leaves[int(rng.integers(0, len(leaves)))]
        parent = d
        for k in where[:-1]:
            parent = parent[k]
        if rng.random() < 0.15 and isinstance(parent, dict):
            del parent[where[-1]]
            what = "deleted"
        else:
            new = _REPLACEMENTS[int(rng.integers(0, len(_REPLACEMENTS)))]
            parent[where[-1]] = copy.deepcopy(new)
            what = repr(new)
        (data_dir / "parameters.yaml").write_text(yaml.safe_dump(d, sort_keys=False))
        label = f"{'.'.join(map(str, where))} -> {what}"
        try:
            params.validate(data_dir)
            counts["accepted"] += 1
        except ParameterError as exc:
            if "\n" in str(exc) or not str(exc):
                counts["bad-message"] += 1
                examples["bad-message"].append(label)
            else:
                counts["rejected"] += 1
        except Exception as exc:  # noqa: BLE001 - what the test counts
            counts["crash"] += 1
            examples["crash"].append(f"{label}: {type(exc).__name__}: {str(exc)[:120]}")
    return {"paper": paper, "n": n, "counts": dict(counts), "examples": {k: v[:5] for k, v in examples.items()}}
