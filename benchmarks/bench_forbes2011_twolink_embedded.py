"""Two-link full-order search from the embedded lower-order designs (issue 12, item 2; a
script, not a test). The result ``twolink_full_order`` runs three of these starts (eq. 7, the
decoupled design, the best embeddable Table 4 order); this script runs every one.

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
    from replicate.forbes2011.results import twolink_full_order as full_order

    v = res["twolink_full_order"]
    x7 = full_order.optimize(S).x  # the eq. (7) optimum (stage 1 of the result)
    out = {"eq7": (v["J2_eq7"],) + full_order.eq7_start(S, x7)}
    out.update(full_order.lower_order_starts(res["twolink_decoupled"], res["table4"]))
    return out


def main():
    from replicate.forbes2011.twolink import evaluation
    from replicate.forbes2011.results import twolink_full_order as full_order

    maxiter = int(sys.argv[sys.argv.index("--maxiter") + 1]) if "--maxiter" in sys.argv else 1500
    S = evaluation.setup(ROOT / "data" / "forbes2011")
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
        t = time.perf_counter()
        J0, Js, _, nit = full_order.search(S, Ac, Bc, Cc, Pc, Kp, dict(full_order.SEARCH, maxiter=maxiter))
        print(f"  {label:<12} {J:11.4f} {J0:11.4f} {Js:11.4f} {nit:5d} {time.perf_counter() - t:8.1f}")
        if best is None or Js < best[1]:
            best = (label, Js)
    print(f"  winning start: {best[0]} (J2 {best[1]:.4f})")


if __name__ == "__main__":
    main()
