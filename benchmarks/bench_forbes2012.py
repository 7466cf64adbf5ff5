"""Forbes 2012 hybrid design: the paper's route (SLSQP with finite differences on grid
values of delta_2 and gamma_2) against the exact convex SOCP (cvxpy), side by side.

    PYTHONPATH=src .venv/bin/python benchmarks/bench_forbes2012.py [--repeat 3]

Prints, for each solver, the wall time (best of --repeat), the objective J, J relative to
the convex optimum, and whether the result passes the grid-free certificate. The SLSQP
start is C* (the H2 controller, infeasible) and 0.5 C_convex (feasible), as an engineer
might try; both are reported. Times include only the solve (imports excluded, noted).
"""
from __future__ import annotations

import argparse
import time

import numpy as np


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    t0 = time.perf_counter()
    import cvxpy  # noqa: F401

    t_import = time.perf_counter() - t0
    from replicate.core.result import ComputeError
    from replicate.forbes2012 import design as D
    from replicate.forbes2012.hybrid import design_hybrid
    from replicate.forbes2012.params import load
    from replicate.params import DATA_ROOT

    P = load(DATA_ROOT / "forbes2012")
    h = P.hybrid
    pl = D.plants(P)
    g2s, des, L, W = design_hybrid(P, pl)
    kw = dict(delta_min=h.delta_min, gamma_margin=h.gamma_margin, points=h.grid_points, wmax=h.grid_max)
    rows = []

    def run(name, fn):
        best, out, err = np.inf, None, ""
        for _ in range(args.repeat):
            t = time.perf_counter()
            try:
                out = fn()
            except ComputeError as exc:
                err = str(exc)
                out = None
            best = min(best, time.perf_counter() - t)
        if out is None:
            rows.append((name, best, None, None, False, err))
            return
        cert = D.certify(D.controller_ss(g2s, out.C), h.omega_c, h.gamma1)
        ok = cert["delta2_certified"] and cert["gamma_certified"]
        rows.append((name, best, out.J, out.J / des.J, ok, f"iterations {out.iterations}"))

    run("SOCP cvxpy/CLARABEL", lambda: D.hybrid_convex(g2s, L, h.omega_c, h.gamma1, solver="CLARABEL", **kw))
    run("SOCP cvxpy/SCS", lambda: D.hybrid_convex(g2s, L, h.omega_c, h.gamma1, solver="SCS", **kw))
    for wh in (False, True):
        for mode in ("scalar", "vector"):
            tag = f"{mode}{'/white' if wh else ''}"
            run(f"SLSQP-FD {tag} from C*",
                lambda: D.hybrid_slsqp(g2s, L, h.omega_c, h.gamma1, constraints=mode, whiten=wh, **kw))
            run(f"SLSQP-FD {tag} from 0.5 C_socp",
                lambda: D.hybrid_slsqp(g2s, L, h.omega_c, h.gamma1, x0=0.5 * des.C, constraints=mode, whiten=wh,
                                       **kw))
    print(f"cvxpy import: {t_import:.2f} s (paid once per process; not in the times below)")
    print(f"{'solver':36s} {'time [s]':>9s} {'J':>14s} {'J/J_socp':>12s} {'certified':>9s}  note")
    for name, t, J, r, ok, note in rows:
        Js = "-" if J is None else f"{J:.6e}"
        rs = "-" if r is None else f"{r:.9f}"
        print(f"{name:36s} {t:9.4f} {Js:>14s} {rs:>12s} {str(ok):>9s}  {note}")


if __name__ == "__main__":
    main()
