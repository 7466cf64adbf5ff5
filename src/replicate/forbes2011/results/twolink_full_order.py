"""Result ``twolink_full_order``: the full-order MIMO SPR controller of Forbes & Damaren
2011, Sec. 6.3 (eq. 7 with the KYP construction of Sec. 5.3; printed J2 = 80.9141), its SPR
certificates and the nonlinear tracking (Fig. 14).

Two stages (issue 12, item 2: the full order is at least as good as every lower-order design,
by construction):

1. **Eq. (7), as printed** (``J2_eq7``). Design variables diag(Q) (12), diag(R) (2),
   diag(Qc) (12), Kp (3), optimized in log coordinates (all positive) with Kp's log-Cholesky
   factor (Kp = Kp^T > 0). Start: Q = I, R = I, Qc = I and Kp = diag(80, 120) N/m (the same
   Kp start as Sec. 6.1's). ``Kc`` from the LQR Riccati equation of the Kp-wrapped plant,
   ``Ac = A - B2 Kc``, ``Pc Ac + Ac^T Pc = -Qc``, ``Bc = Pc^-1 Kc^T``: SPR by construction
   (eqs. 1a-1b). Eq. (7) does not contain the lower-order designs (its Ac is tied to the
   plant's LQR loop), so its optimum can lie above them.
2. **Every full-order SPR controller** (``J2``, the design this result reports and tracks):
   KYP coordinates with the KYP matrix the identity, ``Ac = U - U^T - L L^T``, ``Bc = b``,
   ``Cc = b^T`` (:mod:`replicate.forbes2011.twolink.kyp`), which contain the eq. (7) optimum
   and, padded with decoupled states, the decoupled design (order 6) and every Table 4
   g(s) Z design (order 2n) with their KYP certificates. L-BFGS-B with the analytic gradient
   from the eq. (7) optimum, the decoupled design and the best embeddable Table 4 order (the
   stalled orders have no definite certificate and the same J2 as order n - 1). The search
   never ends above its start, so ``J2`` <= each start's J2 <= every lower-order J2 (the
   decoupled and each Table 4 order): by construction. ``winning_start`` says which start won;
   the other Table 4 orders as starts: ``benchmarks/bench_forbes2011_twolink_embedded.py``.
"""
from __future__ import annotations

import numpy as np

from replicate.core import j2opt
from replicate.core.j2opt import minimize_j2
from replicate.runtime.parallel import forked_map
from replicate.runtime.result import ComputeError, Result, Values
from replicate.forbes2011.twolink import evaluation
from replicate.forbes2011.twolink import controllers as dz
from replicate.forbes2011.twolink.gradients import full_order_partial_grad

__all__ = ["compute", "optimize", "eq7_start", "lower_order_starts", "search"]

#: L-BFGS-B settings of the stage-2 search
SEARCH = {"ftol": 1e-12, "gtol": 1e-10, "maxiter": 1500}


def optimize(S, maxiter=300):
    nx = S.lin["A"].shape[0]
    Kp0 = dz.chol2_inverse(np.diag([80.0, 120.0]))
    x0 = np.concatenate([np.zeros(nx), np.zeros(2), np.zeros(nx), Kp0])
    bounds = [(-25.0, 25.0)] * (2 * nx + 2) + [(-12.0, 12.0), (-1e3, 1e3), (-12.0, 12.0)]
    r = minimize_j2(dz.full_order_build(S.lin, S.W), x0, bounds=bounds, ftol=1e-10, maxiter=maxiter,
                    partial_grad=full_order_partial_grad(S.lin, S.W))
    if not r.success:
        raise ComputeError(f"full-order SPR optimization did not converge: {r.message}")
    return r


def eq7_start(S, x):
    """``(Ac, Bc, Cc, Pc, Kp)`` of the eq. (7) design ``x`` with its exact KYP matrix
    ``Pc`` (``Pc Ac + Ac^T Pc = -Qc``, ``Pc Bc = Cc^T``)."""
    from replicate.core.lti import lyap

    nx = S.lin["A"].shape[0]
    q, rr, qc, Kp = dz.full_order_params(x, nx)
    Pg = S.plant(Kp)
    Ac, Bc, Cc = dz.full_order_ss(Pg.A, Pg.B2, q, rr, qc)
    Pc = lyap(Ac.T, -np.diag(qc))
    return Ac, Bc, Cc, 0.5 * (Pc + Pc.T), Kp


def lower_order_starts(dec, t4, orders=None) -> dict:
    """``{label: (J2 of the design, Ac, Bc, Cc, Pc, Kp)}`` of the lower-order designs from the
    saved summaries of ``twolink_decoupled`` (``dec``) and ``table4`` (``t4``), each with a
    strict KYP matrix (:mod:`~replicate.forbes2011.twolink.kyp`); ``orders``: the Table 4
    orders to embed (default: all). A stalled order is ``(J2, None, reason)``."""
    from scipy.linalg import block_diag

    from replicate.forbes2011.twolink import kyp

    out = {}
    p1, p2 = ([c[k] for k in ("a", "b", "c", "k1", "k2", "k3")] for c in dec["channel_parameters"])
    Ac, Bc, Cc = dz.decoupled_ss(p1, p2)
    Ps = []
    for p in (p1, p2):
        A, B, C = dz.third_order_ss(*p)
        Ps.append(kyp.spectral_kyp(A, B, C, kyp.DELTA_REL * np.min(np.abs(np.linalg.eigvals(A).real))))
    out["decoupled"] = (dec["J2"], Ac, Bc, Cc, block_diag(*Ps), np.array(dec["Kp"]))
    rows = zip(t4["a_optimized"], t4["h_optimized"], t4["Z_optimized"], t4["Kp_optimized"], t4["J2_optimized"])
    for n, (a, h, Z, Kp, J) in enumerate(rows, start=1):
        if orders is not None and n not in orders:
            continue
        try:
            Ac, Bc, Cc, Pc = kyp.ritz_mimo_kyp(a, h, np.array(Z))
        except dz.DesignError as exc:
            out[f"table4_n{n}"] = (J, None, str(exc))
            continue
        out[f"table4_n{n}"] = (J, Ac, Bc, Cc, Pc, np.array(Kp))
    return out


def search(S, Ac, Bc, Cc, Pc, Kp, options=SEARCH):
    """Stage 2 from one embedded start: ``(J2 of the start, best J2, best x, iterations)``;
    the best of the start and the end point, never above the start
    (:func:`replicate.core.j2opt.minimize`, ``keep_best="start"``)."""
    from replicate.forbes2011.twolink import kyp

    nx = S.lin["A"].shape[0]
    x0 = kyp.embed(Ac, Bc, Cc, Pc, Kp, nx)
    obj = j2opt.closed_loop_objective(kyp.build(S.lin, S.W, nx), partial_grad=kyp.partial_grad(S.lin, S.W, nx))
    J0 = obj.value(x0)
    r = j2opt.minimize(obj, x0, method="L-BFGS-B", keep_best="start", **options)
    return J0, r.J2, r.x, r.n_iter


def _stage_task(ctx, label):
    """One independent piece of :func:`compute` (forked_map): ``"eq7"``, stage 1 and the
    search from its optimum (``(OptResult, search)``); else the search from the lower-order
    design ``label`` of ``cand``."""
    S, cand = ctx
    if label == "eq7":
        r = optimize(S)
        return r, search(S, *eq7_start(S, r.x))
    return search(S, *cand[label][1:])


def _best_table4_order(t4, starts) -> int | None:
    ok = [n for n in range(1, len(t4["J2_optimized"]) + 1) if starts.get(f"table4_n{n}", (0, None))[1] is not None]
    return min(ok, key=lambda n: t4["J2_optimized"][n - 1]) if ok else None


def compute(options, data_dir, needs) -> Result:
    """The full-order SPR design of Sec. 6.3: eq. (7), then the search over full-order
    SPR controllers from it, the decoupled and the best Table 4 design.

    Parameters
    ----------
    options : dict
        Read by :class:`replicate.forbes2011.twolink.evaluation.Setup`: ``horizon`` [s] (the
        simulation horizon, at least the slew), ``weights_family`` (``position_noise``,
        default, or ``torque_noise``), ``weight_scale`` (default 1), ``workers`` (forked
        processes of the independent slews and searches; the numbers do not depend on it).
    data_dir : Path
        ``data/forbes2011/``: ``twolink.yaml`` (Table 3 arm, manoeuvre, weights, choices).
    needs : dict
        ``values`` of ``twolink_decoupled`` and ``table4`` (their designs as search starts,
        their J2 for the comparisons).

    Returns
    -------
    Result
        J2 [-] of the design and of eq. (7), the starts, the comparisons with the lower-order
        designs, the SPR certificate, Kp [N/m], the eq. (7) weights, frequency data and the
        tracking metrics; logs ``tracking``,
        ``tracking_payload150``, ``tracking_payload050`` (nonlinear slews); ``systems.json``.
    """
    from replicate.forbes2011.twolink import kyp

    S = evaluation.setup(data_dir, options)
    dec, t4 = needs["twolink_decoupled"], needs["table4"]
    nx = S.lin["A"].shape[0]
    # stage 2: the eq. (7) optimum, the decoupled design and the best embeddable Table 4 order
    cand = lower_order_starts(dec, t4)
    n_best = _best_table4_order(t4, cand)
    labels = ["eq7", "decoupled"] + ([f"table4_n{n_best}"] if n_best is not None else [])
    # independent tasks in forked workers (option 'workers'; the same numbers for any count):
    # stage 1 and the search from its optimum, and the searches from the lower-order designs
    found = forked_map(_stage_task, labels, S.workers, (S, cand))
    r = found[0][0]
    q, rr, qc, Kp7 = dz.full_order_params(r.x, nx)
    Ac7, Bc7, Cc7 = dz.full_order_ss(S.plant(Kp7).A, S.plant(Kp7).B2, q, rr, qc)
    found[0] = found[0][1]
    runs, best = {}, None
    for label, (J0, Js, xs, nit) in zip(labels, found):
        J_design = r.J2 if label == "eq7" else cand[label][0]
        runs[label] = {"J2_design": float(J_design), "J2_start": float(J0), "J2_search": Js, "iterations": nit}
        if best is None or Js < best[1]:
            best = (label, Js, xs)
    label, J2, xb = best
    Ac, Bc, Cc, Kp = kyp.unpack(xb, nx)
    Pg = S.plant(Kp)
    cert = evaluation.certify(Ac, Bc, Cc, Pg)
    lower = {"decoupled": dec["J2"], **{f"table4_n{n}": J for n, J in enumerate(t4["J2_optimized"], start=1)}}
    series, metrics = evaluation.track_all(S, Kp, Ac, Bc, Cc)
    freq_unit = "omega [rad/s], sigma_max and min Hermitian part of G(j omega) [N s/m]"
    v = Values()
    v.update({"J2": J2, "J2_printed": S.P.printed_J2["full_order"], "J2_eq7": r.J2}, "")
    v.add("winning_start", label, "label of the start whose search won")
    v.add("starts", runs, "J2 of the design, of its embedding (same G(s)) and after the search, L-BFGS-B iterations")
    v.add("J2_lower_order", lower, "{design: J2 [-]} (decoupled, table4_n1..n5 optimized)")
    # 1e-9 relative: the embedded start reproduces the design's J2 up to the realization's round-off
    v.add("J2_le_every_lower_order", bool(all(J2 <= J * (1 + 1e-9) for J in lower.values())),
          "bool (J2 <= every J2_lower_order, within 1e-9 relative)")
    v.add("J2_le_eq7", bool(J2 <= r.J2 * (1 + 1e-9)), "bool (J2 <= J2_eq7, within 1e-9 relative)")
    v.add("spr_certified", cert["spr_certified"], "bool (frequency sweep and KYP LMI, evaluation.certify)")
    v.add("closed_loop_stable", cert["closed_loop_stable"], "bool (linear closed loop Hurwitz)")
    v.add("kyp_status", cert["kyp_status"], "KYP LMI solver status")
    v.add("min_hermitian_part", cert["min_hermitian_part"], "N s/m (min over omega of min eig (G + G^H)/2)")
    v.add("high_frequency_limit", cert["high_frequency_limit"], "N/(m s) (lim omega^2 of the min Hermitian part)")
    v.add("Kp", Kp.tolist(), "N/m")
    v.add("eq7_diag_Q", q.tolist(), "(state weights, x = [q, q'])")
    v.update({"eq7_diag_R": rr.tolist(), "eq7_diag_Qc": qc.tolist()}, "")
    v.add("eq7_Kp", Kp7.tolist(), "N/m")
    v.update({"controller_poles_max_abs": float(np.abs(np.linalg.eigvals(Ac)).max()),
              "eq7_controller_poles_max_abs": float(np.abs(np.linalg.eigvals(Ac7)).max())}, "rad/s")
    v.update({"frequency": evaluation.frequency_data(Ac, Bc, Cc), "eq7_frequency": evaluation.frequency_data(Ac7, Bc7, Cc7)},
             freq_unit)
    v.update(evaluation.flatten_tracking(metrics), evaluation.tracking_units(metrics))
    prov = {"optimizer": "eq. (7): scipy SLSQP, adjoint J2 gradients (Riccati/Lyapunov maps by forward differences); "
                         "KYP coordinates: scipy L-BFGS-B, analytic J2 gradient",
            "eq7_nit": r.n_iter, "eq7_nfev": r.n_eval, "eq7_message": r.message, "search_options": dict(SEARCH),
            "kyp_solver": cert["kyp_solver"], "kyp_realization": cert["kyp_realization"],
            "tracking_nfev": {k: m["nfev"] for k, m in metrics.items()}}
    return Result(v, series=tuple(series), systems=evaluation.systems_entry(Pg, Kp, Ac, Bc, Cc),
                  provenance=prov)
