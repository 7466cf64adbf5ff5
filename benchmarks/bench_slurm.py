"""Benchmark of the robustness Monte Carlo, locally and through Slurm (a script, not a test).

Prints, each measured on a fresh copy of the tree (results/ removed before every run):
  - per-sample cost of each controller (in-process: draw + closed loop + eigenvalues + cost)
  - the default sweep's share of the DAG (shards, aggregate, check and figure; N = 100, K = 2)
  - local sweep wall time (snakemake --profile workflow/profiles/default) over a grid of N and K
  - the same sweep through the local one-node Slurm (--profile workflow/profiles/slurm),
    and from the two the scheduler's overhead per job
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


def per_sample_costs(n: int = 200) -> dict:
    from replicate.robustness.results import montecarlo as mc
    from replicate.robustness import params

    sweep = params.with_options(params.load(ROOT / "data" / "robustness"), {"n_samples": n})
    from replicate.core.result import ComputeError

    adapters = mc._Adapters(sweep, ROOT / "data", ROOT / "results")
    out = {}
    for c, spec in enumerate(sweep.controllers):
        try:
            adapters.get(c)  # setup outside the timing
        except ComputeError as exc:  # a forbes2011 design not built in this tree
            print(f"per-sample cost: {spec.name} skipped ({exc})")
            continue
        t = time.perf_counter()
        for i in range(n):
            mc._row(sweep, adapters, c, i)
        out[spec.name] = (time.perf_counter() - t) / n
    return out


def _ignore(directory, names):
    """Generated and heavy top-level folders, and bytecode anywhere."""
    top = {".venv", "results", ".snakemake", ".git", "figures"} if Path(directory) == ROOT else set()
    return [n for n in names if n in top or n == "__pycache__"]


class Tree:
    """A copy of the repository with its own config (papers: [robustness])."""

    def __init__(self, base: Path):
        self.path = base / "tree"
        shutil.copytree(ROOT, self.path, ignore=_ignore)

    def configure(self, n: int, k: int, papers=("robustness",)):
        import yaml

        p = self.path / "workflow" / "config.yaml"
        cfg = yaml.safe_load(p.read_text())
        cfg["papers"] = list(papers)
        cfg["options"] = {"robustness/montecarlo": {"n_samples": n, "n_shards": k, "seed": 20001217,
                                                    "controllers": CONTROLLERS}}
        p.write_text(yaml.safe_dump(cfg, sort_keys=False))

    def run(self, profile: str, targets) -> tuple[float, str]:
        shutil.rmtree(self.path / "results", ignore_errors=True)
        shutil.rmtree(self.path / ".snakemake", ignore_errors=True)
        env = dict(os.environ, PYTHONPATH=str(self.path / "src"))
        cmd = [sys.executable, "-m", "snakemake", *targets, "--profile", f"workflow/profiles/{profile}"]
        t = time.perf_counter()
        p = subprocess.run(cmd, cwd=self.path, env=env, capture_output=True, text=True, timeout=3600)
        wall = time.perf_counter() - t
        if p.returncode != 0:
            sys.exit(f"benchmark: {' '.join(cmd)} failed:\n{p.stderr[-3000:]}")
        return wall, p.stdout + p.stderr

    def shard_seconds(self) -> list[float]:
        logs = sorted((self.path / "results" / "logs" / "robustness").glob("montecarlo_shard_*.log"))
        return [float(m.group(1)) for f in logs for m in [re.search(r"samples \(([\d.]+) s\)", f.read_text())] if m]


# the controllers that need no other paper's results (forbes2011 reads its designs from results/)
CONTROLLERS = ["damaren2000_pd", "damaren2000_pd_sampled", "damaren2000_adaptive", "damaren2000_adaptive_sampled",
               "forbes2012_h2", "forbes2012_hybrid", "forbes2012_h2_ideal", "forbes2012_hybrid_ideal"]
SUMMARY = ["results/robustness/montecarlo/summary.json"]
FULL = SUMMARY + ["results/robustness/montecarlo/check.json", "figures/robustness/montecarlo.png",
                  "figures/robustness/montecarlo.pdf"]


def slurm_running() -> bool:
    if not shutil.which("sinfo"):
        return False
    return subprocess.run(["bash", str(SCRIPT), "status"], capture_output=True, text=True).stdout.strip() in (
        "idle", "mixed", "allocated")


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

    res["per_sample_s"] = per_sample_costs(100 if args.quick else 200)
    print("per-sample cost [ms]: " + ", ".join(f"{k} {v * 1e3:.2f}" for k, v in res["per_sample_s"].items()))

    base = Path(tempfile.mkdtemp(prefix="bench-slurm-"))
    started = False
    try:
        tree = Tree(base)
        tree.configure(100, 2)
        wall, _ = tree.run("default", FULL)
        res["default_sweep_dag_s"] = wall
        print(f"default sweep (N=100, K=2: shards, aggregate, check, figure), local: {wall:.2f} s")

        grid_n = (100, 400) if args.quick else (100, 400, 1600)
        grid_k = (1, 2, 4) if args.quick else (1, 2, 4, 8)
        res["local"] = []
        for n in grid_n:
            for k in grid_k:
                tree.configure(n, k)
                wall, _ = tree.run("default", SUMMARY)
                sh = tree.shard_seconds()
                res["local"].append({"N": n, "K": k, "wall_s": wall, "shard_compute_s": sh})
                print(f"local  N={n:5d} K={k}: {wall:6.2f} s  (shard compute {sum(sh):.2f} s total, "
                      f"max {max(sh):.2f} s)")

        if not args.no_slurm:
            if not slurm_running():
                p = subprocess.run(["bash", str(SCRIPT), "start"], capture_output=True, text=True)
                if p.returncode != 0:
                    sys.exit(f"benchmark: local-slurm.sh start failed:\n{p.stderr[-2000:]}")
                started = True
            res["empty_job_latency_s"] = empty_job_latency()
            print(f"empty Slurm job, sbatch -> done: {res['empty_job_latency_s']:.2f} s (median of 5)")
            res["slurm"] = []
            cases = [(100, 2), (400, 1), (400, 4)] if args.quick else [(100, 2), (1600, 1), (1600, 2), (1600, 4)]
            local = {(r["N"], r["K"]): r["wall_s"] for r in res["local"]}
            for n, k in cases:
                tree.configure(n, k)
                wall, out = tree.run("slurm", SUMMARY)
                jobs = len(set(re.findall(r"submitted with SLURM jobid (\d+)", out)))
                loc = local.get((n, k))
                # the K shards run side by side, then the aggregate: two waves of jobs
                per_wave = (wall - loc) / 2 if loc else None
                res["slurm"].append({"N": n, "K": k, "wall_s": wall, "jobs": jobs, "local_wall_s": loc,
                                     "overhead_per_wave_s": per_wave, "shard_compute_s": tree.shard_seconds()})
                print(f"slurm  N={n:5d} K={k}: {wall:6.2f} s  ({jobs} jobs in 2 waves"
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
