"""Benchmark of the sequential-LMI SPR-constrained H2 synthesis (issue 15, item 3 and
"Measure"): per cvxpy solver, the cold-start run's final J2, iterations, SDP status
counts, the largest LMI residual of the accepted steps and the time; plus the NLP route
(forbes2011 full_order's L-BFGS-B search) J2 for comparison from the stored results.

    .venv/bin/python benchmarks/bench_synthesis.py [--solvers CLARABEL SCS] [--max-iter 40]

Timings are printed (never written to a summary's values)."""
from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--solvers", nargs="+", default=["CLARABEL", "SCS"])
    ap.add_argument("--max-iter", type=int, default=40)
    args = ap.parse_args()
    from replicate.synthesis import forbes2011_spr_h2 as mod
    from replicate.synthesis.lmi import synthesize

    P, M = mod._model(ROOT / "data" / "forbes2011")
    Jb, Kp, K = mod.lower_bound(M)
    loop, _ = mod.make_loop(M, Kp)
    v0 = mod.cold_start(loop, M, Kp, K)
    ext = mod.nlp_designs(ROOT / "results" / "forbes2011")
    J_nlp = min(ext["nlp"].values())
    print(f"H2 bound {Jb:.6f}; best NLP {J_nlp:.6f}; cold start {loop.J2(v0):.6f}")
    print("| solver | final J2 | gap to NLP | iterations | SDP statuses | max residual (accepted) | seconds |")
    print("|---|---|---|---|---|---|---|")
    for solver in args.solvers:
        t0 = time.perf_counter()
        try:
            r = synthesize(loop, v0, max_iter=args.max_iter, solver=solver,
                           certify=lambda v: mod.certify(loop, v)["certified"])
        except Exception as exc:  # noqa: BLE001 - a survey row, not a result
            print(f"| {solver} | failed: {str(exc)[:80]} | | | | | {time.perf_counter() - t0:.2f} |")
            continue
        counts = {}
        for s in r.steps:
            key = s.status.split(":")[0]
            counts[key] = counts.get(key, 0) + 1
        res = max((s.residual for s in r.steps if s.residual is not None and s.status == "optimal"), default=None)
        J = r.J2_history[-1]
        print(f"| {solver} | {J:.6f} | {(J - J_nlp) / J_nlp:+.3%} | {r.iterations} | {json.dumps(counts)} | "
              f"{res if res is None else f'{res:.1e}'} | {time.perf_counter() - t0:.2f} |")


if __name__ == "__main__":
    main()
