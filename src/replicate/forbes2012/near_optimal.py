"""The near-optimal set of the Forbes 2012 H2 weight fit (issue 27, item 4), run by hand::

    PYTHONPATH=src .venv/bin/python -m replicate.forbes2012.near_optimal

The fit (:mod:`replicate.forbes2012.weight_fit`) is flat: weights other than the optimum
match the printed controller features almost as well and predict other hybrid margins. The
set follows parameters.yaml ``near_optimal``, committed before this code (fc7dfc5): every
point of ``points`` scrambled Sobol points (``seed``) uniform in log10 (sigma_d, q_p, q_v)
within +-``domain_decades`` of the fitted weights (``h2``) whose objective
(:func:`replicate.forbes2012.weight_fit.objective`, the fit's own) is within ``tolerance`` of
the optimum's, plus the optimum itself as member 0 (its weights carried over from ``h2``).
Each member's predictions (``weight_fit.PREDICTIONS``: the hybrid margins on g1* and g1 and
the hybrid J ratio; None where a margin is infinite) come from the same evaluation as its
objective. The set is written to ``data/forbes2012/near_optimal.yaml``
(:func:`replicate.core.near_optimal.summary`); the result ``forbes2012/near_optimal`` reads
it and refuses it when stale (:func:`check_stored`). ~0.4 s per point (an H2 synthesis and a
GKYP SDP).
"""
from __future__ import annotations

import numpy as np

from replicate.forbes2012.near_optimal_stored import (CALIBRATION, COMMAND, COORDINATES, FILE, check_stored,
                                                      fitted_weights as _weights)

__all__ = ["COORDINATES", "CALIBRATION", "FILE", "draw", "check_stored"]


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
    w0 = _weights(Ps)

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
    logs = np.log10([m[1] for m in members])
    return N.summary(CALIBRATION, COORDINATES, spec.as_dict(), len(pts), J0, [m[2] for m in members],
                     [dict(zip(COORDINATES, m[1])) for m in members], [m[0] for m in members],
                     N.edges(logs, c, spec.domain_decades, COORDINATES),
                     {k: [m[3][k] for m in predicted] for k in W.PREDICTIONS})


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
