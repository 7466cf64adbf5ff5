"""Result ``full_order``: the full-order SPR controller of Sec. 5.3 of Forbes & Damaren
2011 (eq. (7): LQR gain Kc, Bc from the KYP equations (1a)-(1b); Figs. 7-8; printed
J2 = 2.8049). Design variables diag(Q), r, diag(Qc), Kp (log map keeps them positive).
Start: Q = e^-2 I, r = e^-2, Qc = e^2 I, Kp of the printed Table 2 row n = 5. In a
36-start study (log Q in {-2, 0, 2, 4}, log r in {-6, -4, -2}, log Qc in {-2, 0, 2}) 19
starts reach J2 = 2.8074 and the others stop at local minima 2.81-2.92 (or fail); this
start reaches the common best value in 0.7 s (benchmarks/bench_forbes2011.py reruns it)."""
from __future__ import annotations

import numpy as np

from replicate.forbes2011 import design
from replicate.forbes2011._design_result import design_result
from replicate.forbes2011.model import Model
from replicate.forbes2011.params import load

__all__ = ["compute", "start"]


def start(P, M) -> np.ndarray:
    N = M.n_states
    return np.concatenate([np.full(N, -2.0), [-2.0], np.full(N, 2.0), [np.log(P.table2[-1].Kp)]])


def compute(options, data_dir):
    P = load(data_dir)
    M = Model(P.link, P.disc, P.mu, P.weights)
    N = M.n_states
    d = design.optimize_full(M, start(P, M), ftol=P.optimizer.ftol, maxiter=P.optimizer.maxiter)
    Kp, c = design.full_controller(M, d.x)
    v = np.exp(d.x)
    extra = {"diag_Q": v[:N].tolist(), "r": float(v[N]), "diag_Qc": v[N + 1:2 * N + 1].tolist(),
             "converged": d.success, "optimizer_message": d.message}
    return design_result(P, M, Kp, c.Ac, c.Bc, c.Cc, extra, status="ok" if d.success else "failed",
                         message="" if d.success else f"L-BFGS-B did not converge: {d.message}",
                         provenance={"optimizer": "scipy L-BFGS-B with adjoint J2 gradient", "iterations": d.nit})
