"""Benchmark of the counterfactual engine (issue 31; a script, not a test).

Prints, per paper with a ``counterfactual`` result, from the summaries already built under
``results/`` (run ``snakemake --cores 2`` first): the engine's wall time (median of ``--runs``),
the number of evaluations it made, the rows it searched, and the same with the option
``expensive: true`` when ``--expensive`` is given (Forbes 2012's hybrid crossover: a design per
evaluation). The DAG's own time is measured by timing ``snakemake --cores 2`` on a clean tree
against the previous commit's (the issue note gives the ratio).

Usage: python benchmarks/bench_counterfactual.py [--runs N] [--expensive]
"""
from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))


def main() -> int:
    from replicate import registry
    from replicate.runtime.counterfactual import compute_paper

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--expensive", action="store_true")
    args = ap.parse_args()
    for paper in registry.papers():
        entry = next((e for e in registry.paper(paper).results if e.result == "counterfactual"), None)
        if entry is None:
            continue
        needs = {r: json.loads((ROOT / "results" / paper / r / "summary.json").read_text())["values"]
                 for r in entry.needs}
        for options in ([{}, {"expensive": True}] if args.expensive else [{}]):
            times = []
            for _ in range(args.runs if not options else 1):
                t0 = time.perf_counter()
                res = compute_paper(paper, options, ROOT / "data" / paper, needs)
                times.append(time.perf_counter() - t0)
            v = res.values
            print(f"{paper:12s} options={json.dumps(options):22s} median {statistics.median(times):6.2f} s "
                  f"(min {min(times):.2f}, max {max(times):.2f}; {len(times)} runs), {v['evaluations']} evaluations, "
                  f"{len(v['searched_rows'])} rows searched")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
