"""The two-link MIMO case of the SPR-constrained H2 synthesis (issue 15; Forbes 2011
Sec. 6, the forbes2011 two-link linearized arm under its primary weights): a config
option of ``forbes2011_spr_h2`` (``twolink: true``), null in the default summary, and in
``benchmarks/bench_synthesis.py --twolink``.

Same route as the single link: ``Kp`` is a symmetric positive definite 2 x 2 matrix
(affine entries ``k11, k12, k22``), the controller ``G(s) = Bc^T (sI - Ac)^-1 Bc`` of the
plant's order with ``Ac + Ac^T <= -eps I`` (MIMO KYP with ``Pc = I``). Cold start: ``Kp``
of the unconstrained H2 (LQG) optimum over ``Kp`` (Nelder-Mead on the log-Cholesky
entries from ``Kp = I``), a bank of first-order lags alternating between the two
channels, log-spaced from 1 rad/s to 1.05 x the plant's highest natural frequency,
matched to the diagonal of the LQG controller's DC gain.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from replicate.runtime.result import ComputeError

__all__ = ["run", "lower_bound", "cold_start", "best_nlp"]


def _lqg(S, Kp):
    from replicate.core.h2 import UnstableError, closed_loop, h2_norm, h2_optimal_controller

    G = S.plant(Kp)
    K = h2_optimal_controller(G)
    cl = closed_loop(G, *K)
    try:
        return h2_norm(cl.A, cl.B, cl.C), K
    except UnstableError:
        return float("inf"), K


def lower_bound(S):
    """Unconstrained H2 optimum over symmetric Kp > 0: (J2, Kp, (Ac, Bc, Cc))."""
    from scipy.optimize import minimize

    def kp(x):
        L = np.array([[np.exp(x[0]), 0.0], [x[1], np.exp(x[2])]])
        return L @ L.T

    r = minimize(lambda x: _lqg(S, kp(x))[0], np.zeros(3), method="Nelder-Mead",
                 options={"xatol": 1e-6, "fatol": 1e-9, "maxiter": 2000, "maxfev": 2000})
    Kp = kp(r.x)
    J, K = _lqg(S, Kp)
    return J, Kp, K


def cold_start(loop, S, Kp, K):
    Ah, Bh, Ch = K
    n, m = loop.n, loop.m
    w_max = float(np.abs(np.linalg.eigvals(S.plant(Kp).A)).max())
    om = np.logspace(0.0, np.log10(1.05 * w_max), n)
    dc = np.diag(Ch @ np.linalg.solve(-Ah, Bh))
    dc = np.where(dc > 0, dc, 1.0)
    b = np.zeros((n, m))
    for i in range(n):
        j = i % m
        b[i, j] = np.sqrt(om[i] * dc[j] / (n / m))
    return loop.pack(-np.diag(om), b, Kp)


def best_nlp(results_dir) -> dict:
    r = Path(results_dir)
    out = {}
    from replicate.synthesis.design import read_values

    for name, key in (("twolink_full_order", "J2"), ("twolink_decoupled", "J2"), ("table4", "J2_optimized")):
        J = read_values(r, name)[key]
        out[name] = float(min(J)) if isinstance(J, list) else float(J)
    return out


def run(f2011_data, f2011_results, *, solver="CLARABEL", mm_iter=2, qn_iter=250) -> dict:
    from replicate.forbes2011.twolink import evaluation
    from replicate.synthesis.design import builtin_certificate, certify, modal_transform
    from replicate.synthesis.lmi import AffineLoop, synthesize, synthesize_qn

    S = evaluation.setup(Path(f2011_data))
    nlp = best_nlp(f2011_results)
    Jb, Kp, K = lower_bound(S)

    A_ref = S.plant(Kp).A
    loop = AffineLoop.from_symmetric_kp(S.plant, Kp, A_ref.shape[0], modal_transform(A_ref))
    fast_cert = builtin_certificate(loop)

    v0 = cold_start(loop, S, Kp, K)
    if not np.isfinite(loop.J2(v0)):
        raise ComputeError("two-link cold start does not stabilize the loop")
    mm = synthesize(loop, v0, max_iter=mm_iter, solver=solver, certify=fast_cert)
    qn = synthesize_qn(loop, mm.v, max_iter=qn_iter, solver=solver, certify=fast_cert)
    hist = mm.J2_history + qn.J2_history[1:]
    c = certify(loop, qn.v, solver)
    return {"twolink_J2_certified": hist[-1], "twolink_certified": bool(c["certified"]),
            "twolink_J2_best_nlp": min(nlp.values()), "twolink_J2_nlp_designs": nlp,
            "twolink_J2_lower_bound": Jb, "twolink_J2_history": hist, "twolink_iterations": len(hist) - 1,
            "twolink_J2_cold_start": hist[0]}
