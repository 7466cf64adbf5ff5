"""Benchmark of the Forbes 2011 two-link part (a script, not a test).

Prints, measured in one run:
  1. integrator choice and tolerance vs time for one nonlinear slew (the cost driver of the
     DAG): wall time, RHS calls, and the largest tip-position difference from an
     LSODA rtol = 1e-9 reference;
  2. energy drift of the unforced, undamped nonlinear arm (1 s) per tolerance: is the
     tolerance tight enough;
  3. the full-order optimization with adjoint gradients vs forward differences of the
     closed-loop matrices (same start): time and final J2;
  4. (--dag) the clean DAG of the two-link results on a copy of the tree: wall and CPU time
     and the per-job timeline; with --old REV also a copy of revision REV, alternated, and
     the results diff (--overlay: the new side is REV plus the named working-tree files);
  5. (--calibrate) the 4-parameter Nelder-Mead search of the weight shape (scale,
     sigma_n/sigma_tau, q_v/q_p, r/q_p) against the five Table 4 rows (slow: minutes);
  6. (--weights) the orderings and the monotone decrease under other weight shapes, every
     design re-optimized (slow: ~10 s per shape);
  7. the arm's M and f_non per call: ``fast_dynamics.FastDynamics`` against the reference
     ``model`` functions it reproduces (tests/forbes2011/twolink/test_twolink_fast_dynamics.py),
     median of interleaved rounds, the ratio reference / fast per quantity (also alone:
     ``--only dynamics``).

Usage: python benchmarks/bench_forbes2011_twolink.py [--dag [--old REV [--overlay P1,P2]] [--repeat K]] [--calibrate] [--weights]
       [--only weights|calibrate|dag|dynamics]
       [--json out.json]
"""
from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))
DATA = ROOT / "data" / "forbes2011"


def design(S):
    """A representative controller: the re-optimized g(s) Z of order 1 (cheap to get)."""
    from replicate.forbes2011.twolink import controllers as dz
    from replicate.forbes2011.results import table4
    from replicate.core.j2opt import minimize_j2

    row = S.P.table4[0]
    r, Z, Kp = table4.j2_at_published(S.lin, S.W, row["a"], row["h"])
    x0 = table4._normalized_x(row["a"], row["h"], Z, Kp)
    r = minimize_j2(dz.ritz_build(S.lin, S.W, 1), x0, constraints=[dz.ritz_spr_constraint(1, S.grid)])
    a, h, Z, Kp = dz.ritz_params(r.x, 1)
    return (Kp,) + dz.ritz_mimo(a, h, Z)


def bench_integrators(S):
    from replicate.core.h2 import closed_loop
    from replicate.core.lti import System
    from replicate.forbes2011.twolink.simulate import simulate

    Kp, Ac, Bc, Cc = design(S)
    cl = closed_loop(S.plant(Kp), Ac, Bc, Cc)
    ch, mv = S.P.choices, S.P.manoeuvre
    kw = dict(mu=mv.mu, theta_a=mv.theta_a, theta_b=mv.theta_b, ta=0.0, tb=ch.tb_minus_ta, horizon=ch.horizon,
              n_out=ch.n_out, jac=cl.A)
    G = System(Ac, Bc, Cc)
    ref = simulate(S.arm, Kp, G, method="LSODA", rtol=1e-9, atol=1e-11, **kw)
    rows = []
    for method, rtol in (("LSODA", 1e-3), ("LSODA", 1e-4), ("LSODA", 1e-5), ("LSODA", 1e-6), ("LSODA", 1e-7),
                         ("RK45", 1e-4), ("RK45", 1e-6), ("DOP853", 1e-6), ("BDF", 1e-4), ("Radau", 1e-4)):
        t = time.perf_counter()
        s = simulate(S.arm, Kp, G, method=method, rtol=rtol, atol=rtol * 1e-2, **kw)
        rows.append({"method": method, "rtol": rtol, "seconds": round(time.perf_counter() - t, 3), "nfev": s.nfev,
                     "max_tip_diff_m": float(np.abs(s.rho - ref.rho).max()), "ok": s.success})
        print(f"  {method:7s} rtol={rtol:.0e}: {rows[-1]['seconds']:7.2f} s, {s.nfev:7d} RHS, "
              f"max |rho - rho_ref| = {rows[-1]['max_tip_diff_m']:.2e} m", flush=True)
    return rows


def bench_energy(S):
    from replicate.forbes2011.twolink.simulate import energy_drift

    arm, mv = S.arm, S.P.manoeuvre
    q0 = np.zeros(arm.nq)
    q0[:2] = mv.theta_b
    q0[2:] = 1e-3
    qd0 = np.zeros(arm.nq)
    qd0[:2] = [0.5, -0.5]
    rows = []
    for method, rtol in (("LSODA", 1e-4), ("LSODA", 1e-5), ("LSODA", 1e-6), ("LSODA", 1e-8), ("DOP853", 1e-8)):
        t = time.perf_counter()
        tt, E, nfev, ok = energy_drift(arm, q0, qd0, 1.0, method=method, rtol=rtol, atol=rtol * 1e-2)
        rows.append({"method": method, "rtol": rtol, "seconds": round(time.perf_counter() - t, 3), "nfev": nfev,
                     "relative_drift": float((E.max() - E.min()) / E[0])})
        print(f"  {method:7s} rtol={rtol:.0e}: drift {rows[-1]['relative_drift']:.2e} over 1 s "
              f"({rows[-1]['seconds']:.2f} s, {nfev} RHS)", flush=True)
    return rows


def bench_full_order(S):
    from replicate.forbes2011.twolink import controllers as dz
    from replicate.forbes2011.twolink.gradients import full_order_partial_grad
    from replicate.core.j2opt import minimize_j2

    nx = S.lin["A"].shape[0]
    x0 = np.concatenate([np.zeros(2 * nx + 2), dz.chol2_inverse(np.diag([80.0, 120.0]))])
    bounds = [(-25.0, 25.0)] * (2 * nx + 2) + [(-12.0, 12.0), (-1e3, 1e3), (-12.0, 12.0)]
    out = {}
    for label, pg in (("adjoint", full_order_partial_grad(S.lin, S.W)), ("forward differences", None)):
        t = time.perf_counter()
        r = minimize_j2(dz.full_order_build(S.lin, S.W), x0, bounds=bounds, maxiter=300, partial_grad=pg)
        out[label] = {"seconds": round(time.perf_counter() - t, 3), "J2": r.J2, "nit": r.nit, "success": r.success,
                      "message": r.message}
        print(f"  {label:20s}: {out[label]['seconds']:7.2f} s, J2 = {r.J2:.4f}, {r.nit} iterations, {r.message}",
              flush=True)
    return out


_TARGETS = """
from replicate.forbes2011.twolink import TWOLINK_RESULTS
from replicate.registry import figures
two = {e.result for e in TWOLINK_RESULTS}
print(" ".join([f"results/forbes2011/{r}/check.json" for r in sorted(two)]
               + [f"figures/forbes2011/{f.name}.png" for _, f in figures(("forbes2011",)) if set(f.results) <= two]))
"""


def dag_targets(tree: Path) -> list[str]:
    """The two-link DAG of the copy ``tree``, read from its own registry: every two-link
    result's check and every figure drawn from two-link results only."""
    out = subprocess.run([sys.executable, "-c", _TARGETS], cwd=tree, capture_output=True, text=True, check=True,
                         env={"PYTHONPATH": "src", "PATH": f"{Path(sys.executable).parent}:/usr/bin:/bin"})
    return out.stdout.split()


def bench_dag(rev=None, overlay=(), keep=False):
    """Clean two-link DAG on a copy of the working tree (``rev`` None), of git revision ``rev``,
    or of ``rev`` with the working-tree ``overlay`` files (2 cores): wall and CPU time [s] and
    the per-job timeline (:func:`bench_forbes2011.run_dag`); ``keep``: also the copy (caller
    removes its parent)."""
    from bench_forbes2011 import _copy_tree, run_dag  # one copy of "a clean tree", one DAG timer

    tmp = _copy_tree(rev, overlay)
    try:
        run = run_dag(tmp, dag_targets(tmp))
        label = rev or "working tree"
        if overlay:
            label += f" + {len(overlay)} files"
        print(f"  clean DAG (two-link results, checks, figures; 2 cores; {label}): {run['wall']:.1f} s wall, "
              f"{run['cpu']:.1f} s CPU", flush=True)
        out = {"seconds": round(run["wall"], 2), "cpu_seconds": round(run["cpu"], 2), "rev": rev,
               "overlay": list(overlay), "jobs": run["jobs"]}
        return (out, tmp) if keep else out
    finally:
        if not keep:
            shutil.rmtree(tmp.parent, ignore_errors=True)


def bench_calibrate(S, maxfev=150):
    """Nelder-Mead over (log scale, log sigma_n/sigma_tau, log q_v/q_p, log r/q_p)."""
    from scipy.optimize import minimize

    from replicate.forbes2011.twolink.plant import Weights
    from replicate.forbes2011.results import table4

    pub = np.array([row["J2"] for row in S.P.table4])
    s0 = S.W.sigma_tau

    def rows(W):
        out, prev = [], None
        for row in S.P.table4:
            r, _, _ = table4.j2_at_published(S.lin, W, row["a"], row["h"], extra_starts=[prev] if prev is not None else ())
            out.append(r.J2)
            prev = r.x
        return np.array(out)

    def loss(p):
        s, n, v, r = np.exp(p)
        J = rows(Weights(s, s * n, 1.0, v, r))
        res = np.log(J / pub)
        print("   ", np.round(p, 3).tolist(), np.round(J / pub - 1, 4).tolist(), flush=True)
        return float(res @ res)

    p0 = np.array([np.log(s0), 0.0, 0.0, 0.0])
    r = minimize(loss, p0, method="Nelder-Mead",
                 options={"initial_simplex": np.vstack([p0, p0 + np.diag([0.1, 0.7, 0.7, 0.7])]), "maxfev": maxfev})
    print(f"  best: {np.round(r.x, 4).tolist()} (identity shape = [log {s0}, 0, 0, 0]), loss {r.fun:.4g}")
    return {"x": r.x.tolist(), "loss": float(r.fun), "identity_loss": float(loss(p0))}


def bench_weights(S, shapes=((1.0, 1.0), (0.3, 1.0), (3.0, 1.0), (1.0, 0.3), (1.0, 3.0))):
    """Ordering and monotonicity under other weight shapes (sigma_n/sigma_tau, r/q_p), each
    design re-optimized (decoupled, warm-start Ritz chain n = 1..5, full order). J2 is exactly
    proportional to the common scale, so only the shape can change an ordering."""
    from replicate.forbes2011.results import twolink_decoupled, twolink_full_order, table4
    from replicate.forbes2011.twolink.plant import Weights

    out = []
    for ratio_n, ratio_r in shapes:
        W = Weights(S.W.sigma_tau, S.W.sigma_tau * ratio_n, S.W.q_p, S.W.q_v, S.W.r * ratio_r)
        S2 = replace_setup(S, W)
        t = time.perf_counter()
        pub = [table4.j2_at_published(S2.lin, W, row["a"], row["h"]) for row in S2.P.table4]
        chain, best = table4.reoptimize(S2, pub)
        Jd = twolink_decoupled.optimize(S2).J2
        Jf = twolink_full_order.optimize(S2).J2
        ritz = [d["J2"] for d in chain]
        row = {"sigma_n/sigma_tau": ratio_n, "r/q_p": ratio_r, "J2_at_published": [p[0].J2 for p in pub],
               "ritz_chain": ritz, "ritz_best": [d["J2"] for d in best], "decoupled": Jd, "full_order": Jf,
               "at_published_decreasing": all(b < a for a, b in zip([p[0].J2 for p in pub], [p[0].J2 for p in pub][1:])),
               "chain_nonincreasing": all(b <= a * (1 + 1e-3) for a, b in zip(ritz, ritz[1:])),
               "full_below_chain_n5": Jf < ritz[4], "decoupled_worst": Jd > max(ritz + [Jf]),
               "seconds": round(time.perf_counter() - t, 1)}
        out.append(row)
        print(f"  sigma_n/sigma_tau = {ratio_n:3g}, r = {ratio_r:3g}: at printed {np.round(row['J2_at_published'], 1)}, "
              f"chain {np.round(ritz, 1)}, decoupled {Jd:.1f}, full {Jf:.1f}; printed-row trend decreasing "
              f"{row['at_published_decreasing']}, chain non-increasing {row['chain_nonincreasing']}, full < n5 "
              f"{row['full_below_chain_n5']}, decoupled worst {row['decoupled_worst']} ({row['seconds']} s)", flush=True)
    return out


def bench_dynamics(arm, calls=2000, rounds=7):
    """Per-call time [us] of the reference model functions and of FastDynamics for the same
    quantity, on one random state, interleaved rounds (median), and the ratio reference / fast."""
    import statistics

    from replicate.forbes2011.twolink import model as mdl
    from replicate.forbes2011.twolink.fast_dynamics import FastDynamics

    rng = np.random.default_rng(0)
    q, qd, tau = rng.normal(size=arm.nq) * 0.3, rng.normal(size=arm.nq), rng.normal(size=2)
    x = np.concatenate([q, qd])
    F = FastDynamics(arm)

    def fast_qdd():
        M, f, *_ = F.terms(x, 1.0)
        f[:2] += tau
        return np.linalg.solve(M, f)

    pairs = {  # quantity: (reference, fast)
        "M and f_non": (lambda: (mdl.mass_matrix(arm, q), mdl.f_non(arm, q, qd)), lambda: F.mass_and_fnon(q, qd)),
        "M and f_non (link 2 by points)": (lambda: (mdl.mass_matrix(arm, q), mdl.f_non(arm, q, qd)),
                                           lambda: F.mass_and_fnon_points(q, qd)),
        "q'' (dynamics vs terms + solve)": (lambda: mdl.dynamics(arm, q, qd, tau), fast_qdd),
        "tip and Jacobian": (lambda: (mdl.tip(arm, q), mdl.jacobians(arm, q)), lambda: F.tip_and_jacobian(q)),
    }
    out = {}
    for name, (ref, fast) in pairs.items():
        t_ref, t_fast = [], []
        for _ in range(rounds):
            for f, ts in ((ref, t_ref), (fast, t_fast)):
                t = time.perf_counter()
                for _ in range(calls):
                    f()
                ts.append((time.perf_counter() - t) / calls * 1e6)
        r, f_ = statistics.median(t_ref), statistics.median(t_fast)
        out[name] = {"reference_us": round(r, 2), "fast_us": round(f_, 2), "ratio": round(r / f_, 2)}
        print(f"  {name:34s}: reference {r:7.1f} us, FastDynamics {f_:6.1f} us, ratio {r / f_:5.1f}", flush=True)
    return out


def replace_setup(S, W):
    import copy

    S2 = copy.copy(S)
    S2.W = W
    return S2


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--dag", action="store_true")
    ap.add_argument("--calibrate", action="store_true")
    ap.add_argument("--weights", action="store_true", help="ordering under other weight shapes (minutes)")
    ap.add_argument("--only", choices=("weights", "calibrate", "dag", "dynamics"), help="run only this section")
    ap.add_argument("--old", metavar="REV", help="with --dag: also time git revision REV, alternating, for a ratio")
    ap.add_argument("--overlay", metavar="P1,P2", help="with --dag --old REV: the new side is REV plus these "
                    "working-tree files (a change timed against its base while others edit the tree)")
    ap.add_argument("--repeat", type=int, default=1, help="with --dag: rounds (default 1)")
    ap.add_argument("--json")
    args = ap.parse_args()
    from replicate.forbes2011.twolink.evaluation import setup

    S = setup(DATA) if args.only != "dag" else None  # the DAG section needs no setup here
    out = {}
    if not args.only or args.only == "dynamics":
        print("7. the arm per call: FastDynamics vs the reference model:")
        out["dynamics"] = bench_dynamics(S.arm)
    if not args.only:
        print("1. integrator vs tolerance (one nonlinear slew, default horizon):")
        out["integrators"] = bench_integrators(S)
        print("2. energy drift, unforced undamped arm, 1 s:")
        out["energy"] = bench_energy(S)
        print("3. full-order optimization, adjoint vs forward-difference gradients:")
        out["full_order"] = bench_full_order(S)
    if args.weights or args.only == "weights":
        print("6. ordering under other weight shapes:")
        out["weights"] = bench_weights(S)
    if args.dag or args.only == "dag":
        from bench_forbes2011 import print_jobs, results_diff

        print("4. DAG:")
        overlay = [p for p in (args.overlay or "").split(",") if p]
        if overlay and not args.old:
            ap.error("--overlay needs --old REV (the base the files are laid over)")
        rounds, trees = [], []
        for k in range(args.repeat):  # alternating, so load drifts hit both sides alike
            last = k == args.repeat - 1
            r = {}
            if args.old:
                r["old"], t_old = bench_dag(args.old, keep=True)
                trees.append(t_old)
            r["new"], t_new = bench_dag(args.old if overlay else None, overlay, keep=True)
            trees.append(t_new)
            rounds.append(r)
            if not last:
                for t in trees:
                    shutil.rmtree(t.parent, ignore_errors=True)
                trees = []
        last = rounds[-1]
        print_jobs({k: {"wall": v["seconds"], "cpu": v["cpu_seconds"], "jobs": v["jobs"]} for k, v in last.items()})
        if args.old:
            print("  diff old vs new results: " + results_diff(trees[0] / "results", trees[1] / "results"))
            new, old = (min(r[k]["seconds"] for r in rounds) for k in ("new", "old"))
            print(f"  best of {args.repeat}: new {new:.1f} s, {args.old} {old:.1f} s, ratio {new / old:.2f}")
        for t in trees:
            shutil.rmtree(t.parent, ignore_errors=True)
        out["dag"] = rounds
    if args.calibrate or args.only == "calibrate":
        print("5. weight-shape calibration search:")
        out["calibrate"] = bench_calibrate(S)
    if args.json:
        Path(args.json).write_text(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
