"""Two-link full-order search from the embedded lower-order designs (issue 12, item 2; a
script, not a test, and not yet a registered result).

Reads the two-link results of the DAG (results/forbes2011/{table4, twolink_decoupled,
twolink_full_order}/summary.json: run the DAG or `python -m replicate compute` first), embeds
each design into the full-order SPR set in KYP coordinates (twolink/kyp.py: Table 4 g(s) Z
with the spectral-factor certificate, the decoupled design with one per channel, the eq. (7)
optimum with its exact Lyapunov Pc; stalled Table 4 orders are rejected) and runs L-BFGS-B
with the analytic gradient from each. Prints per start: J2 of the design as its result
reports it, J2 of the embedded start (same transfer function; round-off of the realization),
the search's J2, iterations and time; then the winning start. The search never ends above
its start, so its best is <= every embedded design by construction.

Usage: python benchmarks/bench_forbes2011_twolink_embedded.py [--maxiter N]
"""
from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))


def starts(S, res):
    from scipy.linalg import block_diag, solve_continuous_lyapunov

    from replicate.forbes2011.twolink import designs as dz
    from replicate.forbes2011.twolink import kyp

    out = {}
    v = res["twolink_full_order"]
    Kp = np.array(v["Kp"])
    Pg = S.plant(Kp)
    Ac, Bc, Cc = dz.full_order_ss(Pg.A, Pg.B2, np.array(v["diag_Q"]), np.array(v["diag_R"]), np.array(v["diag_Qc"]))
    Pc = solve_continuous_lyapunov(Ac.T, -np.diag(v["diag_Qc"]))
    out["eq7"] = (v["J2"], Ac, Bc, Cc, 0.5 * (Pc + Pc.T), Kp)
    v = res["twolink_decoupled"]
    p1, p2 = ([c[k] for k in ("a", "b", "c", "k1", "k2", "k3")] for c in v["channel_parameters"])
    Ac, Bc, Cc = dz.decoupled_ss(p1, p2)
    Ps = []
    for p in (p1, p2):
        A, B, C = dz.third_order_ss(*p)
        Ps.append(kyp.spectral_kyp(A, B, C, 1e-6 * np.min(np.abs(np.linalg.eigvals(A).real))))
    out["decoupled"] = (v["J2"], Ac, Bc, Cc, block_diag(*Ps), np.array(v["Kp"]))
    v = res["table4"]
    for n, (a, h, Z, Kp, J) in enumerate(zip(v["a_optimized"], v["h_optimized"], v["Z_optimized"], v["Kp_optimized"],
                                             v["J2_optimized"]), start=1):
        try:
            Ac, Bc, Cc, Pc = kyp.ritz_mimo_kyp(a, h, np.array(Z))
        except dz.DesignError as exc:
            out[f"table4_n{n}"] = (J, None, str(exc))
            continue
        out[f"table4_n{n}"] = (J, Ac, Bc, Cc, Pc, np.array(Kp))
    return out


def main():
    from scipy.optimize import minimize

    from replicate.forbes2011.twolink import common, kyp
    from replicate.forbes2011.twolink.optimize import Objective

    maxiter = int(sys.argv[sys.argv.index("--maxiter") + 1]) if "--maxiter" in sys.argv else 1500
    S = common.setup(ROOT / "data" / "forbes2011")
    res = {r: json.loads((ROOT / "results" / "forbes2011" / r / "summary.json").read_text())["values"]
           for r in ("table4", "twolink_decoupled", "twolink_full_order")}
    nx = S.lin["A"].shape[0]
    print(f"Forbes 2011 two-link: full-order search (order {nx}) from the embedded designs, L-BFGS-B, "
          f"maxiter {maxiter}")
    print(f"  {'start':<12} {'J2 design':>11} {'J2 start':>11} {'J2 search':>11} {'it':>5} {'time [s]':>8}")
    best = None
    for label, st in starts(S, res).items():
        if st[1] is None:
            print(f"  {label:<12} {st[0]:11.4f}   not embedded: {st[2]}")
            continue
        J, Ac, Bc, Cc, Pc, Kp = st
        x0 = kyp.embed(Ac, Bc, Cc, Pc, Kp, nx)
        obj = Objective(kyp.build(S.lin, S.W, nx), partial_grad=kyp.partial_grad(S.lin, S.W, nx))
        J0 = obj.value(x0)
        t = time.perf_counter()
        r = minimize(obj.value_and_grad, x0, jac=True, method="L-BFGS-B",
                     options={"ftol": 1e-12, "gtol": 1e-10, "maxiter": maxiter})
        Js = min(float(r.fun), J0)
        print(f"  {label:<12} {J:11.4f} {J0:11.4f} {Js:11.4f} {r.nit:5d} {time.perf_counter() - t:8.1f}")
        if best is None or Js < best[1]:
            best = (label, Js)
    print(f"  winning start: {best[0]} (J2 {best[1]:.4f})")


if __name__ == "__main__":
    main()
