"""Benchmark of the sequential-LMI SPR-constrained H2 synthesis (issue 15, item 3 and
"Measure").

1. Solver survey (:func:`replicate.synthesis.survey.solver_survey`, the function the
   option ``solver_survey: true`` of ``synthesis/forbes2011_spr_h2`` calls): per cvxpy
   solver installed from the lock (default: all; OSQP, HiGHS and SCIPY take no
   semidefinite cone and fail at the first SDP), the cold-start run (2 MM steps + up to
   250 quasi-Newton LMI steps, as the default result): status, final J2, certified, gap to
   the best NLP design and to the H2 bound, iterations, SDP statuses, the largest relative
   LMI residual of the SDPs used, whether rescaling was needed (the first SDP posed at
   each rung, none to modal coordinates + congruence + equilibration) and the time.
   ``--write`` writes the table to ``data/synthesis/solver_survey.json`` (committed, with
   the commit, date, machine and the cvxpy/solver versions), which the report's synthesis
   section renders as a benchmark table.
2. The NLP route from the same cold start in the same run: forbes2011's L-BFGS-B search
   over all full-order SPR controllers (embedding.optimize), time and J2, against the time
   the LMI route needs to reach equal or better J2.
3. The gap between the H2 bound and the certified J2.

    .venv/bin/python benchmarks/bench_synthesis.py [--solvers CLARABEL SCS] [--write] [--twolink]

Timings are printed (and written to the benchmark table), never to a summary's values."""
from __future__ import annotations

import argparse
import datetime as _dt
import os
import platform
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def survey_document(sv, Jb, J_nlp) -> dict:
    """The committed table: the survey rows with their times, and where they were measured."""
    from importlib import metadata

    from replicate.io.provenance import provenance

    prov = provenance(str(ROOT))
    versions = {}
    for name in ("cvxpy", "clarabel", "scs", "osqp", "highspy", "scipy", "numpy"):
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = "not installed"
    rows = [dict(r, seconds=sv["seconds"][r["solver"]]) for r in sv["rows"]]
    return {"what": "benchmark table (benchmarks/bench_synthesis.py --write), not a DAG result: the cold-start "
                    "run of synthesis/forbes2011_spr_h2 with each cvxpy solver",
            "git_commit": prov["git_commit"], "git_dirty": prov["git_dirty"],
            "date": _dt.datetime.now(_dt.timezone.utc).replace(microsecond=0).isoformat(),
            "machine": {"cpus": os.cpu_count(), "platform": platform.platform(), "machine": platform.machine(),
                        "python": platform.python_version()},
            "versions": versions, "options": sv["options"], "verifier": sv["verifier"], "scalings": sv["scalings"],
            "J2_cold_start": sv["J2_cold_start"], "J2_lower_bound": Jb, "J2_best_nlp": J_nlp, "rows": rows}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--solvers", nargs="+", default=None, help="default: every installed cvxpy solver")
    ap.add_argument("--qn-iterations", type=int, default=250)
    ap.add_argument("--write", action="store_true", help="write the survey to data/synthesis/solver_survey.json")
    ap.add_argument("--twolink", action="store_true", help="also the two-link MIMO case (minutes)")
    args = ap.parse_args()
    import cvxpy as cp

    from replicate.forbes2011 import embedding
    from replicate.io.tables import write_json
    from replicate.synthesis import design
    from replicate.synthesis.lmi import synthesize, synthesize_qn
    from replicate.synthesis.survey import SURVEY_FILE, load_survey, solver_survey

    P, M = design.load_model(ROOT / "data" / "forbes2011")
    Jb, Kp, K = design.lower_bound(M)
    loop, _ = design.make_loop(M, Kp)
    v0 = design.cold_start(loop, M, Kp, K)
    ext = design.nlp_designs(ROOT / "results" / "forbes2011")
    J_nlp = min(ext["nlp"].values())
    print(f"installed cvxpy solvers: {cp.installed_solvers()}")
    print(f"H2 bound {Jb:.6f}; best NLP design (forbes2011 results) {J_nlp:.6f}; cold start {loop.J2(v0):.6f}\n")

    fast_cert = design.builtin_certificate(loop)

    sv = solver_survey(M, Kp, K, solvers=args.solvers, qn_iter=args.qn_iterations)
    print("| solver | status | final J2 | certified | gap to best NLP | gap to H2 bound | iterations | SDP statuses | "
          "max LMI residual | rescaling needed | seconds |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for r in sv["rows"]:
        dt = sv["seconds"][r["solver"]]
        resc = "?" if r["rescaling_needed"] is None else f"{'yes' if r['rescaling_needed'] else 'no'} ({r['scaling_needed']})"
        if r["status"] == "failed" and r["J2"] is None:
            print(f"| {r['solver']} | failed: {r['message'][:90]} | | | | | | | | {resc} | {dt:.2f} |")
            continue
        J = r["J2"]
        res = "—" if r["max_lmi_residual"] is None else f"{r['max_lmi_residual']:.1e}"
        print(f"| {r['solver']} | {r['status']} | {J:.6f} | {r['certified']} | {(J - J_nlp) / J_nlp:+.3%} | "
              f"{(J - Jb) / Jb:+.3%} | {r['iterations']} | {r['sdp_status_counts']} | {res} | {resc} | {dt:.2f} |")
    if args.write:
        out = ROOT / SURVEY_FILE
        write_json(out, survey_document(sv, Jb, J_nlp))
        load_survey(out)
        print(f"\nwrote {out}")
    runs = {s: (sv["histories"][s], sv["seconds"][s]) for s in sv["seconds"] if sv["histories"][s] is not None}

    print("\nNLP route from the same cold start (forbes2011 embedding.optimize, L-BFGS-B, adjoint gradient):")
    Ac, b, _, Kp0 = loop.unpack(v0)
    x0 = embedding.pack(Ac, b, Kp0)
    t0 = time.perf_counter()
    x, J_bfgs, r = embedding.optimize(M, x0, M.n_states)
    t_nlp = time.perf_counter() - t0
    print(f"  J2 = {J_bfgs:.6f} in {t_nlp:.2f} s ({r.nit} iterations, {r.message})")
    if "CLARABEL" in runs:
        hist, dt = runs["CLARABEL"]
        reach = next((i for i, J in enumerate(hist) if J <= J_bfgs), None)
        if reach is None:
            print(f"  the LMI route (CLARABEL) does not reach the NLP route's J2 ({hist[-1]:.6f} > {J_bfgs:.6f})")
        else:
            frac = reach / max(len(hist) - 1, 1)
            print(f"  the LMI route (CLARABEL) reaches it at iteration {reach} of {len(hist) - 1} "
                  f"(~{frac * dt:.2f} s of {dt:.2f} s, pro rata)")
    t0 = time.perf_counter()
    vw = design.warm_start(loop, ext["full_order_controller"], ext["full_order_Kp"])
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
