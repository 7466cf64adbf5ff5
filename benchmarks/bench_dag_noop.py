"""No-op DAG build (``snakemake -n`` with every output up to date), two revisions side by side.

    .venv/bin/python benchmarks/bench_dag_noop.py [--base REV] [--runs N]

Each revision is exported to a temporary tree (``git archive``; the working copy for HEAD's
side when it is dirty), the current ``results/`` is copied in and it and ``figures/`` are touched so
that every output is newer than every input, and ``snakemake -n`` runs ``N`` times per tree,
alternating between the trees so that load on the machine hits both alike. The first run of
each tree is a warm-up (it fills the DAG-build caches under ``.snakemake/replicate/``) and is
reported on its own. Prints the median and the spread, and the ratio new / base.
"""
from __future__ import annotations

import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def export(rev: str | None, dest: Path) -> None:
    """The tree of ``rev`` (None: the working copy, tracked files) at ``dest``."""
    dest.mkdir(parents=True)
    if rev is None:
        files = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True, check=True).stdout
        for f in files.decode().split("\0"):
            if f and (ROOT / f).is_file():
                (dest / f).parent.mkdir(parents=True, exist_ok=True)
                shutil.copy2(ROOT / f, dest / f)
    else:
        tar = subprocess.run(["git", "archive", rev], cwd=ROOT, capture_output=True, check=True).stdout
        subprocess.run(["tar", "-x", "-C", str(dest)], input=tar, check=True)
    if (ROOT / "results").is_dir():  # the figures are the revision's own (committed)
        shutil.rmtree(dest / "results", ignore_errors=True)
        shutil.copytree(ROOT / "results", dest / "results", symlinks=True)
    (dest / ".venv").symlink_to(ROOT / ".venv")
    later = time.time() + 60
    for d in ("results", "figures"):
        for p in (dest / d).rglob("*"):
            if p.is_file():
                os.utime(p, (later, later))


def noop(tree: Path) -> tuple[float, str]:
    t = time.perf_counter()
    p = subprocess.run([sys.executable, "-m", "snakemake", "--cores", "2", "-n"], cwd=tree,
                       capture_output=True, text=True)
    dt = time.perf_counter() - t
    out = p.stdout + p.stderr
    return dt, ("no-op" if "Nothing to be done" in out else f"NOT a no-op (rc {p.returncode}): "
                + " ".join(out.split()[-12:]))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--base", default="17ffb17", help="the revision to compare with (default: %(default)s)")
    ap.add_argument("--runs", type=int, default=7)
    args = ap.parse_args(argv)
    dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=ROOT,
                           capture_output=True, text=True).stdout.strip()
    with tempfile.TemporaryDirectory() as tmp:
        trees = {"base": Path(tmp) / "base", "new": Path(tmp) / "new"}
        export(args.base, trees["base"])
        export(None if dirty else "HEAD", trees["new"])
        times = {k: [] for k in trees}
        first = {}
        for i in range(args.runs + 1):
            for k, tree in trees.items():
                dt, state = noop(tree)
                if state != "no-op":
                    print(f"{k}: {state}", file=sys.stderr)
                    return 1
                (times[k].append(dt) if i else first.__setitem__(k, dt))
        print(f"no-op snakemake -n, {args.runs} runs each, alternating (first run reported apart)")
        for k in trees:
            ts = times[k]
            print(f"  {k:5s} ({args.base if k == 'base' else 'HEAD' + (' + working copy' if dirty else '')}): "
                  f"median {statistics.median(ts):.2f} s  [{min(ts):.2f} - {max(ts):.2f}]  first {first[k]:.2f} s")
        print(f"  ratio new / base: {statistics.median(times['new']) / statistics.median(times['base']):.2f}"
              f"   (target: new <= 2 s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
