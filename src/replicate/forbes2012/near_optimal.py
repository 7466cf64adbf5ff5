"""The near-optimal set of the Forbes 2012 H2 weight fit (issue 27, item 4), run by hand::

    PYTHONPATH=src .venv/bin/python -m replicate.forbes2012.near_optimal

The fit (:mod:`replicate.forbes2012.weight_fit`) is flat: weights other than the optimum
match the printed controller features almost as well and predict other hybrid margins. The
set follows parameters.yaml ``near_optimal``, committed before this code (fc7dfc5): every
point of ``points`` scrambled Sobol points (``seed``) uniform in log10 (sigma_d, q_p, q_v)
within +-``domain_decades`` of the fitted weights (``h2``) whose objective
(:func:`replicate.forbes2012.weight_fit.objective`, the fit's own) is within ``tolerance`` of
the optimum's, plus the optimum itself as member 0 (its weights carried over from ``h2``).
Each member's predictions are ``weight_fit.PREDICTIONS`` (the hybrid margins on g1* and g1 and
the hybrid J ratio; None where a margin is infinite), from the same evaluation as its
objective, and :data:`EXTRA` (the boolean rows of the margins result that move with the
weights: stability on g1, SPR, the DC-gain constraint, omega_o = 30; the margins of the
passive-mu what-if reading, whose weights are the member's), from the member's own designs
(:func:`member_predictions`). The set is written to ``data/forbes2012/near_optimal.yaml``
(:func:`replicate.core.near_optimal.summary`); the result ``forbes2012/near_optimal`` reads
it and refuses it when stale (:func:`replicate.forbes2012.results.near_optimal.check_stored`). ~0.4 s per point (an H2 synthesis and a
GKYP SDP).
"""
from __future__ import annotations

import math

import numpy as np

from replicate.forbes2012.results.near_optimal import CALIBRATION, COMMAND, COORDINATES, FILE, check_stored, weights

__all__ = ["COORDINATES", "CALIBRATION", "FILE", "EXTRA", "UNDECIDED", "draw", "check_stored", "member_predictions"]

#: the value of a member's prediction that its computation could not decide (a solver stopped
#: without a certificate): text, so that no check reads it as a number, a boolean or "infinite"
UNDECIDED = "undecided"
#: the predictions of each member besides weight_fit.PREDICTIONS (which come with its objective):
#: the margins result's boolean rows that move with the weights, from the member's own H2 and
#: hybrid designs (hybrid_design.claims: the DC-gain constraint, omega_o = 30, the SPR
#: certificate; the closed loops on g1; the gain comparison of Fig. 4)
EXTRA = ("h2_g1_stable", "hybrid_g1_stable", "hybrid_is_spr", "hybrid_gain_below_h2",
         "hybrid_dc_constraint_infeasible", "hybrid_dc_constraint_feasible_omega_c_100",
         "hybrid_dc_constraint_feasible_omega_c_1000", "hybrid_omega_o_30_worse",
         "hybrid_omega_o_100_more_mode2_damping", "whatif_hybrid_g1star_gm_db", "whatif_hybrid_g1star_pm_deg",
         "whatif_hybrid_g1star_pm_freq", "whatif_hybrid_g1_gm_db", "whatif_hybrid_g1_gm_freq")


def member_predictions(Ps, pl, w) -> dict:
    """:data:`EXTRA` under H2 weights ``w``: the member's designs, as the margins result makes
    them for the fitted weights. A side claim or a what-if whose SDP stops without a certificate
    leaves its values :data:`UNDECIDED` (text, with the solver's message for the what-if: None
    is "infinite" for a gain margin, never "not computed"); a failed design raises."""
    from dataclasses import replace

    from replicate.forbes2012 import design as D
    from replicate.forbes2012.hybrid_design import claims, design_hybrid
    from replicate.forbes2012.results.margins import controller_shape
    from replicate.runtime.result import ComputeError

    Pw = replace(Ps, h2=replace(Ps.h2, sigma_d=w[0], q_p=w[1], q_v=w[2]))
    out = {k: UNDECIDED for k in EXTRA}
    syn = design_hybrid(Pw, pl)  # a member's design succeeded in its objective: a failure here stops the draw
    g2s, g2 = syn.g2star, D.controller_ss(syn.g2star, syn.design.C)
    out.update({"h2_g1_stable": bool(np.max(D.closed_loop_poles(pl.g1, g2s).real) < 0),
                "hybrid_g1_stable": bool(np.max(D.closed_loop_poles(pl.g1, g2).real) < 0),
                "hybrid_gain_below_h2": controller_shape(g2s, g2)["hybrid_gain_below_h2"]})
    try:  # the passive-mu what-if reading under these weights (replicate.forbes2012.whatif)
        from replicate.forbes2012.whatif import reading_values

        wv, _ = reading_values(Pw)
        out.update({k: wv[k.removeprefix("whatif_")] for k in EXTRA if k.startswith("whatif_")})
    except (ComputeError, np.linalg.LinAlgError) as exc:  # e.g. its SDP stops 'optimal_inaccurate'
        out.update({k: f"{UNDECIDED}: {str(exc).splitlines()[0][:120]}" for k in EXTRA if k.startswith("whatif_")})
    try:  # the side claims need more SDPs (an analysis SDP may stop without a certificate)
        side = claims(Pw, pl, syn).values
    except (ComputeError, np.linalg.LinAlgError):
        return out
    out.update({k: side[k if k in side else k.removeprefix("hybrid_")] for k in EXTRA
                if out[k] == UNDECIDED and not k.startswith("whatif_")})
    return out


def draw(P, spec, progress=print) -> dict:
    """The near-optimal set under ``spec`` (:class:`replicate.params.NearOptimal`) around the
    primary scaling's fitted weights of ``P``: the values of the ``near_optimal`` result."""
    from replicate.core import near_optimal as N
    from replicate.forbes2012 import design as D
    from replicate.forbes2012 import weight_fit as W
    from replicate.runtime.result import ComputeError

    if spec.sampler != "sobol":
        raise ComputeError(f"forbes2012 near_optimal: sampler {spec.sampler!r}; this fit has three weights and "
                           "uses 'sobol'")
    Ps = W.params_for_scaling(P, P.scaling.primary)
    pl = D.plants(Ps)
    w0 = weights(Ps)

    def evaluate(w):
        """(objective, predictions) of weights ``w``: a failed design costs the fit's MISSING."""
        try:
            f = W.features(Ps, pl, w)
        except (ComputeError, np.linalg.LinAlgError):
            return W.MISSING**2 * len(W.FIT_TARGETS), {k: None for k in W.PREDICTIONS}
        J = float(sum(x * x for x in W.residuals(f).values()))
        return J, {k: (None if f.get(k) is None else float(f[k])) for k in W.PREDICTIONS}

    J0, pred0 = evaluate(w0)
    c = np.log10(w0)
    pts = N.sobol_points(c, spec.domain_decades, spec.points, spec.seed)
    kept = []  # (sample index, weights, objective, predictions)
    for i, x in enumerate(pts):
        w = [float(v) for v in 10.0**x]
        J, pred = evaluate(w)
        if N.in_set([J], J0, spec.tolerance)[0]:
            kept.append((i, w, J, pred))
        if progress and (i + 1) % 64 == 0:
            progress(f"[forbes2012/near_optimal] {i + 1}/{len(pts)} points, {len(kept)} in the set", flush=True)
    members = [(None, w0, J0, pred0)] + kept
    predicted = members[: spec.predictions_on]  # every member here: the predictions come with the objective
    for j, m in enumerate(predicted):  # and the designs' booleans
        m[3].update(member_predictions(Ps, pl, m[1]))
        if progress:
            progress(f"[forbes2012/near_optimal] designs of member {j}/{len(predicted) - 1}", flush=True)
    logs = np.log10([m[1] for m in members])
    return N.summary(CALIBRATION, COORDINATES, spec.as_dict(), len(pts), J0, [m[2] for m in members],
                     [dict(zip(COORDINATES, m[1])) for m in members], [m[0] for m in members],
                     N.edges(logs, c, spec.domain_decades, COORDINATES),
                     {k: [m[3][k] for m in predicted] for k in W.PREDICTIONS + EXTRA})


if __name__ == "__main__":  # pragma: no cover - run by hand
    import time

    import yaml

    from replicate.forbes2012.params import load
    from replicate.io.atomic import atomic_write_bytes
    from replicate.params import DATA_ROOT, load_yaml, near_optimal

    t0 = time.time()
    d = DATA_ROOT / "forbes2012"
    P = load(d)
    spec = near_optimal(load_yaml(d / "parameters.yaml"), d / "parameters.yaml")
    doc = draw(P, spec)
    text = (f"# written by {COMMAND} (issue 27, item 4;\n# criterion: parameters.yaml near_optimal). Member 0 is "
            "the fitted optimum (parameters.yaml h2).\n" + yaml.safe_dump(doc, sort_keys=False))
    atomic_write_bytes(d / FILE, text.encode())
    print(f"wrote {d / FILE}: {doc['n_members']} members of {doc['points_evaluated']} points "
          f"({time.time() - t0:.0f} s)")
