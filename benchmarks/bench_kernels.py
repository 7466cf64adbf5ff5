"""The OpenBLAS kernel and NumPy dispatch matrix (issue 24, items 1 and 5): what moves between
numerical environments on one machine, and whether the committed figures survive it.

    .venv/bin/python benchmarks/bench_kernels.py [--envs env unset sandybridge npy-noavx512]
        [--reuse DIR=LABEL ...] [--ref LABEL] [--rev REV] [--keep DIR] [--mcap] [--json OUT]

One results tree per environment, built from the committed tree of ``--rev`` (``git archive
REV | tar -x -C DIR``, then ``PYTHONPATH=DIR/src .venv/bin/snakemake --cores 2`` in DIR, one
build after another) or reused (``--reuse DIR=LABEL``: DIR holds ``results/`` and ``figures/``
of a complete build; nothing is rebuilt there):

- ``env``: the environment as it is;
- ``unset``: ``OPENBLAS_CORETYPE`` and ``OPENBLAS_L2_SIZE`` removed from that command's
  environment (OpenBLAS then detects the CPU itself);
- ``sandybridge``: ``OPENBLAS_CORETYPE=Sandybridge``;
- ``npy-noavx512``: NumPy's AVX-512 dispatch disabled,
  ``NPY_DISABLE_CPU_FEATURES="X86_V4 AVX512_ICL AVX512_SPR"`` (NumPy 2.4's names; OpenBLAS as
  in the environment). What is left is read back in a probe process (the ``simd_extensions``
  of ``np.show_runtime()``) and recorded; on a machine where NumPy finds none of these
  features the build is skipped with a note.

Each tree records its numerics as its summaries do (``provenance.numerics``: threadpoolctl's
kernel per BLAS library, NumPy's SIMD features, the ``OPENBLAS_*`` / ``NPY_*`` variables), and
its source digest (SHA-256 of ``Snakefile``, ``environment.lock``, ``src/``, ``data/``,
``workflow/``): a pair whose sources differ is flagged, since its differences are then not the
environment's alone. Against the reference tree (``--ref``, default the first one), measured:

1. Per controller in every ``systems.json`` (any entry whose path names a controller): the
   H-infinity norm of the difference of the two trees' controllers relative to the
   reference controller's, on a log grid of ``GRID_POINTS`` frequencies from ``W_MIN`` to
   ``W_MAX`` rad/s (to pi/Ts on the unit circle for a discrete controller) plus omega = 0 and
   infinity, each peak refined by a bounded scalar search between its grid neighbours; the
   largest sigma_max is the norm (an L-infinity norm on the axis: the H-infinity norm for a
   stable controller). Beside it, the round-off floor of that evaluation (the same relative
   norm between a controller and its own realization under a random orthogonal similarity:
   one transfer function, evaluated twice), the largest relative difference of the
   state-space coordinates (every entry of A, B, C, D and the stored ``parameters``, such
   as the synthesis' Kp), the same in a balanced realization with a sign convention (what
   is left of the coordinate change once the realization is a function of the transfer
   function; stable continuous-time controllers only) and the J2 of both (from the
   summaries, so "equal J2" is visible). Classes (thresholds ``GAUGE_RTOL`` = 1e-8 on the
   relative H-infinity difference, ``COORD_GAUGE`` = 1e-6 on the coordinates, ``J2_BAND``
   = 1e-4 on J2):
   ``identical`` (every coordinate bit-identical); ``same`` (transfer function within
   GAUGE_RTOL and coordinates within COORD_GAUGE: one controller to the solvers' tolerance);
   ``gauge`` (transfer function within GAUGE_RTOL, coordinates beyond COORD_GAUGE: one
   controller in other coordinates); ``valley`` (the transfer function, or a stored
   parameter, moves beyond GAUGE_RTOL while J2 stays within J2_BAND: different controllers
   of equal J2); ``other optimum`` (J2 differs beyond J2_BAND).
2. Per result: the largest relative change of the summary's ``values`` (recursively, each
   element, counted where the absolute change is above 1e-12, ``replicate diff``'s atol) and
   where; in total the top-level fields that differ as ``replicate diff`` counts them (an
   element beyond 1e-9 relative, its default, or a changed text), the elements beyond 1e-9
   and beyond 10 %, and the changes of ``status``; with ``--mcap`` also the largest
   ``max_rel`` of the MCAP fields, from ``python -m replicate diff A B --json``.
3. The committed figure files (``git ls-tree HEAD figures``: png, pdf and the marks records)
   byte-identical after each tree's build, out of the total, as the README's command 1 leaves
   them: under the figure rule (:func:`replicate.figures_common.save`) a figure job keeps a
   committed file whose marks did not move beyond their precision and renews its mtime, and
   rewrites it otherwise. A built tree starts with the committed files, as a clone does; a
   file older than the tree's oldest summary is ``not rebuilt`` (its job did not run), and
   does not count as identical. PNGs that differ in bytes are also compared pixel by pixel.

A job that fails does not stop the build (``--keep-going``): it is named with the last line
of its log, and what depends on it is missing from the tables.

Prints the tables as Markdown with each build's wall time, and writes everything as JSON with
``--json OUT``. Built trees go to ``--keep DIR`` (``DIR/<label>``, reusable later with
``--reuse``) or a temporary directory that is removed at the end.
"""
from __future__ import annotations

import argparse
import hashlib
import io
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
SNAKEMAKE = ROOT / ".venv" / "bin" / "snakemake"

#: The environments, each as variables set (a string) or removed (None) in the build command.
ENVIRONMENTS = {
    "env": ("the environment as it is", {}),
    "unset": ("OPENBLAS_CORETYPE and OPENBLAS_L2_SIZE unset",
              {"OPENBLAS_CORETYPE": None, "OPENBLAS_L2_SIZE": None}),
    "sandybridge": ("OPENBLAS_CORETYPE=Sandybridge", {"OPENBLAS_CORETYPE": "Sandybridge"}),
    "npy-noavx512": ("NumPy AVX-512 dispatch disabled (NPY_DISABLE_CPU_FEATURES)",
                     {"NPY_DISABLE_CPU_FEATURES": "X86_V4 AVX512_ICL AVX512_SPR"}),
}
#: NumPy 2.4's names of the AVX-512 dispatch targets that ``npy-noavx512`` disables.
AVX512_FEATURES = ("X86_V4", "AVX512_ICL", "AVX512_SPR")

W_MIN, W_MAX, GRID_POINTS = 1e-3, 1e7, 4000  # rad/s, log-spaced
#: A coordinate "moves" beyond this relative change (replicate diff's default rtol).
COORD_RTOL = 1e-9
#: A transfer function "is the same" up to this relative H-infinity difference: above every
#: round-off floor of the evaluation measured on these controllers (the ``floor`` column, up
#: to ~2e-9 for the badly scaled coefficient realizations of third_order and h2_optimal), and
#: far below what moves a J2 (the searches resolve 1e-4 relative, core.decide.J2_BAND).
GAUGE_RTOL = 1e-8
#: A gauge needs coordinates that move: beyond this relative change (100 x GAUGE_RTOL);
#: a controller whose transfer function and coordinates both stay within it is ``same``.
COORD_GAUGE = 1e-6
#: "Equal J2": within core.decide.J2_BAND (1e-4 relative), the band of every decision.
J2_BAND = 1e-4
#: Below this absolute change an element of a summary counts as unchanged (replicate diff's atol).
ATOL = 1e-12

PROBE = ("import json, numpy\n"
         "from numpy._core._multiarray_umath import __cpu_baseline__, __cpu_dispatch__, __cpu_features__\n"
         "from threadpoolctl import threadpool_info\n"
         "print(json.dumps({'numpy': numpy.__version__, 'baseline': list(__cpu_baseline__),\n"
         "  'found': [f for f in __cpu_dispatch__ if __cpu_features__[f]],\n"
         "  'not_found': [f for f in __cpu_dispatch__ if not __cpu_features__[f]],\n"
         "  'blas': sorted({(i.get('architecture'), i.get('version')) for i in threadpool_info()\n"
         "                  if i.get('internal_api') == 'openblas'})}))\n")


# --------------------------------------------------------------------------- trees
def environ(overrides: dict) -> dict:
    env = dict(os.environ)
    for k, v in overrides.items():
        if v is None:
            env.pop(k, None)
        else:
            env[k] = v
    return env


def probe(overrides: dict) -> dict:
    """NumPy's SIMD dispatch and the OpenBLAS kernels as a process in this environment sees them."""
    p = subprocess.run([sys.executable, "-c", PROBE], capture_output=True, text=True, env=environ(overrides))
    if p.returncode != 0:
        return {"error": (p.stderr.strip().splitlines() or ["(no message)"])[-1]}
    return json.loads(p.stdout)


def source_digest(tree: Path) -> str:
    """SHA-256 over the files that decide the results (paths and bytes; caches skipped)."""
    h = hashlib.sha256()
    files = [tree / "Snakefile", tree / "environment.lock"]
    for d in ("src", "data", "workflow"):
        files += sorted(p for p in (tree / d).rglob("*") if p.is_file() and "__pycache__" not in p.parts)
    for p in files:
        if p.is_file():
            h.update(p.relative_to(tree).as_posix().encode() + b"\0" + p.read_bytes() + b"\0")
    return h.hexdigest()[:12]


def snakemake_log_wall(tree: Path) -> float | None:
    """The ``Elapsed time`` of the newest Snakemake log of a reused tree [s]."""
    logs = sorted((tree / ".snakemake" / "log").glob("*.snakemake.log"))
    if not logs:
        return None
    m = re.search(r"Elapsed time: (\d+):(\d+):([\d.]+)", logs[-1].read_text(errors="replace"))
    return None if m is None else 3600 * int(m[1]) + 60 * int(m[2]) + float(m[3])


def failed_jobs(tree: Path, log: str | None = None) -> list[dict]:
    """The jobs a Snakemake run reports as failed (``Error in rule``), each with the last line
    of its log; ``log`` is the run's output (default: the tree's newest Snakemake log)."""
    if log is None:
        logs = sorted((tree / ".snakemake" / "log").glob("*.snakemake.log"))
        log = logs[-1].read_text(errors="replace") if logs else ""
    out = []
    for m in re.finditer(r"Error in rule (\S+):.*?log: (\S+)", log, re.S):
        f = tree / m[2]
        last = (f.read_text(errors="replace").strip().splitlines() or ["(empty log)"])[-1] if f.is_file() else "(no log)"
        out.append({"rule": m[1], "log": m[2], "last_line": last[:300]})
    return out


def build(label: str, dest: Path, rev: str) -> dict:
    """Export ``rev`` to ``dest`` and run the whole DAG there in environment ``label``."""
    if dest.exists() and any(dest.iterdir()):
        sys.exit(f"bench_kernels: {dest} exists and is not empty (reuse it with --reuse {dest}={label})")
    dest.mkdir(parents=True, exist_ok=True)
    tar = subprocess.run(["git", "archive", rev], cwd=ROOT, capture_output=True, check=True).stdout
    subprocess.run(["tar", "-x", "-C", str(dest)], input=tar, check=True)
    # the committed figure files stay, as in a clone: the figure rule keeps or rewrites them, and a
    # file whose job did not run is older than every summary ('not rebuilt', item3)
    digest = source_digest(dest)
    env = environ(ENVIRONMENTS[label][1])
    env["PYTHONPATH"] = str(dest / "src")
    print(f"building {label} in {dest} ...", file=sys.stderr, flush=True)
    t0 = time.perf_counter()
    p = subprocess.run([str(SNAKEMAKE), "--cores", "2", "--keep-going"], cwd=dest, env=env, capture_output=True,
                       text=True)
    wall = time.perf_counter() - t0
    log = p.stdout + p.stderr
    (dest / "bench_kernels.log").write_text(log)
    failed = failed_jobs(dest, log)
    if p.returncode != 0 and not failed:
        sys.exit(f"bench_kernels: snakemake failed in {dest} ({label}, rc {p.returncode}):\n{p.stderr[-2000:]}")
    return {"wall_s": round(wall, 1), "wall_from": "this run" + (", jobs failed" if failed else ""), "digest": digest,
            "snakemake_rc": p.returncode, "failed_jobs": failed}


def tree_numerics(results: Path) -> tuple[dict | None, list, list]:
    """The ``provenance.numerics`` of the first summary; what the tree's summaries record of
    each OpenBLAS library any job loaded (``version kernel``, e.g. ``0.3.30 Haswell``); and the
    conflicts: a library, NumPy's SIMD features or the variables recorded differently by two
    summaries (none for a build in one environment; which libraries a job loads varies)."""
    first, kernels, simd, env = None, {}, set(), set()
    for s in sorted(results.glob("*/*/summary.json")):
        n = json.loads(s.read_text()).get("provenance", {}).get("numerics")
        if n is None:
            continue
        first = first or n
        for lib in n.get("libraries", []):
            if lib.get("internal_api") == "openblas":
                kernels.setdefault(f"{lib.get('version')}", set()).add(lib.get("architecture") or "?")
        simd.add(json.dumps(n.get("numpy_simd"), sort_keys=True))
        env.add(json.dumps(n.get("env"), sort_keys=True))
    conflicts = [f"OpenBLAS {v}: {' / '.join(sorted(a))}" for v, a in sorted(kernels.items()) if len(a) > 1]
    conflicts += ["NumPy SIMD features"] * (len(simd) > 1) + ["OPENBLAS_* / NPY_* variables"] * (len(env) > 1)
    loaded = [f"{v} {'/'.join(sorted(a))}" for v, a in sorted(kernels.items(), reverse=True)]
    return first, loaded, conflicts


# --------------------------------------------------------------------------- item 1: controllers
def controllers(results: Path) -> dict:
    """``{(result, path): entry}`` of every systems.json entry whose path names a controller."""
    out = {}
    for f in sorted(results.glob("*/*/systems.json")):
        result = f.parent.relative_to(results).as_posix()

        def walk(o, path):
            if isinstance(o, dict):
                if {"A", "B", "C", "D"} <= set(o):
                    if "controller" in path.rsplit("/", 1)[-1]:
                        out[(result, path)] = o
                    return
                for k, v in o.items():
                    walk(v, f"{path}/{k}")
            elif isinstance(o, list):
                for i, v in enumerate(o):
                    walk(v, f"{path}[{i}]")

        walk(json.loads(f.read_text()), "")
    return out


#: The summary key holding the cost of a controller that is not its result's ``J2``.
COST_KEYS = {("synthesis/forbes2011_spr_h2", "/controller_cold"): "J2_certified",
             ("forbes2012/margins", "/hybrid_controller"): "hybrid_J",
             ("forbes2012/h2", "/h2_controller"): "closed_loop_h2_norm"}


def cost_of(result: str, path: str, values: dict) -> tuple[str | None, float | None]:
    m = re.fullmatch(r"/(designs_optimized|designs)\[(\d+)\]/controller", path)
    if m:
        key = "J2_optimized" if m[1] == "designs_optimized" else "J2_at_published"
        seq = values.get(key)
        i = int(m[2])
        return f"{key}[{i}]", (seq[i] if isinstance(seq, list) and i < len(seq) else None)
    key = COST_KEYS.get((result, path), "J2" if path == "/controller" else None)
    return key, (values.get(key) if key else None)


def _mats(e: dict):
    A, B, C, D = (np.atleast_2d(np.asarray(e[k], dtype=float)) for k in "ABCD")
    ts = (e.get("parameters") or {}).get("Ts")
    return A, B, C, D, (None if ts is None else float(ts))


def _response(A, B, C, D, ts, w: np.ndarray) -> np.ndarray:
    """G at s = j w (or z = exp(j w ts)), shape (len(w), p, m); w = inf gives D."""
    n = A.shape[0]
    G = np.empty((len(w),) + D.shape, dtype=complex)
    fin = np.isfinite(w)
    G[~fin] = D
    if fin.any() and n:
        s = np.exp(1j * w[fin] * ts) if ts else 1j * w[fin]
        M = s[:, None, None] * np.eye(n) - A
        G[fin] = C @ np.linalg.solve(M, np.broadcast_to(B, (len(s),) + B.shape)) + D
    elif fin.any():
        G[fin] = D
    return G


def _sigma(G: np.ndarray) -> np.ndarray:
    return np.linalg.svd(G, compute_uv=False)[:, 0] if G.shape[1] * G.shape[2] > 1 else np.abs(G[:, 0, 0])


def linf(resp, ts) -> float:
    """sup_w sigma_max(resp(w)) on the grid, 0 and infinity, each grid peak refined."""
    from scipy.optimize import minimize_scalar

    top = math.pi / ts if ts else W_MAX
    w = np.concatenate([[0.0], np.logspace(math.log10(W_MIN), math.log10(top), GRID_POINTS),
                        [] if ts else [np.inf]])
    with np.errstate(all="ignore"):
        s = _sigma(resp(w))
    s = np.where(np.isfinite(s), s, np.inf)
    best = float(s.max())
    grid = s[1:GRID_POINTS + 1]
    # refine the largest interior peaks (local maxima of the grid)
    peaks = [k for k in range(1, GRID_POINTS - 1) if grid[k] >= grid[k - 1] and grid[k] >= grid[k + 1]]
    for k in sorted(peaks, key=lambda k: -grid[k])[:5]:
        lo, hi = math.log10(w[k]), math.log10(w[k + 2])  # w[k+1] is grid point k
        r = minimize_scalar(lambda x: -float(_sigma(resp(np.array([10 ** x])))[0]), bounds=(lo, hi),
                            method="bounded", options={"xatol": 1e-10})
        best = max(best, -float(r.fun))
    return best


def _coords(e: dict) -> dict:
    out = {k: np.atleast_2d(np.asarray(e[k], dtype=float)) for k in "ABCD"}
    for k, v in sorted((e.get("parameters") or {}).items()):
        out[f"parameters.{k}"] = np.atleast_1d(np.asarray(v, dtype=float))
    return out


def balanced(e: dict) -> dict | None:
    """The controller in a balanced realization (core.lti.balanced_realization: states in
    decreasing Hankel singular value) with a sign convention (the largest-magnitude entry of
    each row of B positive): a function of the transfer function alone when the Hankel
    singular values are distinct. None for a discrete or an unstable controller."""
    if str(ROOT / "src") not in sys.path:
        sys.path.insert(0, str(ROOT / "src"))
    from replicate.core.lti import balanced_realization

    A, B, C, D, ts = _mats(e)
    if ts or A.shape[0] == 0 or np.linalg.eigvals(A).real.max() >= 0:
        return None
    Ab, Bb, Cb = (np.array(x, dtype=float) for x in balanced_realization(A, B, C))
    for i in range(Ab.shape[0]):
        if Bb[i, np.argmax(np.abs(Bb[i]))] < 0:
            Ab[i, :] *= -1
            Ab[:, i] *= -1
            Bb[i] *= -1
            Cb[:, i] *= -1
    return {"A": Ab, "B": Bb, "C": Cb, "D": D}


def coord_diff(ea: dict, eb: dict) -> tuple[float, int, int]:
    """Largest relative entry change, entries moving beyond COORD_RTOL, entries compared.
    An entry counts relative to the larger of its two values; entries below 1e-12 of their
    matrix's largest are zeros (structural zeros written as round-off)."""
    ca, cb = _coords(ea), _coords(eb)
    worst, moved, total = 0.0, 0, 0
    for k in sorted(set(ca) | set(cb)):
        if k not in ca or k not in cb or ca[k].shape != cb[k].shape:
            return math.inf, -1, -1
        a, b = ca[k], cb[k]
        total += a.size
        scale = np.maximum(np.abs(a), np.abs(b))
        floor = 1e-12 * max(float(scale.max(initial=0.0)), 1e-300)
        d = np.abs(a - b)
        rel = np.where(scale > floor, d / np.where(scale > floor, scale, 1.0), 0.0)
        worst = max(worst, float(rel.max(initial=0.0)))
        moved += int((rel > COORD_RTOL).sum())
    return worst, moved, total


def compare_controller(ea: dict, eb: dict, rng) -> dict:
    Aa, Ba, Ca, Da, tsa = _mats(ea)
    Ab, Bb, Cb, Db, tsb = _mats(eb)
    cd, moved, total = coord_diff(ea, eb)
    pa, pb = ea.get("parameters") or {}, eb.get("parameters") or {}
    par = {"A": [[0.0]], "B": [[0.0]], "C": [[0.0]], "D": [[0.0]]}
    prel = coord_diff(dict(par, parameters=pa), dict(par, parameters=pb))[0] if (pa or pb) else None
    try:
        ba, bb = balanced(ea), balanced(eb)
        brel = None if ba is None or bb is None else coord_diff(ba, bb)[0]
    except (np.linalg.LinAlgError, ValueError):
        brel = None
    out = {"coord_rel": cd, "coords_moved": moved, "coords": total, "parameters_rel": prel, "balanced_rel": brel}
    if Da.shape != Db.shape or tsa != tsb:
        return dict(out, hinf_rel=math.inf, hinf_ref=None, floor=None)
    ga = lambda w: _response(Aa, Ba, Ca, Da, tsa, w)  # noqa: E731
    gb = lambda w: _response(Ab, Bb, Cb, Db, tsb, w)  # noqa: E731
    na = linf(ga, tsa)
    nd = linf(lambda w: ga(w) - gb(w), tsa)
    floor = 0.0
    for (A, B, C, D, ts), g, nrm in (((Aa, Ba, Ca, Da, tsa), ga, na), ((Ab, Bb, Cb, Db, tsb), gb, None)):
        n = A.shape[0]
        if n == 0:
            continue
        T, _ = np.linalg.qr(rng.standard_normal((n, n)))
        gt = lambda w, T=T, A=A, B=B, C=C, D=D, ts=ts: _response(T @ A @ T.T, T @ B, C @ T.T, D, ts, w)  # noqa: E731
        ref = nrm if nrm is not None else linf(g, ts)
        floor = max(floor, linf(lambda w, g=g, gt=gt: g(w) - gt(w), ts) / ref if ref > 0 else 0.0)
    return dict(out, hinf_ref=na, hinf_rel=(nd / na if na > 0 else (0.0 if nd == 0 else math.inf)), floor=floor)


def classify(c: dict) -> str:
    """identical | same | gauge | valley | other optimum (see the module docstring)."""
    if c.get("missing"):
        return "missing"
    if c["coord_rel"] == 0:
        return "identical"
    if c["hinf_rel"] > GAUGE_RTOL or (c.get("parameters_rel") or 0) > GAUGE_RTOL:
        return "valley" if c.get("J_rel") is None or c["J_rel"] <= J2_BAND else "other optimum"
    return "gauge" if c["coord_rel"] > COORD_GAUGE else "same"


def item1(ref: Path, other: Path) -> list[dict]:
    ka, kb = controllers(ref / "results"), controllers(other / "results")
    rng = np.random.default_rng(24)
    rows = []
    for key in sorted(set(ka) | set(kb)):
        result, path = key
        va = _values(ref / "results" / result)
        vb = _values(other / "results" / result)
        jkey, ja = cost_of(result, path, va)
        _, jb = cost_of(result, path, vb)
        row = {"result": result, "path": path, "design": f"{result} {path.removesuffix('/controller').lstrip('/')}".strip(),
               "cost_key": jkey, "J_ref": ja, "J_other": jb,
               "J_rel": (abs(ja - jb) / max(abs(ja), abs(jb)) if isinstance(ja, (int, float)) and
                         isinstance(jb, (int, float)) and max(abs(ja), abs(jb)) > 0 else None)}
        if key not in ka or key not in kb:
            row.update(missing="ref" if key not in ka else "other", coord_rel=None, hinf_rel=None)
        else:
            row.update(compare_controller(ka[key], kb[key], rng))
        row["class"] = classify(row)
        rows.append(row)
    return rows


# --------------------------------------------------------------------------- item 2: summaries
def _values(rdir: Path) -> dict:
    f = rdir / "summary.json"
    return json.loads(f.read_text()).get("values", {}) if f.is_file() else {}


def _flat(x, prefix: str, out: dict) -> None:
    if isinstance(x, dict):
        for k in sorted(x):
            _flat(x[k], f"{prefix}.{k}" if prefix else str(k), out)
    elif isinstance(x, list):
        for i, v in enumerate(x):
            _flat(v, f"{prefix}[{i}]", out)
    else:
        out[prefix] = x


def _isnum(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def item2(ref: Path, other: Path, mcap: bool) -> list[dict]:
    """Per result: its summary's ``values`` compared element by element (numbers: relative
    change ``|a - b| / max(|a|, |b|)`` where ``|a - b|`` > ATOL; anything else: equal or not),
    and per top-level field as ``replicate diff`` counts it (a field differs when an element
    differs beyond ``ATOL + COORD_RTOL * max(|a|, |b|)`` or a non-number changes)."""
    ra, rb = ref / "results", other / "results"
    names = sorted({p.parent.relative_to(ra).as_posix() for p in ra.glob("*/*/summary.json")}
                   | {p.parent.relative_to(rb).as_posix() for p in rb.glob("*/*/summary.json")})
    rows = []
    for name in names:
        fa, fb = ra / name / "summary.json", rb / name / "summary.json"
        if not (fa.is_file() and fb.is_file()):
            rows.append({"result": name, "missing": "ref" if not fa.is_file() else "other"})
            continue
        sa, sb = json.loads(fa.read_text()), json.loads(fb.read_text())
        va, vb = sa.get("values", {}), sb.get("values", {})
        row = {"result": name, "status_ref": sa.get("status"), "status_other": sb.get("status"),
               "fields": 0, "fields_differ": 0, "fields_beyond_10pct": 0, "elements": 0, "elements_beyond_1e-9": 0,
               "elements_beyond_10pct": 0, "non_numeric_changed": 0, "max_rel": 0.0, "at": None}
        for field in sorted(set(va) | set(vb)):
            xa, xb = {}, {}
            _flat(va.get(field, "<absent>"), field, xa)
            _flat(vb.get(field, "<absent>"), field, xb)
            differ = beyond10 = False
            for k in sorted(set(xa) | set(xb)):
                row["elements"] += 1
                a, b = xa.get(k, "<absent>"), xb.get(k, "<absent>")
                if a is None and b is None:
                    continue
                if not (_isnum(a) and _isnum(b)):
                    if a != b or type(a) is not type(b):
                        row["non_numeric_changed"] += 1
                        differ = beyond10 = True
                    continue
                a, b = float(a), float(b)
                if a == b or (math.isnan(a) and math.isnan(b)):
                    continue
                d = abs(a - b)
                if d <= ATOL:
                    continue
                r = d / max(abs(a), abs(b)) if math.isfinite(d) else math.inf
                if r > COORD_RTOL:
                    row["elements_beyond_1e-9"] += 1
                    differ = True
                if r > 0.1:
                    row["elements_beyond_10pct"] += 1
                    beyond10 = True
                if r > row["max_rel"]:
                    row["max_rel"], row["at"] = r, k
            row["fields"] += 1
            row["fields_differ"] += differ
            row["fields_beyond_10pct"] += beyond10
        rows.append(row)
    if mcap:
        p = subprocess.run([sys.executable, "-m", "replicate", "diff", str(ra), str(rb), "--json"],
                           capture_output=True, text=True, env=dict(os.environ, PYTHONPATH=str(ROOT / "src")))
        try:
            doc = json.loads(p.stdout)
        except json.JSONDecodeError:
            sys.exit(f"bench_kernels: replicate diff --json failed (rc {p.returncode}): {p.stderr[-500:]}")
        by = {r["result"]: r for r in rows}
        for r in doc.get("rows", []):
            if not str(r.get("file", "")).endswith(".mcap"):
                continue
            name = "/".join(Path(r["file"]).parts[:2])
            row = by.get(name)
            if row is None or r.get("max_rel") is None:
                continue
            if r["max_rel"] > row.get("mcap_max_rel", -1.0):
                row["mcap_max_rel"] = r["max_rel"]
                row["mcap_at"] = f"{Path(r['file']).name} {r['channel']}.{r['field']}"
            row["mcap_fields_differ"] = row.get("mcap_fields_differ", 0) + int(not r.get("equal", True))
    return rows


# --------------------------------------------------------------------------- item 3: figures
def committed_figures() -> dict:
    """``{path: blob sha1}`` of the committed figures at HEAD (png and pdf)."""
    out = subprocess.run(["git", "ls-tree", "-r", "HEAD", "--", "figures"], cwd=ROOT, capture_output=True,
                         text=True, check=True).stdout
    figs = {}
    for line in out.splitlines():
        meta, path = line.split("\t", 1)
        if re.fullmatch(r"figures/[^/]+/[^/]+\.(png|pdf|marks\.json\.gz)", path):
            figs[path] = meta.split()[2]
    return figs


def _blob(data: bytes) -> str:
    return hashlib.sha1(b"blob %d\0" % len(data) + data).hexdigest()


def _pixels(data: bytes):
    from PIL import Image

    with Image.open(io.BytesIO(data)) as im:
        return im.mode, np.asarray(im)


def item3(tree: Path, figs: dict) -> dict:
    """The committed figures against the tree's: byte-identical, differing (PNGs also pixel by
    pixel), missing, or not rebuilt (older than the tree's oldest summary: a reused tree whose
    figure job did not run still holds the committed file, which must not count as identical)."""
    summaries = list((tree / "results").glob("*/*/summary.json"))
    t0 = min((p.stat().st_mtime for p in summaries), default=0.0)
    same, differ, missing, stale, png_pixel_same = [], [], [], [], 0
    for path, sha in figs.items():
        f = tree / path
        if not f.is_file():
            missing.append(path)
            continue
        if f.stat().st_mtime < t0:
            stale.append(path)
            continue
        data = f.read_bytes()
        if _blob(data) == sha:
            same.append(path)
            continue
        differ.append(path)
        if path.endswith(".png"):
            old = subprocess.run(["git", "cat-file", "blob", sha], cwd=ROOT, capture_output=True, check=True).stdout
            (ma, pa), (mb, pb) = _pixels(old), _pixels(data)
            png_pixel_same += ma == mb and pa.shape == pb.shape and bool((pa == pb).all())
    png = [p for p in figs if p.endswith(".png")]
    pdf = [p for p in figs if p.endswith(".pdf")]
    return {"total": len(figs), "identical": len(same),
            "png_total": len(png), "png_identical": sum(p.endswith(".png") for p in same),
            "png_pixel_identical_bytes_differ": png_pixel_same,
            "pdf_total": len(pdf), "pdf_identical": sum(p.endswith(".pdf") for p in same),
            "marks_total": len(figs) - len(png) - len(pdf), "marks_identical": sum(p.endswith(".gz") for p in same),
            "differ": differ, "missing": missing, "not_rebuilt": stale}


# --------------------------------------------------------------------------- output
def _g(x, spec=".2e") -> str:
    if x is None:
        return "-"
    if isinstance(x, float) and math.isinf(x):
        return "inf"
    if x == 0:
        return "0"
    return format(x, spec)


def _table(header, rows) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    lines += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(lines)


def markdown(doc: dict) -> str:
    out = []
    out.append("## Builds\n")
    out.append(_table(["tree", "environment", "variables recorded", "OpenBLAS kernels (threadpoolctl, per version)",
                       "NumPy SIMD found", "source", "wall [s]", "dir"],
                      [[lab, t["description"], t["variables"] or "-", ", ".join(t["kernels"]) or "?",
                        " ".join(t["simd_found"] or []) or "-",
                        t["digest"], _g(t["wall_s"], ".1f") + f" ({t['wall_from']})", t["dir"]]
                       for lab, t in doc["trees"].items()]))
    for note in doc["notes"]:
        out.append(f"\n- {note}")
    ref = doc["ref"]
    out.append(f"\n\n## Designs (issue item 1): every controller against `{ref}`\n")
    out.append(f"rel H-inf diff: ||K_other - K_{ref}||_inf / ||K_{ref}||_inf, sigma_max on {GRID_POINTS} log-spaced "
               f"frequencies {W_MIN:g}..{W_MAX:g} rad/s (pi/Ts for a discrete controller) plus 0 and infinity, "
               f"the 5 largest grid peaks refined by a bounded scalar search between their grid neighbours. "
               f"floor: the same measure between a controller and an orthogonally similar realization of "
               f"itself (the evaluation's round-off). coords: the largest relative change of an entry of A, B, C, "
               f"D or a stored parameter (entries moved beyond {COORD_RTOL:g} / entries); balanced coords: the "
               f"same after a balanced realization with signs fixed. J: the result's J2 (another cost key in "
               f"parentheses). Classes: same (H-inf diff <= {GAUGE_RTOL:g}, coords <= {COORD_GAUGE:g}), gauge "
               f"(H-inf diff <= {GAUGE_RTOL:g}, coords beyond {COORD_GAUGE:g}), valley (H-inf diff or a parameter "
               f"beyond {GAUGE_RTOL:g}, rel dJ <= {J2_BAND:g}: different controllers of equal J2), other optimum "
               f"(rel dJ beyond {J2_BAND:g}).")
    for other, rows in doc["designs"].items():
        pair = doc["pairs"][other]
        out.append(f"\n### `{ref}` vs `{other}`" + ("" if pair["same_source"] else
                   f" (WARNING: sources differ, {doc['trees'][ref]['digest']} vs {doc['trees'][other]['digest']}: "
                   f"the differences may include code changes; build one environment at both sources to tell)") + "\n")
        quiet = [r for r in rows if r["class"] == "identical"]
        shown = [r for r in rows if r not in quiet]
        out.append(_table(["design", "J ref", "J other", "rel dJ", "rel H-inf diff", "floor", "coords (moved/all)",
                           "balanced coords", "class"],
                          [[r["design"] + ("" if r["cost_key"] in (None, "J2") or "[" in (r["cost_key"] or "")
                                           else f" ({r['cost_key']})"),
                            _g(r["J_ref"], ".10g"), _g(r["J_other"], ".10g"), _g(r["J_rel"]), _g(r["hinf_rel"]),
                            _g(r.get("floor")),
                            (f"{_g(r['coord_rel'])} ({r['coords_moved']}/{r['coords']})"
                             if r.get("coords") else _g(r["coord_rel"])), _g(r.get("balanced_rel")), r["class"]]
                           for r in shown]))
        if not shown:
            out.append("(every controller bit-identical)")
        if quiet:
            out.append(f"\nBit-identical in both trees ({len(quiet)}): " + ", ".join(r["design"] for r in quiet))
        counts = {}
        for r in rows:
            counts[r["class"]] = counts.get(r["class"], 0) + 1
        out.append("\nClasses: " + ", ".join(f"{k} {v}" for k, v in sorted(counts.items())))
    out.append(f"\n\n## Largest relative change per result against `{ref}`\n")
    out.append(f"Summary values, recursively, each number whose absolute change is above {ATOL:g}: the largest "
               f"relative change |a - b| / max(|a|, |b|) and where (`!` marks a status change). Totals count the "
               f"top-level fields as `replicate diff` does (a field differs when an element moves beyond "
               f"{COORD_RTOL:g} relative or a text changes), and the numeric elements.")
    others = list(doc["summaries"])
    names = sorted({r["result"] for o in others for r in doc["summaries"][o]})
    by = {o: {r["result"]: r for r in doc["summaries"][o]} for o in others}
    body = []
    for name in names:
        row = [name]
        for o in others:
            r = by[o].get(name)
            if r is None or "missing" in r:
                row.append(f"missing in `{ref if r and r['missing'] == 'ref' else o}`")
                continue
            cell = _g(r["max_rel"]) + (f" `{r['at'][:40]}`" if r["at"] else "")
            if r["non_numeric_changed"]:
                cell += f" (+{r['non_numeric_changed']} text)"
            if r["status_ref"] != r["status_other"]:
                cell += f" !{r['status_ref']}->{r['status_other']}"
            if "mcap_max_rel" in r:
                cell += f"; mcap {_g(r['mcap_max_rel'])}"
            row.append(cell)
        body.append(row)
    out.append("\n" + _table(["result"] + [f"`{o}`" for o in others], body))
    tot = []
    for o in others:
        rs = [r for r in doc["summaries"][o] if "missing" not in r]
        t = {k: sum(r[k] for r in rs) for k in ("fields", "fields_differ", "fields_beyond_10pct", "elements",
                                               "elements_beyond_1e-9", "elements_beyond_10pct",
                                               "non_numeric_changed")}
        t["status_changed"] = sum(r["status_ref"] != r["status_other"] for r in rs)
        t["results_changed"] = sum(bool(r["max_rel"] or r["non_numeric_changed"]) for r in rs)
        doc["summaries_total"][o] = t
        tot.append([f"`{o}`", f"{t['results_changed']} / {len(rs)}", f"{t['fields_differ']} / {t['fields']}",
                    t["fields_beyond_10pct"], f"{t['elements_beyond_1e-9']} / {t['elements']}",
                    t["elements_beyond_10pct"], t["non_numeric_changed"], t["status_changed"]])
    out.append("\n\n" + _table(["vs", "results changed", "fields differ", "fields > 10 %", "elements > 1e-9",
                                 "elements > 10 %", "texts changed", "status changed"], tot))
    out.append("\n\n## Committed figure files byte-identical after the build (the figure rule)\n")
    out.append(_table(["tree", "identical / total", "PNG identical", "PDF identical", "marks identical",
                       "PNG bytes differ, pixels equal", "missing / not rebuilt", "differ"],
                      [[lab, f"{f['identical']} / {f['total']}", f"{f['png_identical']} / {f['png_total']}",
                        f"{f['pdf_identical']} / {f['pdf_total']}",
                        f"{f.get('marks_identical', 0)} / {f.get('marks_total', 0)}", f["png_pixel_identical_bytes_differ"],
                        f"{len(f['missing'])} / {len(f['not_rebuilt'])}", ", ".join(p.removeprefix("figures/") for p in f["differ"]) or "-"]
                       for lab, f in doc["figures"].items()]))
    return "\n".join(out) + "\n"


def _jsonable(x):
    if isinstance(x, float) and not math.isfinite(x):
        return None if math.isnan(x) else ("inf" if x > 0 else "-inf")
    if isinstance(x, dict):
        return {k: _jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    if isinstance(x, np.generic):
        return x.item()
    return x


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=" ".join(__doc__.split("\n\n")[0].split()),
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--envs", nargs="*", default=list(ENVIRONMENTS), choices=list(ENVIRONMENTS),
                    help="environments to build (default: all; those given with --reuse are not rebuilt)")
    ap.add_argument("--reuse", nargs="*", default=[], metavar="DIR=LABEL",
                    help="an existing complete build (DIR/results, DIR/figures) standing for LABEL")
    ap.add_argument("--ref", help="the tree the others are compared with (default: the first)")
    ap.add_argument("--rev", default="HEAD", help="the revision to build (default: %(default)s)")
    ap.add_argument("--keep", type=Path, help="build into DIR/<label> and keep the trees (default: a temporary "
                                              "directory, removed)")
    ap.add_argument("--mcap", action="store_true", help="also the MCAP fields (replicate diff --json; slower)")
    ap.add_argument("--json", type=Path, help="write the measurements here")
    args = ap.parse_args(argv)

    trees, notes = {}, []
    for item in args.reuse:
        d, sep, label = item.partition("=")
        if not sep or not label:
            ap.error(f"--reuse {item}: expected DIR=LABEL")
        d = Path(d).resolve()
        if not (d / "results").is_dir():
            ap.error(f"--reuse {item}: {d}/results does not exist")
        trees[label] = {"dir": str(d), "description": (ENVIRONMENTS[label][0] + " (reused)" if label in ENVIRONMENTS else "reused"),
                        "wall_s": snakemake_log_wall(d), "wall_from": "its Snakemake log", "digest": source_digest(d),
                        "failed_jobs": failed_jobs(d)}
        for f in trees[label]["failed_jobs"]:
            notes.append(f"{label}: job {f['rule']} FAILED in its last Snakemake run: {f['last_line']}")
    base = args.keep or Path(tempfile.mkdtemp(prefix="bench-kernels-"))
    rev = subprocess.run(["git", "rev-parse", "--short", args.rev], cwd=ROOT, capture_output=True, text=True,
                         check=True).stdout.strip()
    try:
        for label in args.envs:
            if label in trees:
                continue
            pr = probe(ENVIRONMENTS[label][1])
            if label == "npy-noavx512":
                have = probe({}).get("found", [])
                if not set(AVX512_FEATURES) & set(have):
                    notes.append(f"npy-noavx512 skipped: NumPy finds none of {', '.join(AVX512_FEATURES)} on this "
                                 f"machine (found: {' '.join(have) or 'none'}), so there is no AVX-512 dispatch to disable")
                    continue
            if "error" in pr:
                notes.append(f"{label} skipped: a probe process in that environment failed: {pr['error']}")
                continue
            dest = base / label
            info = build(label, dest, rev)
            trees[label] = {"dir": str(dest), "description": ENVIRONMENTS[label][0] + f" (built at {rev})", **info}
            trees[label]["probe"] = pr
            for f in info["failed_jobs"]:
                notes.append(f"{label}: job {f['rule']} FAILED (the DAG went on with --keep-going; what depends on "
                             f"it is missing): {f['last_line']}")
            if label == "npy-noavx512":
                notes.append(f"npy-noavx512: with NPY_DISABLE_CPU_FEATURES=\"{ENVIRONMENTS[label][1]['NPY_DISABLE_CPU_FEATURES']}\" "
                             f"NumPy {pr.get('numpy')} finds {' '.join(pr.get('found', [])) or 'nothing'} beyond its "
                             f"baseline {' '.join(pr.get('baseline', []))} (not found: {' '.join(pr.get('not_found', []))})")
        for label, t in trees.items():
            n, loaded, conflicts = tree_numerics(Path(t["dir"]) / "results")
            t.update(numerics=n, kernels=loaded, conflicts=conflicts,
                     simd_found=(n or {}).get("numpy_simd", {}).get("found"),
                     variables=" ".join(f"{k}={v}" for k, v in sorted(((n or {}).get("env") or {}).items())))
            if conflicts:
                notes.append(f"{label}: its summaries disagree on {'; '.join(conflicts)} (a mixed build?)")
        if not trees:
            sys.exit("bench_kernels: nothing to compare")
        ref = args.ref or next(iter(trees))
        if ref not in trees:
            ap.error(f"--ref {ref}: no such tree ({', '.join(trees)})")
        figs = committed_figures()
        doc = {"ref": ref, "rev": rev, "trees": trees, "notes": notes, "pairs": {}, "designs": {}, "summaries": {}, "summaries_total": {},
               "figures": {}, "thresholds": {"COORD_RTOL": COORD_RTOL, "GAUGE_RTOL": GAUGE_RTOL, "ATOL": ATOL},
               "grid": {"w_min": W_MIN, "w_max": W_MAX, "points": GRID_POINTS, "peaks_refined": 5}}
        for label, t in trees.items():
            if label == ref:
                continue
            a, b = Path(trees[ref]["dir"]), Path(t["dir"])
            doc["pairs"][label] = {"same_source": trees[ref]["digest"] == t["digest"]}
            doc["designs"][label] = item1(a, b)
            doc["summaries"][label] = item2(a, b, args.mcap)
        for label, t in trees.items():
            doc["figures"][label] = item3(Path(t["dir"]), figs)
        print(markdown(doc))
        if args.json:
            args.json.write_text(json.dumps(_jsonable(doc), indent=1) + "\n")
    finally:
        if args.keep is None:
            shutil.rmtree(base, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
