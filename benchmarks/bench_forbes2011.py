"""Benchmark of the Forbes 2011 single-link part (a script, not a test).

Prints, measured in one run:
  - optimizer comparison on the same start (Sec. 5 of the paper uses SQP with
    finite-difference gradients): our SLSQP / L-BFGS-B with the adjoint J2 gradient
    against SciPy SLSQP with finite differences of J2 (and of the SPR constraints), for
    the Ritz n = 5 design (start: printed Table 2 row 5, the optimizer's 20/decade grid,
    one round, no exchange step, so both solve the same problem) and for the full-order
    design of Sec. 5.3 (start of replicate.forbes2011.results.full_order). Time, final J2,
    iterations, J2 evaluations.
  - clean DAG wall time of the single-link results (two-link results excluded) on a copy
    of the tree, 2 cores (target <= 20 s); with --old REV also on a copy of git revision
    REV, the two alternated in the same run (--repeat K rounds), with the per-job timeline
    (start-end from the run's start, compute_seconds) of the last round and CPU-s of every
    process; with --overlay P1,P2,.. the new side is REV plus those working-tree files (a
    change timed against its base while others edit the rest of the tree); --dag-only skips
    the optimizer comparison.

  - with --multistart: the seeded 40-start study (replicate.forbes2011.results.full_order.multistart)
    under the primary family's weights, behind parameters.yaml 'full_order_eq7_starts' for that
    family ('full_order_start' is the same study's best under the tip-force weights), its best
    J2 values and time.

Usage: python benchmarks/bench_forbes2011.py [--no-dag | --dag-only [--old REV [--overlay P1,P2]] [--repeat K]]
       [--multistart]
"""
from __future__ import annotations

import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))


class _Trace:
    """Callback recording (elapsed time, x) per iteration; J2 is evaluated afterwards."""

    def __init__(self):
        self.t0 = time.perf_counter()
        self.points = []

    def __call__(self, xk, *args):
        self.points.append((time.perf_counter() - self.t0, np.array(xk, dtype=float)))

    def time_to(self, J_of_x, target):
        for t, x in self.points:
            if J_of_x(x) <= target:
                return t
        return None



_SKIP = shutil.ignore_patterns(".venv", ".snakemake", "__pycache__")


def _ignore(folder, names):
    """Skip the venv, Snakemake state, caches and the top-level ``results/`` (not the result
    modules in ``src/replicate/<paper>/results/``)."""
    skip = set(_SKIP(folder, names))
    if Path(folder).resolve() == ROOT.resolve():
        skip |= {"results"} & set(names)
    return skip

def _fd_slsqp(fun, x0, cons, bounds, ftol, maxiter, eps=None):
    """SciPy SLSQP with forward differences: default step ("2-point", ~1.5e-8 relative) or
    an absolute step ``eps``."""
    from scipy.optimize import minimize

    count = {"n": 0}

    def f(x):
        count["n"] += 1
        return fun(x)[0]

    opts = {"ftol": ftol, "maxiter": maxiter}
    if eps is not None:
        opts["eps"] = eps
    t = time.perf_counter()
    res = minimize(f, x0, jac="2-point" if eps is None else None, method="SLSQP", constraints=cons, bounds=bounds,
                   options=opts)
    return time.perf_counter() - t, res, count["n"]


def ritz_case(P, M, eps=None):
    from replicate.forbes2011 import optimize as design
    from replicate.forbes2011.results import table2

    r = P.table2[-1]
    x0 = np.array(list(r.h) + [r.a, r.Kp])
    om = table2.optimizer_grid(P)
    o = P.optimizer
    tr = _Trace()
    t = time.perf_counter()
    d = design.optimize_ritz(M, x0, om, margin=o.spr_margin, ftol=o.ftol, maxiter=o.maxiter, rounds=1, callback=tr)
    t_ours = time.perf_counter() - t
    cons = [{"type": "ineq", "fun": lambda x: design._ritz_constraints(x, om, o.spr_margin)[0]}]
    bounds = [(None, None)] * r.n + [(1e-3, 1e4), (1e-4, 1e4)]
    t_fd, res, nf = _fd_slsqp(lambda x: design.ritz_objective(M, x), x0, cons, bounds, o.ftol, o.maxiter, eps)
    t_hit = tr.time_to(lambda x: design.ritz_objective(M, x)[0], res.fun)
    return ("Ritz n=5" + ("" if eps is None else f" (FD step {eps:g})"), t_ours, d.J2, d.nit, d.nfev, t_fd, float(res.fun), int(res.nit), nf, bool(res.success), t_hit)


def full_case(P, M, lbfgs=False):
    from replicate.forbes2011 import optimize as design
    from replicate.forbes2011.results import full_order

    x0 = full_order.start(P, M)
    o = P.optimizer
    tr = _Trace()
    t = time.perf_counter()
    d = design.optimize_full(M, x0, ftol=o.ftol, maxiter=o.maxiter, callback=tr)
    t_ours = time.perf_counter() - t
    bounds = [(-12.0, 12.0)] * x0.size
    if lbfgs:
        from scipy.optimize import minimize

        count = {"n": 0}

        def f(x):
            count["n"] += 1
            return design.full_objective(M, x)[0]

        t = time.perf_counter()
        res = minimize(f, x0, jac="2-point", method="L-BFGS-B", bounds=bounds,
                       options={"ftol": o.ftol, "gtol": 1e-9, "maxiter": o.maxiter})
        t_fd, nf = time.perf_counter() - t, count["n"]
    else:
        t_fd, res, nf = _fd_slsqp(lambda x: design.full_objective(M, x), x0, [], bounds, o.ftol, o.maxiter)
    t_hit = tr.time_to(lambda x: design.full_objective(M, x)[0], res.fun)
    return ("full order" + (" (FD L-BFGS-B)" if lbfgs else ""), t_ours, d.J2, d.nit, d.nfev, t_fd, float(res.fun), int(res.nit), nf, bool(res.success), t_hit)


def _copy_tree(rev=None, overlay=()) -> Path:
    """A clean copy of the working tree (``rev`` None) or of git revision ``rev``; with
    ``overlay`` (paths relative to the root) those working-tree files are copied over the
    revision: a change timed against its base while others edit the rest of the tree."""
    tmp = Path(tempfile.mkdtemp(prefix="bench-forbes2011-")) / "tree"
    if rev is None:
        shutil.copytree(ROOT, tmp, ignore=_ignore)
    else:
        tmp.mkdir()
        arc = subprocess.run(["git", "archive", rev], cwd=ROOT, capture_output=True, check=True).stdout
        subprocess.run(["tar", "-x", "-C", str(tmp)], input=arc, check=True)
        (tmp / ".venv").symlink_to(ROOT / ".venv")
        for rel in overlay:
            (tmp / rel).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / rel, tmp / rel)
    return tmp


def run_dag(tmp: Path, args) -> dict:
    """Run ``snakemake --cores 2 ARGS`` in the copy ``tmp``.

    Returns ``{"wall", "cpu", "jobs"}``: wall time [s], CPU time [s] of every process of the
    run (user + system; robust to other load on the machine) and, per job (its log file under
    results/logs/), ``(start, end, compute_seconds)``: start = the log's birth time, end = its
    last write, both [s] from the start of the run; compute_seconds from the summary
    (None for figures and checks).
    """
    import json
    import os
    import resource

    cmd = [sys.executable, "-m", "snakemake", "--cores", "2", *args, "--quiet", "progress"]
    c0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.time()
    p = subprocess.run(cmd, cwd=tmp, capture_output=True, text=True,
                       env={**os.environ, "PYTHONPATH": "src"})
    wall = time.time() - t0
    c1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode != 0:
        sys.exit(f"benchmark: snakemake failed in {tmp}:\n{p.stderr[-2000:]}")
    jobs = {}
    for log in sorted((tmp / "results" / "logs").rglob("*.log")):
        born, mod = subprocess.run(["stat", "-c", "%.9W %.9Y", str(log)], capture_output=True, text=True,
                                   check=True).stdout.split()
        name = str(log.relative_to(tmp / "results" / "logs"))[:-4]
        summ = tmp / "results" / (name + "/summary.json")
        secs = json.loads(summ.read_text())["provenance"].get("compute_seconds") if summ.is_file() else None
        jobs[name] = (float(born) - t0, float(mod) - t0, secs)
    return {"wall": wall, "cpu": (c1.ru_utime - c0.ru_utime) + (c1.ru_stime - c0.ru_stime), "jobs": jobs}


def print_jobs(runs: dict) -> None:
    """Per-job table of several :func:`run_dag` results side by side (``{label: run}``):
    start-end [s] from the run's start and compute_seconds, checks folded into one line."""
    labels = list(runs)
    names = sorted({j for r in runs.values() for j in r["jobs"] if not j.endswith(".check")},
                   key=lambda j: min(r["jobs"][j][0] for r in runs.values() if j in r["jobs"]))
    print("  " + f"{'job':<36}" + "".join(f" {lab[:24]:>24}" for lab in labels))
    for j in names:
        cells = []
        for lab in labels:
            v = runs[lab]["jobs"].get(j)
            cells.append(f" {'-':>24}" if v is None else
                         f" {v[0]:6.1f}-{v[1]:5.1f} s" + (f" ({v[2]:5.2f})" if v[2] is not None else " " * 8))
        print(f"  {j:<36}" + "".join(cells))
    checks = {lab: [v for j, v in r["jobs"].items() if j.endswith(".check")] for lab, r in runs.items()}
    print(f"  {'checks (count, sum of spans)':<36}" + "".join(
        f" {len(c):>10d} {sum(e - s for s, e, _ in c):10.1f} s" for c in checks.values()))
    print("  " + f"{'wall / CPU (all processes)':<36}" + "".join(
        f" {r['wall']:9.1f} s {r['cpu']:9.1f} s" for r in runs.values()))


def _single_link_args() -> list[str]:
    from replicate.forbes2011.twolink import TWOLINK_RESULTS

    two = [e.result for e in TWOLINK_RESULTS]
    return ["--config", 'papers=["forbes2011"]', "exclude=[" + ",".join(f'"forbes2011/{r}"' for r in two) + "]"]


def dag_time(rev=None, keep=False, overlay=()):
    """Wall time [s] of the clean single-link DAG on a copy (working tree, ``rev``, or ``rev``
    with the working-tree ``overlay`` files), 2 cores; with ``keep`` also ``{result:
    compute_seconds}``, the copy's path (caller removes), the CPU time [s] of every process
    of the run and the :func:`run_dag` record."""
    tmp = _copy_tree(rev, overlay)
    try:
        run = run_dag(tmp, _single_link_args())
        if not keep:
            return run["wall"]
        secs = {j.split("/", 1)[1]: v[2] for j, v in run["jobs"].items() if v[2] is not None}
        return run["wall"], secs, tmp, run["cpu"], run
    finally:
        if not keep:
            shutil.rmtree(tmp.parent, ignore_errors=True)


def results_diff(a: Path, b: Path) -> str:
    """Last line of ``replicate diff A B`` (run from this tree)."""
    import os

    d = subprocess.run([sys.executable, "-m", "replicate", "diff", str(a), str(b)], cwd=ROOT, capture_output=True,
                       text=True, env={**os.environ, "PYTHONPATH": str(ROOT / "src")})
    return (d.stdout.strip().splitlines() or [d.stderr.strip()[-300:] or "(no output)"])[-1]


def dag_compare(old, repeat=1, overlay=()):
    """Old (git revision) and new (working tree, or ``old`` + ``overlay``) DAG alternated in one
    run; prints each round, the per-job timeline of the last round and the results diff
    (0 fields expected)."""
    import os

    rows = []
    label_new = "working tree" if not overlay else f"{old} + {len(overlay)} files"
    for k in range(repeat):
        to, so, po, co, ro = dag_time(old, keep=True)
        tn, sn, pn, cn, rn = dag_time(old if overlay else None, keep=True, overlay=overlay)
        print(f"  round {k + 1}: DAG old ({old}) {to:.1f} s wall / {co:.1f} s CPU, new ({label_new}) {tn:.1f} s "
              f"wall / {cn:.1f} s CPU; load average {os.getloadavg()[0]:.1f}", flush=True)
        rows.append((to, tn, co, cn))
        if k < repeat - 1:
            shutil.rmtree(po.parent, ignore_errors=True)
            shutil.rmtree(pn.parent, ignore_errors=True)
    print_jobs({f"old {old}": ro, "new": rn})
    print("  diff old vs new results: " + results_diff(po / "results", pn / "results"))
    shutil.rmtree(po.parent, ignore_errors=True)
    shutil.rmtree(pn.parent, ignore_errors=True)
    print(f"  mean: old {np.mean([r[0] for r in rows]):.1f} s wall / {np.mean([r[2] for r in rows]):.1f} s CPU, "
          f"new {np.mean([r[1] for r in rows]):.1f} s wall / {np.mean([r[3] for r in rows]):.1f} s CPU (target <= 20 s)")


def _arg(name, default=None):
    return sys.argv[sys.argv.index(name) + 1] if name in sys.argv else default


def main():
    from replicate.forbes2011.model import Model
    from replicate.forbes2011.params import load

    if "--dag-only" in sys.argv:
        print("Forbes 2011 single-link DAG, 2 cores")
        if "--old" in sys.argv:
            overlay = [p for p in (_arg("--overlay") or "").split(",") if p]
            dag_compare(_arg("--old"), int(_arg("--repeat", 1)), overlay)
        else:
            print(f"  clean DAG, single link, 2 cores: {dag_time():.1f} s (target <= 20 s)")
        return
    P = load(ROOT / "data" / "forbes2011")
    M = Model(P.link, P.disc, P.mu, P.weights)
    print("Forbes 2011 single-link benchmark")
    print(f"  {'design':<26} {'ours [s]':>9} {'J2 ours':>10} {'it':>4} {'evals':>5}   "
          f"{'FD-SLSQP [s]':>12} {'J2 FD':>10} {'it':>4} {'evals':>5}  {'ours to J2 FD [s]':>17} {'speed-up':>8}")
    for case in (ritz_case, lambda P, M: ritz_case(P, M, 1e-3), full_case, lambda P, M: full_case(P, M, True)):
        name, t1, J1, it1, n1, t2, J2, it2, n2, ok2, th = case(P, M)
        hit = f"{th:17.3f} {t2 / th:7.1f}x" if th is not None and J2 < 1e3 else (
            f"{'never':>17} {'-':>8}" if th is None else f"{'-':>17} {'-':>8}  (FD run diverged)")
        print(f"  {name:<26} {t1:9.3f} {J1:10.6f} {it1:4d} {n1:5d}   {t2:12.3f} {J2:10.6f} {it2:4d} {n2:5d}  {hit}"
              f"{'' if ok2 else '  (FD run did not converge)'}")
    print("  speed-up = FD run total time / time our optimizer needed to reach the FD run's final J2;"
          " both start from the same point. FD = forward differences of J2 (SciPy default step unless stated).")
    if "--multistart" in sys.argv:
        from replicate.forbes2011.results import full_order

        t = time.perf_counter()
        study = full_order.multistart(P, M)
        dt = time.perf_counter() - t
        print(f"  full-order multistart (40 starts, seed 1): {dt:.1f} s; best J2 "
              + ", ".join(f"{j:.4f}" for j, _ in study[:5]))
        print("  best start: [" + ", ".join(f"{v:.3f}" for v in study[0][1]) + "]")
    if "--no-dag" not in sys.argv:
        print(f"  clean DAG, single link, 2 cores: {dag_time():.1f} s (target <= 20 s)")


if __name__ == "__main__":
    main()
