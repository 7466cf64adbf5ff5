"""Benchmark of the sequential-LMI SPR-constrained H2 synthesis (issue 15, item 3 and
"Measure").

1. Solver survey: per cvxpy solver that installs from the lock (CLARABEL, SCS; the lock's
   OSQP, HiGHS and SCIPY take no semidefinite cones and are listed as such), the cold-start
   run (2 MM steps + up to 250 quasi-Newton LMI steps, as the default result): final J2, gap
   to the best NLP design, iterations, SDP statuses, the largest relative LMI residual of
   the SDPs used, the time, and whether the problem needed rescaling (always: the plant in
   real modal coordinates, each MM LMI after the congruence X = T T^T and with equilibrated
   variables; without it Clarabel reports NumericalError / infeasible at the first
   iterates, see the MM docstring).
2. The NLP route from the same cold start in the same run: forbes2011's L-BFGS-B search
   over all full-order SPR controllers (embedding.optimize), time and J2, against the time
   the LMI route needs to reach equal or better J2.
3. The gap between the H2 bound and the certified J2.

    .venv/bin/python benchmarks/bench_synthesis.py [--solvers CLARABEL SCS] [--twolink]

Timings are printed, never written to a summary's values."""
from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--solvers", nargs="+", default=["CLARABEL", "SCS", "OSQP"])
    ap.add_argument("--qn-iterations", type=int, default=250)
    ap.add_argument("--twolink", action="store_true", help="also the two-link MIMO case (minutes)")
    args = ap.parse_args()
    import cvxpy as cp

    from replicate.forbes2011 import embedding
    from replicate.synthesis import forbes2011_spr_h2 as mod
    from replicate.synthesis.lmi import synthesize, synthesize_qn

    P, M = mod._model(ROOT / "data" / "forbes2011")
    Jb, Kp, K = mod.lower_bound(M)
    loop, _ = mod.make_loop(M, Kp)
    v0 = mod.cold_start(loop, M, Kp, K)
    ext = mod.nlp_designs(ROOT / "results" / "forbes2011")
    J_nlp = min(ext["nlp"].values())
    print(f"installed cvxpy solvers: {cp.installed_solvers()}")
    print(f"H2 bound {Jb:.6f}; best NLP design (forbes2011 results) {J_nlp:.6f}; cold start {loop.J2(v0):.6f}\n")

    def fast_cert(v):
        Ac = loop.unpack(v)[0]
        return bool(np.linalg.eigvalsh(Ac + Ac.T).max() < 0)

    print("| solver | status | final J2 | gap to best NLP | gap to H2 bound | iterations | SDP statuses | "
          "max LMI residual | seconds | rescaled |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    runs = {}
    for solver in args.solvers:
        t0 = time.perf_counter()
        try:
            mm = synthesize(loop, v0, max_iter=2, solver=solver, certify=fast_cert)
            t_mm = time.perf_counter()
            qn = synthesize_qn(loop, mm.v, max_iter=args.qn_iterations, solver=solver, certify=fast_cert)
        except Exception as exc:  # noqa: BLE001 - a survey row, not a result
            print(f"| {solver} | failed: {str(exc).splitlines()[0][:90]} | | | | | | | "
                  f"{time.perf_counter() - t0:.2f} | yes |")
            continue
        dt = time.perf_counter() - t0
        counts = {}
        for s in mm.steps + qn.steps:
            key = s.status.split(":")[0]
            counts[key] = counts.get(key, 0) + 1
        res = max((s.residual for s in mm.steps + qn.steps if s.residual is not None and s.status == "optimal"),
                  default=0.0)
        J = qn.J2_history[-1]
        cert = mod.certify(loop, qn.v, solver="CLARABEL")["certified"]
        runs[solver] = (mm, qn, t_mm - t0, dt)
        print(f"| {solver} | ok, certified={cert} | {J:.6f} | {(J - J_nlp) / J_nlp:+.3%} | {(J - Jb) / Jb:+.3%} | "
              f"{mm.iterations}+{qn.iterations} | {counts} | {res:.1e} | {dt:.2f} | yes |")

    print("\nNLP route from the same cold start (forbes2011 embedding.optimize, L-BFGS-B, adjoint gradient):")
    Ac, b, _, Kp0 = loop.unpack(v0)
    x0 = embedding.pack(Ac, b, Kp0)
    t0 = time.perf_counter()
    x, J_bfgs, r = embedding.optimize(M, x0, M.n_states)
    t_nlp = time.perf_counter() - t0
    print(f"  J2 = {J_bfgs:.6f} in {t_nlp:.2f} s ({r.nit} iterations, {r.message})")
    if "CLARABEL" in runs:
        mm, qn, t_mm, dt = runs["CLARABEL"]
        hist = mm.J2_history + qn.J2_history[1:]
        reach = next((i for i, J in enumerate(hist) if J <= J_bfgs), None)
        if reach is None:
            print(f"  the LMI route (CLARABEL) does not reach the NLP route's J2 ({hist[-1]:.6f} > {J_bfgs:.6f})")
        else:
            frac = reach / max(len(hist) - 1, 1)
            print(f"  the LMI route (CLARABEL) reaches it at iteration {reach} of {len(hist) - 1} "
                  f"(~{frac * dt:.2f} s of {dt:.2f} s, pro rata)")
    t0 = time.perf_counter()
    vw = mod.warm_start(loop, ext["full_order_controller"], ext["full_order_Kp"])
    mmw = synthesize(loop, vw, max_iter=2, certify=fast_cert)
    qnw = synthesize_qn(loop, mmw.v, max_iter=args.qn_iterations, certify=fast_cert)
    print(f"\nwarm start from forbes2011 full_order: {qnw.J2_history[0] if mmw.iterations == 0 else mmw.J2_history[0]:.6f}"
          f" -> {qnw.J2_history[-1]:.6f} in {time.perf_counter() - t0:.2f} s")
    if args.twolink:
        from replicate.synthesis import twolink

        t0 = time.perf_counter()
        r = twolink.run(ROOT / "data" / "forbes2011", ROOT / "results" / "forbes2011", qn_iter=args.qn_iterations)
        print(f"\ntwo-link MIMO (CLARABEL): cold {r['twolink_J2_cold_start']:.4f} -> {r['twolink_J2_certified']:.4f} "
              f"(certified={r['twolink_certified']}, {r['twolink_iterations']} iterations) in "
              f"{time.perf_counter() - t0:.1f} s; best NLP {r['twolink_J2_best_nlp']:.4f} "
              f"({r['twolink_J2_nlp_designs']}); H2 bound {r['twolink_J2_lower_bound']:.4f}")


if __name__ == "__main__":
    main()
