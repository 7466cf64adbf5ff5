"""Result ``full_order``: the full-order SPR controller of Sec. 5.3 of Forbes & Damaren
2011 (eq. (7): LQR gain Kc, Bc from the KYP equations (1a)-(1b); Figs. 7-8; printed
J2 = 2.8049). Design variables diag(Q), r, diag(Qc), Kp (log map keeps them positive).
The landscape has many local minima (2.80-2.93 from different starts): the start is the
best of a 40-start seeded multistart study (log q, log qc uniform in [-6, 6] and [-4, 6],
log r in [-8, 0], Kp = 2.8; seed 1; 3 of 40 reach J2 = 2.8043-2.8049), written in
parameters.yaml ('full_order_start') and re-run by ``benchmarks/bench_forbes2011.py
--multistart``."""
from __future__ import annotations

import numpy as np

from replicate.core.result import ComputeError
from replicate.forbes2011 import design
from replicate.forbes2011._design_result import design_result
from replicate.forbes2011.model import Model
from replicate.forbes2011.params import load

__all__ = ["compute", "start"]


def start(P, M) -> np.ndarray:
    """Start ``[log q (N), log r, log qc (N), log Kp]`` from parameters.yaml."""
    x0 = np.asarray(P.full_order_start, dtype=float)
    if x0.size != 2 * M.n_states + 2:
        raise ComputeError(f"full_order_start has {x0.size} entries, the plant needs {2 * M.n_states + 2}")
    return x0


def multistart(P, M, n=40, seed=1):
    """The seeded multistart study behind the stored start: (J2, start) sorted by J2."""
    N = M.n_states
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        x0 = np.concatenate([rng.uniform(-6, 6, N), [rng.uniform(-8, 0)], rng.uniform(-4, 6, N), [np.log(2.8)]])
        out.append((design.optimize_full(M, x0).J2, x0))
    return sorted(out, key=lambda t: t[0])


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
