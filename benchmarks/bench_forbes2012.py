"""Forbes 2012 hybrid design, every route side by side: the exact SDP of the generalized KYP
lemma (the DAG's design, ``hybrid_design_method: gkyp``), the gridded SOCP with and without
its back-off, and the paper's route (SLSQP with finite differences on grid values of delta_2
and gamma_2).

    PYTHONPATH=src .venv/bin/python benchmarks/bench_forbes2012.py [--repeat 3]

Prints, for each solver, the wall time (best of --repeat), the objective J, J/J(0) (the
key ``hybrid_J_relative`` of the margins result is the GKYP row), J relative to the GKYP
optimum, gamma1 gamma2 and min Re g2 on a dense grid (200001 points per band), and whether
the result passes the grid-free certificate (:func:`replicate.forbes2012.design.certify`).
The demonstration the issue asks for: the SOCP without back-off violates the true constraint
between its grid points (gamma1 gamma2 > 1, certificate False), the GKYP design satisfies it
on the dense check and with the certificate. With the fitted H2 weights (lightly damped
controller poles) the gridded SOCP violates it even with its 2 % back-off. The SLSQP start is C* (the H2 controller,
infeasible) and 0.5 C_gkyp (feasible). Times include only the solve (imports excluded).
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
    from replicate.runtime.result import ComputeError
    from replicate.forbes2012 import design as D
    from replicate.forbes2012.hybrid_design import design_hybrid
    from replicate.forbes2012.params import load
    from replicate.params import DATA_ROOT

    P = load(DATA_ROOT / "forbes2012")
    h = P.hybrid
    pl = D.plants(P)
    syn = design_hybrid(P, pl, method="gkyp")
    g2s, des, L = syn.g2star, syn.design, syn.L
    J0 = D.objective(np.zeros(g2s.n_states), g2s.C, L)
    lo = np.linspace(0.0, h.omega_c, 200001)
    hi = np.logspace(np.log10(h.omega_c), 6, 200001)
    from replicate.forbes2012.model import freqresp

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
            rows.append((name, best, None, None, None, None, None, False, err))
            return
        g2 = D.controller_ss(g2s, out.C)
        cert = D.certify(g2, h.omega_c, h.gamma1)
        ok = cert["delta2_certified"] and cert["gamma_certified"]
        dense_g = h.gamma1 * float(np.abs(freqresp(g2, hi)).max())
        dense_re = float(freqresp(g2, lo).real.min())
        rows.append((name, best, out.J, out.J / J0, out.J / des.J, dense_g, dense_re, ok,
                     f"iterations {out.iterations}"))

    run("GKYP SDP cvxpy/CLARABEL (DAG)", lambda: D.hybrid_gkyp(g2s, L, h.omega_c, h.gamma1, delta_min=h.delta_min,
                                                               solver="CLARABEL", eps=h.lmi_eps))
    run("GKYP SDP cvxpy/SCS", lambda: D.hybrid_gkyp(g2s, L, h.omega_c, h.gamma1, delta_min=h.delta_min, solver="SCS",
                                                    eps=h.lmi_eps))
    run(f"SOCP CLARABEL, back-off {h.gamma_margin:g}", lambda: D.hybrid_convex(g2s, L, h.omega_c, h.gamma1,
                                                                              solver="CLARABEL", **kw))
    run("SOCP CLARABEL, no back-off", lambda: D.hybrid_convex(g2s, L, h.omega_c, h.gamma1, solver="CLARABEL",
                                                              **dict(kw, gamma_margin=0.0)))
    run(f"SOCP SCS, back-off {h.gamma_margin:g}", lambda: D.hybrid_convex(g2s, L, h.omega_c, h.gamma1, solver="SCS",
                                                                         **kw))
    for wh in (False, True):
        for mode in ("scalar", "vector"):
            tag = f"{mode}{'/white' if wh else ''}"
            run(f"SLSQP-FD {tag} from C*",
                lambda: D.hybrid_slsqp(g2s, L, h.omega_c, h.gamma1, constraints=mode, whiten=wh, **kw))
            run(f"SLSQP-FD {tag} from 0.5 C_socp",
                lambda: D.hybrid_slsqp(g2s, L, h.omega_c, h.gamma1, x0=0.5 * des.C, constraints=mode, whiten=wh,
                                       **kw))
    print(f"cvxpy import: {t_import:.2f} s (paid once per process; not in the times below)")
    print(f"{'solver':36s} {'time [s]':>9s} {'J':>14s} {'J/J(0)':>9s} {'J/J_gkyp':>12s} {'g1 g2 dense':>12s} "
          f"{'minRe dense':>11s} {'certified':>9s}  note")

    def f(x, fmt):
        return "-" if x is None else format(x, fmt)

    for name, t, J, r0, r, dg, dre, ok, note in rows:
        print(f"{name:36s} {t:9.4f} {f(J, '.6e'):>14s} {f(r0, '.6f'):>9s} {f(r, '.9f'):>12s} {f(dg, '.6f'):>12s} "
              f"{f(dre, '.4f'):>11s} {str(ok):>9s}  {note}")


if __name__ == "__main__":
    main()
