"""Every single-link design of Forbes & Damaren 2011 under one weight family (issue 12):
the Table 2 order evolution (Sec. 5.2), the third-order design (Sec. 5.1), the full-order
design (Sec. 5.3, eq. (7), and the search over all full-order SPR controllers started from
the embedded lower-order designs, :mod:`replicate.forbes2011.embedding`) and the
unconstrained H2 optimum (Sec. 4), with the qualitative statements the primary family's
criterion tests (parameters.yaml 'families.criterion'): H2 optimum SPR or not, SPR
constraint active or not, gains finite or not.

The result ``calibration`` runs :func:`design_set` for every family; the design results
(table2, third_order, full_order, h2_optimal) evaluate the primary family's designs.
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from replicate.forbes2011 import controllers, embedding
from replicate.forbes2011 import evaluation, optimize as design
from replicate.forbes2011.optimize import md_spr_slack, ritz_spr_slack  # noqa: F401  (re-exported)
from replicate.forbes2011.model import Model

__all__ = ["design_set", "main_part", "eq7_part", "assemble", "search_one", "ritz_spr_slack", "md_spr_slack", "ACTIVE", "BOUND", "FINITE", "full_order_search",
           "h2_bound"]

#: the SPR margin binds when its slack is at most this (issue 12)
ACTIVE = 1e-6
#: bound of Kp [N/m] and a [1/s] in the optimizers (design.optimize_ritz, optimize_md)
BOUND = 1e4
#: gains are "finite" when every optimized Kp [N/m] and a [1/s] stays below this (a tenth
#: of the optimizers' bound BOUND; the unconstrained H2 search over Kp stops at 1e3)
FINITE = 0.1 * BOUND


def search_one(P, M, start):
    """:func:`full_order_search` from one start ``(Ac, Bc, Cc, Kp[, Pc])``: ``(x, J2, entry)``,
    ``x`` None when the start cannot be embedded."""
    N = M.n_states
    Ac, Bc, Cc, Kp, *Pc = start
    try:
        x0 = embedding.embed(Ac, Bc, Cc, Kp, N, Pc=Pc[0] if Pc else None)
    except controllers.DesignError as exc:
        return None, None, {"J2_start": None, "J2": None, "error": str(exc)}
    J0 = embedding.objective(M, x0, N)[0]
    x, J, _ = embedding.optimize(M, x0, N, ftol=P.optimizer.ftol, maxiter=P.optimizer.maxiter * 5)
    return x, J, {"J2_start": float(J0), "J2": float(J), "x0": x0}


def _best_of(runs: dict):
    """``(best label, (x, J2), {label: entry})`` of :func:`search_one` runs, chosen by
    :func:`replicate.core.decide.select`: within the band the first run in start order wins,
    and the winner is never above any start's own J2 (``J2_start``, the embedded design,
    carried over). Each start is also a candidate after the runs (label ``<start> (start)``),
    so a winner always exists; full order <= every embedded design then holds exactly."""
    from replicate.core.decide import Candidate, select

    out, cands, starts = {}, [], []
    for label, (x, J, entry) in runs.items():
        entry = dict(entry)
        x0 = entry.pop("x0", None)
        out[label] = entry
        if x is not None:
            cands.append(Candidate(label, J, x))
            starts.append(Candidate(f"{label} (start)", entry["J2_start"], x0, reference=True))
    win = select(cands + starts)
    return win.label, (win.payload, win.J2), out


def full_order_search(P, M, starts: dict):
    """Minimize J2 over all full-order SPR controllers (:mod:`embedding`) from each start
    ``{label: (Ac, Bc, Cc, Kp)}`` (SPR controllers of order <= plant order); returns
    ``(best label, best (x, J2), {label: {"J2_start", "J2"}})``."""
    return _best_of({label: search_one(P, M, st) for label, st in starts.items()})


def h2_bound(P, W):
    """The unconstrained H2 optimum under weights ``W``: LQG with Kp searched on [1e-2, 1e3]
    N/m, as :func:`main_part` uses it; ``(J2, Kp, is_spr, min Re g)``."""
    Jh, Kh, (Ah, Bh, Ch), _ = design.lqg_optimum(Model(P.link, P.disc, P.mu, W))
    cert = evaluation.certify(Ah, Bh, Ch)
    return float(Jh), Kh, bool(cert["spr_certified"]), float(cert["min_re_g"])


def eq7_part(P, W) -> dict:
    """The eq. (7) design of Sec. 5.3 from the stored start and the full-order search from it
    (independent of the other designs of :func:`design_set`, so it can run in parallel)."""
    from replicate.core.lti import lyap

    from replicate.forbes2011.results import full_order

    M = Model(P.link, P.disc, P.mu, W)
    kw = {"ftol": P.optimizer.ftol, "maxiter": P.optimizer.maxiter}
    eq7 = design.optimize_full(M, full_order.start(P, M), **kw)
    Kp7, c7 = design.full_controller(M, eq7.x)
    N = M.n_states
    # the KYP matrix of eq. (7) itself: Pc Ac + Ac^T Pc = -Qc, Pc Bc = Kc^T (exact)
    Pc7 = lyap(c7.Ac.T, -np.diag(np.exp(eq7.x[N + 1:2 * N + 1])))
    run = search_one(P, M, (c7.Ac, c7.Bc, c7.Cc, Kp7, 0.5 * (Pc7 + Pc7.T)))
    return {"eq7": eq7, "run": run}


def design_set(P, W, *, full_order_eq7=True) -> dict:
    """All single-link designs under the weights ``W``; plain numbers and vectors
    (:func:`main_part` and :func:`eq7_part`, which are independent, then :func:`assemble`)."""
    return assemble(P, W, main_part(P, W), eq7_part(P, W) if full_order_eq7 else None)


def _third_order_not_worse(M, md, x0, r3):
    """The third-order design: the search's result or its start, the Ritz n = 3 design in
    eq. (5) coordinates (the same controller), whichever :func:`replicate.core.decide.select`
    picks (the start is a reference), both evaluated by :func:`replicate.forbes2011.embedding.embedded_J2`. The eq. (5)
    family contains the Ritz n = 3 design, so its optimum is never worse. Under the weights
    'torque + rate noise' (a ~ 1e3) the search's own J2 can lose every digit and stop at a
    design 1.5 % worse than its start (one path of the perturbation test)."""
    from replicate.core.decide import Candidate, select

    cands = [Candidate("search", embedding.embedded_J2(M, md.x), md),
             Candidate("Ritz n = 3 design", embedding.embedded_J2(M, x0), None, reference=True)]
    win = select(cands)
    if win.payload is not None:
        return md
    return replace(md, x=np.asarray(x0, dtype=float), J2=float(r3.J2),
                   message=f"{md.message}; no improvement over the Ritz n = 3 design (kept)")


def main_part(P, W) -> dict:
    """The designs of :func:`design_set` other than eq. (7): Table 2 evolution, third order,
    H2 optimum, and the full-order searches from the embedded third-order and Ritz designs."""
    from replicate.forbes2011.results import table2, third_order

    Pw = replace(P, weights=W)
    M = Model(P.link, P.disc, P.mu, W)
    kw = {"ftol": P.optimizer.ftol, "maxiter": P.optimizer.maxiter}
    ev = table2.optimized_evolution(Pw, M)
    r3 = ev[2] if len(ev) >= 3 else None
    x0 = np.concatenate([third_order.md_from_ritz3(r3.x[-2], r3.x[:-2]), [r3.x[-1]]])
    # the third-order search gets five times the Ritz searches' iteration limit, as the
    # full-order search does: from the n = 3 Ritz design it needs ~540 SLSQP iterations in
    # a flat valley, and a limit of 400 stopped it on one BLAS kernel and not the other
    md = design.optimize_md(M, x0, ftol=P.optimizer.ftol, maxiter=5 * P.optimizer.maxiter)
    md = _third_order_not_worse(M, md, x0, r3)
    Jh, Kh, h2_spr, h2_mre = h2_bound(P, W)
    h2_cert = {"spr_certified": h2_spr, "min_re_g": h2_mre}
    starts = {}
    c3 = controllers.marquez_damaren(*md.x[:6])
    starts["third_order"] = (c3.Ac, c3.Bc, c3.Cc, md.x[6])
    for k, d in enumerate(ev):
        n = d.x.size - 2
        h = d.x[:-2]
        if ev.no_improvement[k]:
            continue  # no improvement at order n: the order n - 1 controller itself, same start
        k = int(np.max(np.nonzero(h)[0])) + 1 if np.any(h != 0) else 1  # trailing h_n = 0: same controller
        c = controllers.ritz(d.x[-2], h[:k])
        starts[f"ritz_n{n}"] = (c.Ac, c.Bc, c.Cc, d.x[-1])
    runs = {label: search_one(P, M, st) for label, st in starts.items()}
    return {"ev": ev, "r3": r3, "md": md, "Kh": Kh, "Jh": Jh, "h2_cert": h2_cert, "runs": runs}


def assemble(P, W, main: dict, eq7) -> dict:
    """The :func:`design_set` summary from :func:`main_part` and :func:`eq7_part` (None: no
    eq. (7) design); the full-order search's starts in the order eq7, third_order, ritz_n*."""
    M = Model(P.link, P.disc, P.mu, W)
    margin = P.optimizer.spr_margin
    ev, r3, md, Kh, Jh, h2_cert = (main[k] for k in ("ev", "r3", "md", "Kh", "Jh", "h2_cert"))
    runs = {}
    if eq7 is not None:
        runs["eq7"] = eq7["run"]
        eq7 = eq7["eq7"]
    runs.update(main["runs"])
    win, (xf, Jf), per_start = _best_of(runs)
    # J2 of the third-order design on the balanced realization (the companion form of eq. (5)
    # spans ~12 decades and its Lyapunov solution can lose every digit far from the optimum)
    J3 = per_start["third_order"]["J2_start"] or float(md.J2)
    ritz_slack = [ritz_spr_slack(d.x, margin) for d in ev]
    md_slack = md_spr_slack(md.x)
    Acf, Bcf, Ccf, Kpf = embedding.unpack(xf, M.n_states)
    gains = {"ritz_Kp": [float(d.x[-1]) for d in ev], "ritz_a": [float(d.x[-2]) for d in ev],
             "third_order_Kp": float(md.x[6]), "full_order_Kp": float(Kpf), "h2_Kp": Kh}
    flat = gains["ritz_Kp"] + gains["ritz_a"] + [gains["third_order_Kp"], gains["full_order_Kp"], Kh]
    return {
        "ritz_x": [d.x.tolist() for d in ev], "ritz_J2": [float(d.J2) for d in ev],
        "ritz_converged": [bool(d.success) for d in ev], "ritz_messages": [d.message for d in ev],
        "ritz_iterations": [int(d.nit) for d in ev], "ritz_nfev": [int(d.nfev) for d in ev],
        "ritz_starts": list(ev.starts), "ritz_J2_printed_reference": list(ev.printed_J2),
        "ritz_no_improvement": ev.no_improvement,
        "third_order_x": md.x.tolist(), "third_order_J2": float(J3), "third_order_converged": bool(md.success),
        "third_order_message": md.message, "third_order_iterations": int(md.nit),
        "third_order_J2_start": float(r3.J2),
        "full_order_x": xf.tolist(), "full_order_J2": float(Jf), "full_order_winning_start": win,
        "full_order_starts": per_start,
        "full_order_eq7_x": None if eq7 is None else eq7.x.tolist(),
        "full_order_eq7_J2": None if eq7 is None else float(eq7.J2),
        "full_order_eq7_converged": None if eq7 is None else bool(eq7.success),
        "h2_J2": float(Jh), "h2_Kp": Kh, "h2_min_re_g": h2_cert["min_re_g"], "h2_is_spr": bool(h2_cert["spr_certified"]),
        "ritz_spr_slack": ritz_slack, "third_order_spr_slack": md_slack,
        "spr_active_by_design": {**{f"table2_n{k + 1}": bool(s <= ACTIVE) for k, s in enumerate(ritz_slack)},
                                 "third_order": bool(md_slack <= ACTIVE), "full_order": False},
        "spr_active": bool(min(ritz_slack + [md_slack]) <= ACTIVE),
        "gains": gains, "finite_gains": bool(max(flat) < 0.99 * FINITE),
    }
