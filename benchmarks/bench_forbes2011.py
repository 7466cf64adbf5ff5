"""Benchmark of the Forbes 2011 single-link part (a script, not a test).

Prints, measured in one run:
  - optimizer comparison on the same start (Sec. 5 of the paper uses SQP with
    finite-difference gradients): our SLSQP / L-BFGS-B with the adjoint J2 gradient
    against SciPy SLSQP with finite differences of J2 (and of the SPR constraints), for
    the Ritz n = 5 design (start: printed Table 2 row 5, the optimizer's 20/decade grid,
    one round, no exchange step, so both solve the same problem) and for the full-order
    design of Sec. 5.3 (start of replicate.forbes2011.full_order). Time, final J2,
    iterations, J2 evaluations.
  - clean DAG wall time of the single-link results (two-link results excluded) on a copy
    of the tree, 2 cores (target <= 20 s); with --old REV also on a copy of git revision
    REV, the two alternated in the same run (--repeat K rounds), with the per-result
    compute_seconds of the last round; --dag-only skips the optimizer comparison.

  - with --multistart: the seeded 40-start study behind parameters.yaml 'full_order_start'
    (replicate.forbes2011.full_order.multistart), its best J2 values and time.

Usage: python benchmarks/bench_forbes2011.py [--no-dag | --dag-only [--old REV] [--repeat K]] [--multistart]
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
    from replicate.forbes2011 import design, table2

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
    from replicate.forbes2011 import design, full_order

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


def _copy_tree(rev=None) -> Path:
    """A clean copy of the working tree (``rev`` None) or of git revision ``rev``."""
    tmp = Path(tempfile.mkdtemp(prefix="bench-forbes2011-")) / "tree"
    if rev is None:
        shutil.copytree(ROOT, tmp, ignore=shutil.ignore_patterns(".venv", "results", ".snakemake", "__pycache__"))
    else:
        tmp.mkdir()
        arc = subprocess.run(["git", "archive", rev], cwd=ROOT, capture_output=True, check=True).stdout
        subprocess.run(["tar", "-x", "-C", str(tmp)], input=arc, check=True)
        (tmp / ".venv").symlink_to(ROOT / ".venv")
    return tmp


def dag_time(rev=None, keep=False):
    """Wall time [s] of the clean single-link DAG on a copy (working tree or ``rev``), 2
    cores; with ``keep`` also ``{result: compute_seconds}``, the copy's path (caller removes)
    and the CPU time [s] of every process of the run (robust to other load on the machine)."""
    import json

    from replicate.registry import entries

    single = [e.result for e in entries(("forbes2011",)) if e.module.startswith("replicate.forbes2011.twolink")]
    exclude = "[" + ",".join(f'"forbes2011/{r}"' for r in single) + "]"
    tmp = _copy_tree(rev)
    try:
        cmd = [sys.executable, "-m", "snakemake", "--cores", "2", "-q", "--config", 'papers=["forbes2011"]',
               f"exclude={exclude}"]
        import resource

        c0 = resource.getrusage(resource.RUSAGE_CHILDREN)
        t = time.perf_counter()
        p = subprocess.run(cmd, cwd=tmp, capture_output=True, text=True)
        if p.returncode != 0:
            sys.exit(f"benchmark: snakemake failed:\n{p.stderr[-2000:]}")
        dt = time.perf_counter() - t
        c1 = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu = (c1.ru_utime - c0.ru_utime) + (c1.ru_stime - c0.ru_stime)
        if not keep:
            return dt
        secs = {}
        for f in sorted((tmp / "results" / "forbes2011").glob("*/summary.json")):
            secs[f.parent.name] = json.loads(f.read_text())["provenance"].get("compute_seconds")
        return dt, secs, tmp, cpu
    finally:
        if not keep:
            shutil.rmtree(tmp.parent, ignore_errors=True)


def dag_compare(old, repeat=1):
    """Old (git revision) and new (working tree) DAG alternated in one run; prints each round,
    the compute_seconds per result of the last round and the results diff (0 fields expected)."""
    rows = []
    for k in range(repeat):
        to, so, po, co = dag_time(old, keep=True)
        tn, sn, pn, cn = dag_time(None, keep=True)
        print(f"  round {k + 1}: DAG old ({old}) {to:.1f} s wall / {co:.1f} s CPU, new (working tree) {tn:.1f} s "
              f"wall / {cn:.1f} s CPU; load average {__import__('os').getloadavg()[0]:.1f}")
        rows.append((to, tn))
        if k < repeat - 1:
            shutil.rmtree(po.parent, ignore_errors=True)
            shutil.rmtree(pn.parent, ignore_errors=True)
    print(f"  {'result':<22} {'old [s]':>8} {'new [s]':>8}")
    for r in sorted(set(so) | set(sn)):
        print(f"  {r:<22} {so.get(r) or float('nan'):8.2f} {sn.get(r) or float('nan'):8.2f}")
    d = subprocess.run([sys.executable, "-m", "replicate", "diff", str(po / "results"), str(pn / "results")],
                       cwd=ROOT, capture_output=True, text=True, env={**__import__("os").environ, "PYTHONPATH": str(ROOT / "src")})
    print("  diff old vs new results: " + (d.stdout.strip().splitlines() or ["(no output)"])[-1])
    shutil.rmtree(po.parent, ignore_errors=True)
    shutil.rmtree(pn.parent, ignore_errors=True)
    print(f"  mean: old {np.mean([r[0] for r in rows]):.1f} s, new {np.mean([r[1] for r in rows]):.1f} s "
          f"(target <= 20 s)")


def main():
    from replicate.forbes2011.model import Model
    from replicate.forbes2011.params import load

    if "--dag-only" in sys.argv:
        print("Forbes 2011 single-link DAG, 2 cores")
        if "--old" in sys.argv:
            k = int(sys.argv[sys.argv.index("--repeat") + 1]) if "--repeat" in sys.argv else 1
            dag_compare(sys.argv[sys.argv.index("--old") + 1], k)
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
        from replicate.forbes2011 import full_order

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
