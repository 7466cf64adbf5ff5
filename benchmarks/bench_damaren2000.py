"""Benchmark of the Damaren 2000 part of the pipeline (a script, not a test).

Prints, measured in one run on a copy of the tree:
  - clean DAG wall time for damaren2000 (all its results, checks and figures)
  - no-op `snakemake -n` time
  - rebuild time after a figure-only change (touching one figure module)
  - the Table 2 mu_cr sweep: spectral radius of the sampled loop (grid + bisection, the
    method of replicate.damaren2000.results.table2) against a straightforward alternative
    (bisection on mu with a time simulation of the sampled loop deciding stability),
    side by side, as a ratio.

Usage: python benchmarks/bench_damaren2000.py
"""
from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))



_SKIP = shutil.ignore_patterns(".venv", ".snakemake", "__pycache__")


def _ignore(folder, names):
    """Skip the venv, Snakemake state, caches and the top-level ``results/`` (not the result
    modules in ``src/replicate/<paper>/results/``)."""
    skip = set(_SKIP(folder, names))
    if Path(folder).resolve() == ROOT.resolve():
        skip |= {"results"} & set(names)
    return skip

def run(cmd, cwd):
    t = time.perf_counter()
    p = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"benchmark: {' '.join(cmd)} failed:\n{p.stderr[-2000:]}")
    return time.perf_counter() - t


def dag_times():
    tmp = Path(tempfile.mkdtemp(prefix="bench-damaren-")) / "tree"
    try:
        shutil.copytree(ROOT, tmp, ignore=_ignore)
        sm = [sys.executable, "-m", "snakemake", "--cores", "2", "-q", "--config", 'papers=["damaren2000"]']
        clean = run(sm, tmp)
        noop = run(sm + ["-n"], tmp)
        fig = tmp / "src/replicate/damaren2000/figures/fig4.py"
        os.utime(fig)
        figure_only = run(sm, tmp)
        return clean, noop, figure_only
    finally:
        shutil.rmtree(tmp.parent, ignore_errors=True)


def simulated_mu_cr(a, c, mu_star, steps=4000, lo=0.0, hi=1.0, tol=1e-3):
    """Alternative: bisection on mu where each test simulates the sampled loop from a unit
    rigid offset for `steps` samples and calls it unstable if the state grew."""
    import numpy as np

    from replicate.damaren2000 import model

    Ad, Bd, _ = model.discretize(a, 0.0, c.Ts, damped=True)
    rows = model.output_rows(1.0)

    def unstable(mu):
        r = np.concatenate([mu * rows["rho_nc"] + (1 - mu) * rows["rho_co"], np.zeros(3)])
        Z = model.sampled_loop_matrix(Ad, Bd, r, c.Kd * c.Lambda, c.Kd + a.M_t * c.Lambda, c.Ts)
        z = np.zeros(Z.shape[0])
        z[0] = 1.0
        z[1] = 1e-3
        n0 = np.linalg.norm(z)
        for _ in range(steps):
            z = Z @ z
        return np.linalg.norm(z) > n0

    # the stable interval containing mu* (assumes mu* - 0.05 is stable, as for rows 2-10)
    lo = max(0.0, mu_star - 0.05)
    if unstable(lo):
        return None
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if unstable(mid) else (mid, hi)
    return 0.5 * (lo + hi)


def sweep_times():
    from replicate.damaren2000.results import table2
    from replicate.damaren2000.params import load

    P = load(ROOT / "data" / "damaren2000")
    zeta = 0.0115
    rows = [replace(a, zeta=zeta) for a in P.table2]
    t = time.perf_counter()
    ours = table2.sweep(P.table2, P.controller, zeta)
    t_ours = time.perf_counter() - t
    t = time.perf_counter()
    alt = [simulated_mu_cr(a, P.controller, a.mu_star) for a in rows]
    t_alt = time.perf_counter() - t
    agree = max(abs(m - s) for (_, m), s in zip(ours, alt) if m is not None and s is not None)
    return t_ours, t_alt, agree


def main():
    t_ours, t_alt, agree = sweep_times()
    clean, noop, figure_only = dag_times()
    print("Damaren 2000 benchmark (2 cores)")
    print(f"  clean DAG (damaren2000 only)     {clean:7.2f} s   (target <= 15 s)")
    print(f"  no-op snakemake -n               {noop:7.2f} s   (target <= 2 s)")
    print(f"  figure-only rebuild (fig4)       {figure_only:7.2f} s   (target <= 5 s)")
    print(f"  Table 2 sweep, spectral radius   {t_ours:7.3f} s   (10 rows, full stable intervals, 1e-5)")
    print(f"  Table 2 sweep, time simulation   {t_alt:7.3f} s   (10 rows, mu_cr only, 1e-3)")
    print(f"  ratio simulation / ours          {t_alt / t_ours:7.1f} x   (max |mu_cr difference| {agree:.4f})")


if __name__ == "__main__":
    main()
