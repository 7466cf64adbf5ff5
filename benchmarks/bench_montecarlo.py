"""Benchmark of the batched robustness Monte Carlo (issue 16; a script, not a test).

Prints, in one run:
  1. per-sample cost [us] of each controller: the per-sample loop through the papers' models
     (``montecarlo.evaluate_reference``: today's path) and the batched path
     (``montecarlo.evaluate``; for Damaren 2000 the batched model of
     ``adapters/damaren2000_batch.py`` against the adapter's per-sample path), in-process on
     one core, and their ratio (alone: ``--only per-sample``); and the per-sample cost of the
     code at ``--base`` (the sweep before batching, from an exported tree) for the controllers
     it has;
  2. the H2 norm's accuracy on every H2 controller's nominal loop: the modal formula of
     the batched path, core.h2.h2_balanced and the unbalanced core.h2.h2_norm against the
     Gramian refined in extended precision (``batch.h2_refined``);
  3. the sweep through ``snakemake --cores 2`` (default profile), summary only, for each N of
     ``--sizes`` (K = 2, given in an overlay through ``--configfile``), in a copy of the tree
     that sweeps the designs of this checkout's results/ (``papers: [robustness]``: the
     designs are inputs, nothing upstream reruns);
  4. the same at the largest N through the local one-node Slurm (``--profile
     workflow/profiles/slurm``), with each Slurm job's submit, start and end times and
     when Snakemake saw it finish (the status-polling delay), unless ``--no-slurm``.

Usage: python benchmarks/bench_montecarlo.py [--sizes 20000 100000] [--no-slurm] [--base REV]
       [--json FILE] [--only per-sample]
Needs this checkout's results/ to hold every swept controller's systems.json (the full DAG
has run). Starts workflow/scripts/local-slurm.sh when it is not running and stops it after.
Load average before and after is printed: on the shared 2-core machine other work inflates
wall times.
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
from datetime import datetime
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "workflow" / "scripts" / "local-slurm.sh"
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")
sys.path.insert(0, str(ROOT / "src"))
SUMMARY = "results/robustness/montecarlo/summary.json"


def per_sample(n_ref: int, n_batch: int) -> dict:
    """{controller: {"loop_us", "batched_us"}}: one controller at a time, setup excluded."""
    import numpy as np

    from replicate.robustness import params
    from replicate.robustness.results import montecarlo as mc

    base = params.load(ROOT / "data" / "robustness")
    out = {}
    for spec in base.controllers:
        if spec.member_of:  # a near-optimal set's member: with_options selects it with its controller
            continue
        sw = params.with_options(base, {"n_samples": n_batch, "controllers": [spec.name]})
        sp = mc.Sweeper(sw, ROOT / "data", ROOT / "results")
        mc.evaluate(sw, sp, np.arange(-1, 3))  # setup and fits outside the timing
        t = time.perf_counter()
        mc.evaluate_reference(sw, sp, np.arange(n_ref))
        loop = (time.perf_counter() - t) / n_ref
        t = time.perf_counter()
        mc.evaluate(sw, sp, np.arange(n_batch))
        batched = (time.perf_counter() - t) / n_batch
        out[spec.name] = {"loop_us": loop * 1e6, "batched_us": batched * 1e6}
        print(f"  {spec.name:32s} per-sample loop {loop * 1e6:8.1f} us   batched {batched * 1e6:7.1f} us   "
              f"x{loop / batched:5.1f}", flush=True)
    return out


_BASE_SCRIPT = r"""
import json, sys, time
from pathlib import Path
from replicate.robustness import params
from replicate.robustness.results import montecarlo as mc
root, results, n = Path(sys.argv[1]), Path(sys.argv[2]), int(sys.argv[3])
sweep = params.with_options(params.load(root / "data" / "robustness"), {"n_samples": n})
ad = mc._Adapters(sweep, root / "data", results)
out = {}
for c, spec in enumerate(sweep.controllers):
    ad.get(c)
    t = time.perf_counter()
    for i in range(n):
        mc._row(sweep, ad, c, i)
    out[spec.name] = (time.perf_counter() - t) / n * 1e6
print(json.dumps(out))
"""


def base_per_sample(rev: str, n: int, work: Path) -> dict:
    """Per-sample cost [us] of the sweep at revision ``rev`` (its own per-sample loop)."""
    tree = work / "base"
    tree.mkdir()
    archive = subprocess.run(["git", "-C", str(ROOT), "archive", rev], capture_output=True, check=True).stdout
    subprocess.run(["tar", "-x", "-C", str(tree)], input=archive, check=True)
    env = dict(os.environ, PYTHONPATH=str(tree / "src"))
    p = subprocess.run([sys.executable, "-c", _BASE_SCRIPT, str(tree), str(ROOT / "results"), str(n)],
                       capture_output=True, text=True, env=env, timeout=1800)
    if p.returncode != 0:
        print(f"  base {rev}: failed ({p.stderr.strip().splitlines()[-1:]})")
        return {}
    out = json.loads(p.stdout.strip().splitlines()[-1])
    for k, v in out.items():
        print(f"  {k:32s} at {rev}: {v:8.1f} us", flush=True)
    return out


def h2_accuracy() -> dict:
    """Relative error of the three H2 formulas on each H2 controller's nominal loop."""
    from replicate.core.h2 import h2_balanced, h2_norm
    from replicate.robustness import batch, params
    from replicate.robustness.results import montecarlo as mc

    sw = params.load(ROOT / "data" / "robustness")
    sp = mc.Sweeper(sw, ROOT / "data", ROOT / "results")
    out = {}
    for c, spec in enumerate(sw.controllers):
        mod, ctx = sp.get(c)
        if mod.COST != "J2":
            continue
        A, B, C = mod.loop_matrices(ctx, mod.nominal(ctx))
        import numpy as np

        if not np.max(np.linalg.eigvals(A).real) < 0:
            continue
        ref = batch.h2_refined(A, B, C)
        row = {"modal": batch.h2_norm(A[None], B[None], C[None])[1][0] / ref - 1,
               "balanced": h2_balanced(A, B, C) / ref - 1, "unbalanced": h2_norm(A, B, C) / ref - 1}
        out[spec.name] = row
        print(f"  {spec.name:32s} " + "  ".join(f"{k} {v:+.1e}" for k, v in row.items()), flush=True)
    return out


def _ignore(directory, names):
    top = {".venv", "results", ".snakemake", ".git", "figures"} if Path(directory) == ROOT else set()
    return [n for n in names if n in top or n == "__pycache__"]


class Tree:
    """A copy of the repository sweeping this checkout's designs (papers: [robustness])."""

    def __init__(self, base: Path):
        from replicate.robustness import workflow

        self.path = base / "tree"
        shutil.copytree(ROOT, self.path, ignore=_ignore)
        os.chdir(ROOT)
        for f in workflow.result_files({"papers": ["robustness"]}):
            dst = self.path / f
            dst.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / f, dst)

    def configure(self, n: int, k: int):
        """The sweep's size in an overlay passed with --configfile (as the README says to)."""
        import yaml

        p = self.path / "workflow" / "config.yaml"
        cfg = yaml.safe_load(p.read_text())
        cfg["papers"] = ["robustness"]
        p.write_text(yaml.safe_dump(cfg, sort_keys=False))
        (self.path / "sweep.yaml").write_text(yaml.safe_dump(
            {"options": {"robustness/montecarlo": {"n_samples": n, "n_shards": k, "seed": 20001217}}}))

    def run(self, profile: str, targets) -> tuple[float, str]:
        shutil.rmtree(self.path / "results" / "robustness", ignore_errors=True)
        shutil.rmtree(self.path / "results" / "logs", ignore_errors=True)
        shutil.rmtree(self.path / ".snakemake", ignore_errors=True)
        env = dict(os.environ, PYTHONPATH=str(self.path / "src"))
        cmd = [sys.executable, "-m", "snakemake", *targets, "--profile", f"workflow/profiles/{profile}",
               "--configfile", "workflow/config.yaml", "sweep.yaml"]
        t = time.perf_counter()
        p = subprocess.run(cmd, cwd=self.path, env=env, capture_output=True, text=True, timeout=7200)
        wall = time.perf_counter() - t
        if p.returncode != 0:
            sys.exit(f"benchmark: {' '.join(cmd)} failed:\n{p.stderr[-3000:]}")
        return wall, p.stdout + p.stderr

    def summary(self) -> dict:
        return json.loads((self.path / SUMMARY).read_text())

    def log_seconds(self) -> dict:
        """Shard compute seconds (their logs) and the aggregate's evaluate + write time."""
        logs = self.path / "results" / "logs" / "robustness"
        shards = [float(m.group(1)) for f in sorted(logs.glob("montecarlo_shard_*.log"))
                  for m in [re.search(r"controllers \(([\d.]+) s\)", f.read_text())] if m]
        agg = re.search(r"ok \(([\d.]+) s\)", (logs / "montecarlo.log").read_text())
        return {"shards_s": shards, "aggregate_s": float(agg.group(1)) if agg else None}


def slurm_running() -> bool:
    if not shutil.which("sinfo"):
        return False
    return subprocess.run(["bash", str(SCRIPT), "status"], capture_output=True, text=True).stdout.strip() in (
        "idle", "mixed", "allocated")


def start_slurm() -> bool:
    """Start the local one-node Slurm unless it runs; True when this call started it."""
    if slurm_running():
        return False
    p = subprocess.run(["bash", str(SCRIPT), "start"], capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"benchmark: local-slurm.sh start failed:\n{p.stderr[-2000:]}")
    return True


def _stamp(s: str) -> float:
    return datetime.fromisoformat(s).timestamp()


def waves(out: str) -> list[dict]:
    """Per Slurm job: submitted (Snakemake), Slurm submit/start/end, seen finished (Snakemake)."""
    ts = None
    seen, submitted, jobid_of = {}, {}, {}
    for line in out.splitlines():
        m = re.match(r"\[(\w{3} \w{3} +\d+ \d\d:\d\d:\d\d \d{4})\]", line)
        if m:
            ts = datetime.strptime(m.group(1), "%a %b %d %H:%M:%S %Y").timestamp()
        m = re.search(r"Job (\d+) has been submitted with SLURM jobid (\d+)", line)
        if m:
            jobid_of[m.group(1)] = m.group(2)
            submitted[m.group(2)] = ts
        m = re.search(r"Finished jobid: (\d+)", line)
        if m and m.group(1) in jobid_of:
            seen[jobid_of[m.group(1)]] = ts
    rows = []
    for sid in sorted(submitted, key=int):
        show = subprocess.run(["scontrol", "show", "job", sid], capture_output=True, text=True).stdout
        f = dict(re.findall(r"(\w+)=(\S+)", show))
        if not all(k in f for k in ("SubmitTime", "StartTime", "EndTime")):
            continue
        sub, start, end = (_stamp(f[k]) for k in ("SubmitTime", "StartTime", "EndTime"))
        rows.append({"slurm_job": sid, "name": f.get("JobName"), "queued_s": start - sub, "ran_s": end - start,
                     "detected_after_end_s": None if seen.get(sid) is None else seen[sid] - end})
    return rows


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[20000, 100000], help="N of the local sweeps")
    ap.add_argument("--shards", type=int, default=2, help="K of the sweeps")
    ap.add_argument("--no-slurm", action="store_true")
    ap.add_argument("--base", default="6e14d0a~1", help="revision before batching (per-sample cost 'before')")
    ap.add_argument("--json", help="write the measurements here")
    ap.add_argument("--only", choices=("per-sample",), help="run only section 1 (without --base)")
    args = ap.parse_args(argv)
    res = {"cpus": os.cpu_count(), "load_before": os.getloadavg()}
    print(f"load average before: {res['load_before']}")
    work = Path(tempfile.mkdtemp(prefix="bench-mc-"))
    started = False
    try:
        print("1. per-sample cost, one core (loop: per-sample path through the papers' models; batched: stacks)")
        res["per_sample"] = per_sample(200, 4096)
        if args.only != "per-sample":
            if args.base:
                res["per_sample_base"] = base_per_sample(args.base, 200, work)
            print("2. H2 norm on the nominal loops, relative error against the refined Gramian")
            res["h2_accuracy"] = h2_accuracy()
            tree = Tree(work)
            res["local"] = []
            for n in args.sizes:
                tree.configure(n, args.shards)
                wall, _ = tree.run("default", [SUMMARY])
                got = tree.summary()["provenance"]
                assert got["n_samples"] == n and got["shards"] == args.shards, got  # the overlay reached the sweep
                row = dict(N=n, K=args.shards, wall_s=wall, **tree.log_seconds())
                res["local"].append(row)
                print(f"3. local  N={n:6d} K={args.shards}: {wall:7.2f} s wall (shards {row['shards_s']} s, "
                      f"aggregate {row['aggregate_s']} s)", flush=True)
            if not args.no_slurm:
                started = start_slurm()
                n = max(args.sizes)
                tree.configure(n, args.shards)
                wall, out = tree.run("slurm", [SUMMARY])
                w = waves(out)
                res["slurm"] = dict(N=n, K=args.shards, wall_s=wall, jobs=w, **tree.log_seconds())
                print(f"4. slurm  N={n:6d} K={args.shards}: {wall:7.2f} s wall (local {res['local'][-1]['wall_s']:.2f} s)")
                for j in w:
                    print(f"     job {j['slurm_job']} {j['name']}: queued {j['queued_s']:.0f} s, ran {j['ran_s']:.0f} s, "
                          f"seen finished {j['detected_after_end_s']} s after its end")
    finally:
        if started:
            subprocess.run(["bash", str(SCRIPT), "stop"], capture_output=True, text=True)
        shutil.rmtree(work, ignore_errors=True)
    res["load_after"] = os.getloadavg()
    print(f"load average after: {res['load_after']}")
    if args.json:
        Path(args.json).write_text(json.dumps(res, indent=2, default=float) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
