"""Result ``table4``: the variable-order MIMO SPR controllers ``G(s) = g(s) Z`` of
Forbes & Damaren 2011, Sec. 6.2, n = 1..5 (Table 4), their J2, SPR certificates and the
nonlinear tracking of the n = 5 design (Fig. 12).

* ``J2_at_published``: J2 of the printed (a, h_n) with the unprinted Z (full, 3 entries: no
  scale redundancy once h is fixed) and Kp re-optimized (multi-start SLSQP). Row n = 1 is the
  calibration target of the weight scale (kind: calibrated); rows 2-5 are predictions.
* ``J2_optimized``: our re-optimization (a, h_1..h_n, Z, Kp) with the frequency-domain SPR
  constraint Re g(j omega) >= 0 on the grid of ``twolink.yaml``, warm-started n -> n+1 with
  h_{n+1} = 1e-14 as in Sec. 5.2 (``J2_optimized_chain``: the paper's procedure), and second
  starts from the printed row n and from the best design of order n - 1; the lowest is kept
  (``J2_optimized``). The SPR constraint is enforced by the exchange method (grid points
  added where a dense sweep finds Re g below half the margin).
  Normalization of the redundancy g Z = (c g)(Z / c): det Z = 1 (the gain lives in h), so
  our h_n are comparable with the printed ones only after rescaling the printed h by
  sqrt(det Z) of their best Z (``h_published_normalized``).
"""
from __future__ import annotations

import numpy as np

from replicate.core import j2opt
from replicate.core.decide import Candidate, nonincreasing, select
from replicate.core.j2opt import InfeasibleStart, OptResult, minimize_j2
from replicate.runtime.result import ComputeError, Result, Values
from replicate.forbes2011.twolink import evaluation
from replicate.forbes2011.twolink import controllers as dz
from replicate.forbes2011.twolink.gradients import ritz_fixed_partial_grad, ritz_partial_grad

__all__ = ["compute", "j2_at_published", "reoptimize", "INNER_STARTS"]

#: starting (Z, Kp) of the multi-start over the unprinted Z and Kp: Z = z I, Kp = k I
INNER_STARTS = ((0.4, 80.0), (0.25, 3000.0))
#: dense grid on which the exchange method looks for SPR violations between the optimizer's points
DENSE = np.logspace(-4, 8, 2401)
#: further exchange rounds before a run counts as failed ("the SPR exchange did not settle"):
#: the rounds a run needs depend on its path (n = 4 needed 5 and n = 5 needed 8 on one
#: +1e-12 path of tests/reliability/test_roundoff.py, where 6 failed the chain's n = 5 and
#: flipped the winner); a run that settles earlier is unchanged by the larger budget
MAX_EXCHANGE = 20
_BOUNDS6 = [(-12.0, 12.0), (-1e3, 1e3), (-12.0, 12.0)] * 2


def j2_at_published(lin, W, a, h, extra_starts=()):
    """Best J2 over (Z, Kp) for printed (a, h); returns (OptResult, Z, Kp)."""
    cands = []
    starts = [np.array([np.log(np.sqrt(z)), 0.0, np.log(np.sqrt(z)), np.log(np.sqrt(k)), 0.0, np.log(np.sqrt(k))])
              for z, k in INNER_STARTS] + [np.asarray(x) for x in extra_starts]
    for i, x0 in enumerate(starts):
        try:
            r = minimize_j2(dz.ritz_fixed_build(lin, W, a, h), x0, bounds=_BOUNDS6,
                            partial_grad=ritz_fixed_partial_grad(lin, W, a, h))
        except (dz.DesignError, InfeasibleStart):
            continue
        if r.success:
            cands.append(Candidate(f"start {i}", r.J2, r))
    if not cands:
        raise ComputeError(f"no start stabilizes the printed Table 4 design n = {len(h)} (a = {a})")
    best = select(cands).payload  # within core.decide.J2_BAND the first start (INNER_STARTS, then extra) wins
    return best, dz.chol2(*best.x[:3]), dz.chol2(*best.x[3:6])


def _normalized_x(a, h, Z, Kp):
    """Optimizer coordinates of a design with Z rescaled to det Z = 1."""
    c = np.sqrt(np.linalg.det(Z))
    l11, l21, l22 = dz.chol2_inverse(Z / c)
    return np.concatenate([[np.log(a)], np.asarray(h) * c / dz.H_SCALE, [l11, l21], dz.chol2_inverse(Kp)])


def _violations(a, h):
    """Frequencies where Re g - margin/2 < 0: every local minimum of the dense sweep, refined
    by a bounded scalar minimization in log omega between its neighbours."""
    from scipy.optimize import minimize_scalar

    def f(lw):
        w = np.atleast_1d(10.0 ** np.asarray(lw))
        return dz.ritz_re(a, h, w) - 0.5 * dz.spr_margin(a, w)

    lw = np.log10(DENSE)
    fv = f(lw)
    bad = []
    for i in range(DENSE.size):
        lo, hi = max(i - 1, 0), min(i + 1, DENSE.size - 1)
        if fv[i] <= fv[lo] and fv[i] <= fv[hi]:
            if lo < i < hi:
                r = minimize_scalar(lambda x: float(f(x)[0]), bounds=(lw[lo], lw[hi]), method="bounded",
                                    options={"xatol": 1e-6})
                x, v = r.x, r.fun
            else:
                x, v = lw[i], fv[i]
            if v < 0:
                bad.append(10.0 ** x)
    return np.array(bad)


def spr_exchange(build, x0, n, grid, partial_grad=None):
    """SLSQP on the SPR grid, then the exchange method (:func:`replicate.core.j2opt.exchange`):
    frequencies where the dense sweep finds Re g below the margin are added to the constraint
    grid and the problem is re-solved from the last point, until none is left (at most
    MAX_EXCHANGE further rounds). Returns ``(result, grid, exchange rounds or -1)``."""
    runs, grid, bad = j2opt.exchange(
        lambda x, g: minimize_j2(build, x, constraints=[dz.ritz_spr_constraint(n, g)], partial_grad=partial_grad),
        lambda x: _violations(*dz.ritz_params(x, n)[:2]), x0, grid, rounds=MAX_EXCHANGE + 1)
    return runs[-1], grid, len(runs) - 1 if bad.size == 0 else -1


def _solve(S, n, x0):
    """SLSQP + exchange from x0; None if it fails (no convergence, or the SPR exchange did
    not settle)."""
    try:
        r, grid, rounds = spr_exchange(dz.ritz_build(S.lin, S.W, n), x0, n, S.grid,
                                       partial_grad=ritz_partial_grad(S.lin, S.W, n))
    except (dz.DesignError, InfeasibleStart):
        return None
    return r if r.success and rounds >= 0 else None


def _pack(r, n, how):
    a, h, Z, Kp = dz.ritz_params(r.x, n)
    return {"n": n, "x": r.x, "a": a, "h": h, "Z": Z, "Kp": Kp, "J2": r.J2, "start": how, "nit": r.n_iter,
            "nfev": r.n_eval, "message": r.message}


def _extend(x, n):
    """Design of order n-1 as a start of order n: h_n = 1e-14 (Sec. 5.2)."""
    return np.concatenate([x[:n], [1e-14 / dz.H_SCALE], x[n:]])


#: label (``start``) of an order whose searches did not lower J2 beyond the band of
#: :mod:`replicate.core.decide`: the order-(n-1) design with h_n = 0, its J2 carried over
PADDED = "no improvement at order n: the order-(n-1) design, h_n = 0"
#: label of the printed row kept as the design (no search lowered J2 beyond the band)
PRINTED_KEPT = "printed row (kept: no search lowered J2 beyond the band)"


def _padded(d, n):
    """Candidate: the order-(n-1) design ``d`` as order n with h_n = 0 exactly (the same
    controller), its J2 carried over, never evaluated again; a reference of
    :func:`replicate.core.decide.select` (the winner is never above it)."""
    x = np.concatenate([d["x"][:n], [0.0], d["x"][n:]])
    r = OptResult(x=x, J2=d["J2"], n_iter=0, n_eval=0, success=True, message=PADDED)
    return Candidate(PADDED, d["J2"], _pack(r, n, PADDED), reference=True)


def _run_candidate(S, n, x0, how):
    r = _solve(S, n, x0)
    return None if r is None else Candidate(how, r.J2, _pack(r, n, how))


def _chain(S, published_designs) -> list:
    """The paper's procedure: n = 1 from the printed row 1, then n -> n+1 warm starts with
    h_{n+1} = 1e-14 (each order from the one before: sequential); at each order the padded
    order-(n-1) design is a candidate too (:func:`_padded`), so the chain never rises."""
    chain = []
    for row, (_, Zp, Kpp) in zip(S.P.table4, published_designs):
        n = row["n"]
        if n == 1:
            r = _solve(S, n, _normalized_x(row["a"], row["h"], Zp, Kpp))
            if r is None:
                raise ComputeError("Ritz re-optimization n = 1 did not converge from the printed row")
            chain.append(_pack(r, n, "published row"))
        else:
            cands = [_padded(chain[-1], n), _run_candidate(S, n, _extend(chain[-1]["x"], n), "warm start n-1 (chain)")]
            chain.append(select([c for c in cands if c is not None]).payload)
    return chain


def _reopt_task(ctx, item):
    """One independent piece of :func:`reoptimize` (forked_map): the chain, or the start from
    printed row ``k`` (None if it fails)."""
    S, published_designs = ctx
    if item == "chain":
        return _chain(S, published_designs)
    row, (_, Zp, Kpp) = S.P.table4[item], published_designs[item]
    rp = _solve(S, row["n"], _normalized_x(row["a"], row["h"], Zp, Kpp))
    return None if rp is None else _pack(rp, row["n"], "published row")


def _printed(row, pub):
    """Candidate: the printed row itself (a, h_n with its best Z and Kp, normalized to
    det Z = 1: the same controller), J2 = ``J2_at_published`` carried over; a reference. None
    when the printed g violates the SPR margin the searches enforce (a dense-sweep violation,
    :func:`_violations`): it is then no admissible outcome of the re-optimization."""
    r, Z, Kp = pub
    if _violations(row["a"], np.asarray(row["h"], dtype=float)).size:
        return None
    x = _normalized_x(row["a"], row["h"], Z, Kp)
    d = _pack(OptResult(x=x, J2=r.J2, n_iter=0, n_eval=0, success=True, message=PRINTED_KEPT), row["n"], PRINTED_KEPT)
    return Candidate(PRINTED_KEPT, r.J2, d, reference=True)


def reoptimize(S, published_designs):
    """Ritz designs n = 1..5 with the SPR constraint (exchange method).

    Returns ``(chain, best)``: ``chain`` follows the paper's procedure (n = 1 from the printed
    row 1, then n -> n+1 warm starts with h_{n+1} = 1e-14; :func:`_chain`); ``best`` is chosen
    at each n by :func:`replicate.core.decide.select` among, in this tie-break order: the best
    design of order n - 1 padded with h_n = 0 (:func:`_padded`, n >= 2), the chain's design,
    SLSQP from the printed row n (normalized to det Z = 1), SLSQP warm-started from the best
    design of order n - 1 (when it is not the chain's), and the printed row itself
    (:func:`_printed`). The padded design and the printed row are references, so ``best`` is
    non-increasing in n and never above J2 at the printed row, exactly. The chain and the
    printed-row starts are independent: forked workers (``S.workers``), the same numbers.
    """
    from replicate.runtime.parallel import forked_map

    rows = S.P.table4
    items = ["chain"] + list(range(1, len(rows)))
    out = forked_map(_reopt_task, items, S.workers, (S, published_designs))
    chain, pubs = out[0], [None] + out[1:]
    printed = [_printed(row, pub) for row, pub in zip(rows, published_designs)]
    best = [select([c for c in (Candidate("chain", chain[0]["J2"], chain[0]), printed[0]) if c is not None]).payload]
    for k in range(1, len(rows)):
        n = rows[k]["n"]
        cands = [_padded(best[-1], n), Candidate(chain[k]["start"], chain[k]["J2"], chain[k])]
        if pubs[k] is not None:
            cands.append(Candidate("published row", pubs[k]["J2"], pubs[k]))
        if not np.array_equal(best[-1]["x"], chain[k - 1]["x"]):  # else: the chain's own run, identical
            cands.append(_run_candidate(S, n, _extend(best[-1]["x"], n), "warm start n-1 (best)"))
        cands.append(printed[k])
        best.append(select([c for c in cands if c is not None]).payload)
    return chain, best


def compute(options, data_dir) -> Result:
    """The g(s) Z Ritz designs of Table 4 (Sec. 6.2): J2 at the printed (a, h_n) and
    the re-optimization n = 1..5 with the SPR constraint, and the tracking of n = 5.

    Parameters
    ----------
    options : dict
        Read by :class:`replicate.forbes2011.twolink.evaluation.Setup`: ``horizon`` [s] (the
        simulation horizon, at least the slew), ``weights_family`` (``position_noise``,
        default, or ``torque_noise``), ``weight_scale`` (default 1), ``workers`` (forked
        processes of the independent slews and searches; the numbers do not depend on it).
    data_dir : Path
        ``data/forbes2011/``: ``twolink.yaml`` (Table 3 arm, manoeuvre, weights, choices).

    Returns
    -------
    Result
        J2 printed, at the printed designs and re-optimized per n [-], the designs (a, h, Z,
        Kp), SPR certificates, frequency data and the tracking metrics of n = 5; logs ``tracking``,
        ``tracking_payload150``, ``tracking_payload050`` (nonlinear slews); ``systems.json``.

    Raises
    ------
    ComputeError
        The n = 1 re-optimization did not converge from the printed row, or an option is invalid.
    """
    S = evaluation.setup(data_dir, options)
    lin, W = S.lin, S.W
    # --- J2 at the printed (a, h) ---
    pub, prev = [], None
    for row in S.P.table4:
        r, Z, Kp = j2_at_published(lin, W, row["a"], row["h"], extra_starts=[prev] if prev is not None else ())
        pub.append((r, Z, Kp))
        prev = r.x
    J2_pub = [r.J2 for r, _, _ in pub]
    printed_spr = [bool(np.min(dz.ritz_re(row["a"], row["h"], np.logspace(-4, 8, 2401))) > 0) for row in S.P.table4]
    # --- re-optimization ---
    chain, opt = reoptimize(S, pub)
    # --- certificates, systems, frequency data ---
    designs, designs_opt, certs, certs_pub, freq = [], [], [], [], {}
    for row, (r, Z, Kp) in zip(S.P.table4, pub):
        Ac, Bc, Cc = dz.ritz_mimo(row["a"], row["h"], Z)
        Pg = S.plant(Kp)
        designs.append(evaluation.systems_entry(Pg, Kp, Ac, Bc, Cc))
        # the printed rows: frequency-domain SPR of g (closed form) and loop stability; the KYP
        # LMI is spent on the designs this result produces
        fc = dz.ritz_re(row["a"], row["h"], DENSE)
        certs_pub.append({"spr_certified": bool(fc.min() > 0 and np.linalg.eigvalsh(Z).min() > 0),
                          "closed_loop_stable": bool(evaluation.spectral_abscissa(
                              evaluation.closed_loop(Pg, Ac, Bc, Cc).A) < 0)})
    for d in opt:
        Ac, Bc, Cc = dz.ritz_mimo(d["a"], d["h"], d["Z"])
        Pg = S.plant(d["Kp"])
        designs_opt.append(evaluation.systems_entry(Pg, d["Kp"], Ac, Bc, Cc))
        certs.append(evaluation.certify(Ac, Bc, Cc, Pg))
        fd = evaluation.frequency_data(Ac, Bc, Cc)
        freq[d["n"]] = fd
    # --- nonlinear tracking of the n = 5 design ---
    d5 = opt[-1]
    Ac, Bc, Cc = dz.ritz_mimo(d5["a"], d5["h"], d5["Z"])
    series, metrics = evaluation.track_all(S, d5["Kp"], Ac, Bc, Cc)
    J2_opt = [d["J2"] for d in opt]
    J2_chain = [d["J2"] for d in chain]
    printed = [row["J2"] for row in S.P.table4]
    v = Values()
    v.update({"J2_at_published": J2_pub, "J2_optimized": J2_opt, "J2_printed": printed}, "")
    v.add("J2_optimized_chain", J2_chain, "(the paper's warm-start chain n -> n + 1)")
    v.add("J2_optimized_chain_nonincreasing", nonincreasing(J2_chain),
          "bool (exactly: the padded order-(n-1) design is a candidate at each order, its J2 carried over)")
    v.add("a_printed", [row["a"] for row in S.P.table4], "rad/s (design input, Table 4)")
    v.add("h_printed", [row["h"] for row in S.P.table4], "(design input, Table 4)")
    v.add("spr_certified", [c["spr_certified"] for c in certs], "")
    v.add("spr_certified_at_published", [c["spr_certified"] for c in certs_pub],
          "bool per n (printed g SPR on a dense grid and Z_at_published > 0)")
    v.add("closed_loop_stable_at_published", [c["closed_loop_stable"] for c in certs_pub],
          "bool per n (linear closed loop Hurwitz at the printed design)")
    v.add("printed_g_is_spr", printed_spr, "bool per n (Re g(j omega) > 0 of the printed (a, h) on 1e-4..1e8 rad/s)")
    v.add("closed_loop_stable", [c["closed_loop_stable"] for c in certs], "bool per n (linear closed loop Hurwitz)")
    v.add("kyp_status", [c["kyp_status"] for c in certs], "KYP LMI solver status per n")
    v.add("min_hermitian_part", [c["min_hermitian_part"] for c in certs],
          "N s/m per n (min over omega of min eig (G + G^H)/2)")
    v.add("J2_optimized_nonincreasing", nonincreasing(J2_opt),
          "bool (exactly: the padded best order-(n-1) design is a candidate at each order, its J2 carried over)")
    v.add("J2_at_published_decreasing", bool(all(b < a for a, b in zip(J2_pub, J2_pub[1:]))),
          "bool (J2 at the printed designs strictly decreasing in n)")
    v.add("J2_optimized_le_at_published", [bool(o <= p) for o, p in zip(J2_opt, J2_pub)],
          "bool per n (optimized J2 <= J2 at the printed design, exactly: the printed row is a candidate when it "
          "meets the SPR margin)")
    v.add("J2_at_published_over_printed", [j / p for j, p in zip(J2_pub, printed)], "")
    v.add("a_optimized", [d["a"] for d in opt], "rad/s")
    v.add("h_optimized", [d["h"].tolist() for d in opt], "(det Z = 1 normalization)")
    v.add("Z_optimized", [d["Z"].tolist() for d in opt], "(det Z = 1)")
    v.add("Kp_optimized", [d["Kp"].tolist() for d in opt], "N/m")
    v.add("Z_at_published", [Z.tolist() for _, Z, _ in pub], "(printed h)")
    v.add("Kp_at_published", [Kp.tolist() for _, _, Kp in pub], "N/m")
    v.add("h_published_normalized", [(np.asarray(row["h"]) * np.sqrt(np.linalg.det(Z))).tolist()
                                     for row, (_, Z, _) in zip(S.P.table4, pub)],
          "printed h_n x sqrt(det Z_at_published)")
    v.add("optimized_start", [d["start"] for d in opt], "per n: the start that won (reoptimize)")
    v.add("frequency", {str(k): f for k, f in freq.items()},
          "omega [rad/s], sigma_max and min Hermitian part of G(j omega) [N s/m]")
    v.update(evaluation.flatten_tracking(metrics), evaluation.tracking_units(metrics))
    prov = {"optimizer": "scipy SLSQP, adjoint J2 gradients", "kyp_solver": certs[0]["kyp_solver"],
            "nit": [d["nit"] for d in opt], "nfev": [d["nfev"] for d in opt],
            "messages": [d["message"] for d in opt], "tracking_nfev": {k: m["nfev"] for k, m in metrics.items()}}
    return Result(v, series=tuple(series),
                  systems={"designs": designs, "designs_optimized": designs_opt}, provenance=prov)
