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
The design reported is (ii)."""
from __future__ import annotations

import numpy as np

from replicate.runtime.result import ComputeError, Values
from replicate.forbes2011 import optimize
from replicate.forbes2011.evaluation import design_result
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
        out.append((optimize.optimize_full(M, x0).J2, x0))
    return sorted(out, key=lambda t: t[0])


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
