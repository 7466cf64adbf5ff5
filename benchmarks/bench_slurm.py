"""Benchmark of the robustness Monte Carlo over a grid of N and K, locally and through
Slurm (a script, not a test; per-sample costs and the N = 20000 / 100000 runs are
benchmarks/bench_montecarlo.py).

Prints, each measured on a fresh copy of the tree that sweeps this checkout's designs
(``bench_montecarlo.Tree``: ``papers: [robustness]``, results/robustness removed before
every run):
  - the default sweep's share of the DAG (shards, aggregate, check and figure; N = 100, K = 2)
  - local sweep wall time (snakemake --profile workflow/profiles/default) over a grid of N and K
  - the same sweep through the local one-node Slurm (--profile workflow/profiles/slurm),
    and from the two the scheduler's overhead per wave (the shards; the aggregate is local)
  - the raw Slurm latency of an empty job (sbatch -> COMPLETED, polled every 0.05 s)

Usage: python benchmarks/bench_slurm.py [--quick] [--no-slurm] [--json FILE]
Starts workflow/scripts/local-slurm.sh when it is not running and stops it again after.
"""
from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "workflow" / "scripts" / "local-slurm.sh"
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")
sys.path.insert(0, str(ROOT / "src"))


sys.path.insert(0, str(ROOT / "benchmarks"))
from bench_montecarlo import Tree, start_slurm  # noqa: E402

SUMMARY = ["results/robustness/montecarlo/summary.json"]
FULL = SUMMARY + ["results/robustness/montecarlo/check.json", "figures/robustness/montecarlo.png",
                  "figures/robustness/montecarlo.pdf"]


def shard_seconds(tree) -> list[float]:
    return tree.log_seconds()["shards_s"]


def empty_job_latency(n: int = 5) -> float:
    times = []
    for _ in range(n):
        t = time.perf_counter()
        job = subprocess.run(["sbatch", "--parsable", "-A", "replicate", "-o", "/dev/null", "--wrap", "true"],
                             capture_output=True, text=True, check=True).stdout.strip().split(";")[0]
        while True:
            state = subprocess.run(["squeue", "-h", "-j", job, "-o", "%T"], capture_output=True, text=True).stdout
            if state.strip() in ("", "COMPLETED", "COMPLETING"):
                break
            time.sleep(0.05)
        times.append(time.perf_counter() - t)
    return sorted(times)[len(times) // 2]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="smaller grid")
    ap.add_argument("--no-slurm", action="store_true", help="local runs only")
    ap.add_argument("--json", help="write the measurements to this file")
    args = ap.parse_args(argv)
    res: dict = {"cpus": os.cpu_count(), "load_before": os.getloadavg()[0]}

    base = Path(tempfile.mkdtemp(prefix="bench-slurm-"))
    started = False
    try:
        tree = Tree(base)
        tree.configure(100, 2)
        wall, _ = tree.run("default", FULL)
        res["default_sweep_dag_s"] = wall
        print(f"default sweep (N=100, K=2: shards, aggregate, check, figure), local: {wall:.2f} s")

        grid_n = (100, 2000) if args.quick else (100, 2000, 20000)
        grid_k = (1, 2) if args.quick else (1, 2, 4)
        res["local"] = []
        for n in grid_n:
            for k in grid_k:
                tree.configure(n, k)
                wall, _ = tree.run("default", SUMMARY)
                sh = shard_seconds(tree)
                res["local"].append({"N": n, "K": k, "wall_s": wall, "shard_compute_s": sh})
                print(f"local  N={n:5d} K={k}: {wall:6.2f} s  (shard compute {sum(sh):.2f} s total, "
                      f"max {max(sh):.2f} s)")

        if not args.no_slurm:
            started = start_slurm()
            res["empty_job_latency_s"] = empty_job_latency()
            print(f"empty Slurm job, sbatch -> done: {res['empty_job_latency_s']:.2f} s (median of 5)")
            res["slurm"] = []
            cases = [(100, 2), (2000, 1), (2000, 2)] if args.quick else [(100, 2), (20000, 1), (20000, 2), (20000, 4)]
            local = {(r["N"], r["K"]): r["wall_s"] for r in res["local"]}
            for n, k in cases:
                tree.configure(n, k)
                wall, out = tree.run("slurm", SUMMARY)
                jobs = len(set(re.findall(r"submitted with SLURM jobid (\d+)", out)))
                loc = local.get((n, k))
                # the K shards run side by side (one wave), then the aggregate on this host
                per_wave = (wall - loc) if loc else None
                res["slurm"].append({"N": n, "K": k, "wall_s": wall, "jobs": jobs, "local_wall_s": loc,
                                     "overhead_per_wave_s": per_wave, "shard_compute_s": shard_seconds(tree)})
                print(f"slurm  N={n:5d} K={k}: {wall:6.2f} s  ({jobs} jobs in 1 wave"
                      + (f"; local {loc:.2f} s, overhead {per_wave:.1f} s per wave)" if loc else ")"))
    finally:
        if started:
            subprocess.run(["bash", str(SCRIPT), "stop"], capture_output=True, text=True)
        shutil.rmtree(base, ignore_errors=True)
    res["load_after"] = os.getloadavg()[0]
    if args.json:
        Path(args.json).write_text(json.dumps(res, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
