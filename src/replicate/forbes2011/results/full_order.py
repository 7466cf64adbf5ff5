"""Result ``full_order``: the full-order SPR controller of Sec. 5.3 of Forbes & Damaren
2011 (Figs. 7-8; printed J2 = 2.8049), under the primary weight family.

Two searches, both run for every family in ``calibration`` (families.design_set):
(i) the paper's eq. (7) (LQR gain Kc, Bc from the KYP equations (1a)-(1b); design
variables diag(Q), r, diag(Qc), Kp) from the stored start 'full_order_start' (the best
of a 40-start seeded multistart study under the tip-force weights, log q, log qc uniform
in [-6, 6] and [-4, 6], log r in [-8, 0], Kp = 2.8, seed 1; ``benchmarks/bench_forbes2011.py
--multistart`` re-runs it); its landscape has many local minima (``J2_eq7``);
(ii) the search over every full-order SPR controller (:mod:`replicate.forbes2011.embedding`,
which contains eq. (7) and every lower-order SPR controller padded to the plant order),
started from the eq. (7) optimum, the third-order design and each Ritz design: J2 <= the
third-order and every Ritz J2 by construction (``winning_start`` says which start won).
The design reported is (ii).

The paper's own parameterization, eq. (7), is also reported on its own, per family
(issue 29, item 3): ``J2_eq7_best_by_family`` is the better of the eq. (7) optimum from
'full_order_start' (``J2_eq7_by_family``, run in ``calibration``) and, for a family with an
entry in parameters.yaml 'full_order_eq7_starts' (the best start of the same seeded 40-start
study under that family's own weights), the eq. (7) optimum from it, run here; the winner is
:func:`replicate.core.decide.select`'s (the 'full_order_start' optimum first, so within
:data:`~replicate.core.decide.J2_BAND` it wins). ``eq7_below_third_by_family`` compares it with
the family's third-order design: the printed 2.8049 < 2.8293 for the paper's parameterization
(Secs. 5.1.1, 5.3.1), null under a family without finite gains (not determined, as
calibration ``full_below_third_by_family``). Unlike (ii), eq. (7) does not contain the
third-order design, so this ordering is not guaranteed by construction."""
from __future__ import annotations

import numpy as np

from replicate.runtime.result import ComputeError, Values
from replicate.forbes2011 import optimize
from replicate.forbes2011.evaluation import design_result
from replicate.forbes2011.model import Model
from replicate.forbes2011.params import load

__all__ = ["compute", "start", "eq7_best"]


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
        out.append((optimize.optimize_full(M, x0).J2, x0))
    return sorted(out, key=lambda t: t[0])


def eq7_best(P, cal: dict) -> dict:
    """Per family of ``cal`` (calibration ``families``): ``{"J2", "start", "converged"}`` of the
    better eq. (7) optimum (module docstring): the one from 'full_order_start' (calibration's)
    and, where parameters.yaml 'full_order_eq7_starts' has the family, the one from that start."""
    from replicate.core.decide import Candidate, select

    out = {}
    for name, f in cal.items():
        d = f["designs"]
        cands = [Candidate("full_order_start", float(d["full_order_eq7_J2"]), bool(d["full_order_eq7_converged"]))]
        x0 = (P.full_order_eq7_starts or {}).get(name)
        if x0 is not None:
            M = Model(P.link, P.disc, P.mu, P.family(name).weights)
            r = optimize.optimize_full(M, start_of(x0, M), ftol=P.optimizer.ftol, maxiter=P.optimizer.maxiter)
            cands.append(Candidate("full_order_eq7_starts", float(r.J2), bool(r.success)))
        win = select(cands)
        out[name] = {"J2": win.J2, "start": win.label, "converged": win.payload}
    return out


def start_of(x0, M) -> np.ndarray:
    """A stored eq. (7) start as an array, checked against the plant's size."""
    x0 = np.asarray(x0, dtype=float)
    if x0.size != 2 * M.n_states + 2:
        raise ComputeError(f"an eq. (7) start has {x0.size} entries, the plant needs {2 * M.n_states + 2}")
    return x0


def compute(options, data_dir, needs):
    """The full-order SPR controller of Sec. 5.3 (module docstring), optimized in
    ``calibration`` under the primary family, evaluated here.

    Parameters
    ----------
    options : dict
        Unused (the result has no options).
    data_dir : Path
        ``data/forbes2011/``: ``parameters.yaml`` (link, discretization, weight families,
        Table 2, optimizer settings).
    needs : dict
        ``{"calibration": values}``: the fitted weight families and every family's designs
        (``families``, ``primary``).

    Returns
    -------
    Result
        J2 [-] of the search over all full-order SPR controllers and of eq. (7), the winning
        start, the SPR certificate, responses, roll-off frequency and robustness map; log
        ``responses``; ``systems.json``.
    """
    from replicate.forbes2011 import embedding
    from replicate.forbes2011.results import table2

    P = load(data_dir)
    M = Model(P.link, P.disc, P.mu, P.weights)
    cal = needs["calibration"]["families"]
    fam = cal[P.primary]["designs"]
    N = M.n_states
    Ac, Bc, Cc, Kp = embedding.unpack(fam["full_order_x"], N)
    J3 = {k: f["J2"]["third_order"] for k, f in cal.items()}
    Jf = {k: f["J2"]["full_order"] for k, f in cal.items()}
    extra = Values()
    extra.add("converged", True, "bool (true: the best of the searches run in calibration)")
    extra.add("winning_start", fam["full_order_winning_start"], "label of the start whose search won")
    extra.add("starts", fam["full_order_starts"],
              "{start: {J2_start [-] (its embedding), J2 [-] (after the search)}} (null, error: not embeddable)")
    extra.add("J2_eq7", fam["full_order_eq7_J2"], "")
    extra.add("eq7_converged", fam["full_order_eq7_converged"], "bool (L-BFGS-B of the eq. (7) design converged)")
    extra.add("eq7_x", fam["full_order_eq7_x"], "[ln diag(Q) (N), ln r, ln diag(Qc) (N), ln(Kp [N/m])] of eq. (7)")
    extra.add("J2_by_family", table2.by_family(needs, "full_order"), "{weight family: J2 [-]}")
    extra.add("J2_eq7_by_family", {k: f["designs"]["full_order_eq7_J2"] for k, f in cal.items()},
              "{weight family: J2 [-] of the eq. (7) design}")
    best = eq7_best(P, cal)
    extra.add("J2_eq7_best_by_family", {k: b["J2"] for k, b in best.items()},
              "{weight family: J2 [-] of the better eq. (7) optimum (docstring)}")
    extra.add("eq7_best_start_by_family", {k: b["start"] for k, b in best.items()},
              "{weight family: parameters.yaml key of the start it came from}")
    extra.add("eq7_best_converged_by_family", {k: b["converged"] for k, b in best.items()},
              "{weight family: bool (L-BFGS-B of that eq. (7) design converged)}")
    extra.add("J2_eq7_best", best[P.primary]["J2"], "[-] (J2_eq7_best_by_family of the primary family)")
    extra.add("eq7_below_third_by_family",
              {k: (bool(best[k]["J2"] < J3[k]) if f["finite_gains"] else None) for k, f in cal.items()},
              "{weight family: bool (J2 eq. (7) best < third order; null: gains not finite, not determined)}")
    extra.add("winning_start_by_family", {k: f["designs"]["full_order_winning_start"] for k, f in cal.items()},
              "{weight family: label of the winning start}")
    extra.add("le_third_order_every_family", bool(all(Jf[k] <= J3[k] * (1 + 1e-12) for k in cal)),
              "bool (J2 full order <= third order under every family)")
    extra.add("le_every_ritz_every_family", bool(all(Jf[k] <= min(f["J2"]["table2"]) * (1 + 1e-12)
                                                     for k, f in cal.items())),
              "bool (J2 full order <= every Ritz J2 under every family)")
    extra.add("family", P.primary, "weight family (parameters.yaml primary)")
    return design_result(P, M, Kp, Ac, Bc, Cc, extra,
                         provenance={"optimizer": "scipy L-BFGS-B with adjoint J2 gradient over all full-order SPR "
                                                  "controllers (embedding.py), in calibration"})
