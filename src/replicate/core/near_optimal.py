"""The near-optimal set of a calibration (issue 27, item 4; docs/formats.md "Calibration spread").

A calibration fits unstated parameters theta to printed numbers by minimizing an objective
J(theta). Where J is flat, other theta fit almost as well and predict other things; "the"
calibration is then a set. Its members are drawn by a sampler registered before the run
(``near_optimal`` of the paper's parameters.yaml, :class:`replicate.params.NearOptimal`):

- ``sobol``: ``points`` scrambled Sobol points (``scipy.stats.qmc.Sobol``, ``seed``) uniform
  in log10 theta within +-``domain_decades`` of the optimum (:func:`sobol_points`), clipped to
  the fit's own bounds;
- ``sobol_local``: ``points`` scrambled Sobol points uniform in a box in the principal axes of
  the fit's Gauss-Newton Hessian ``Jr^T Jr`` at the optimum (``Jr``: the Jacobian of the
  residuals in natural-log parameters, objective ``0.5 |r|^2``), whose half-width along axis i
  is ``axis_scale`` x the semi-axis ``sqrt(2 tolerance J* / lambda_i)`` of the quadratic
  model's set, capped at ``domain_decades`` (:func:`local_points`): a sampler that follows a
  valley sharp in some directions and flat in others;
- ``interval`` (one parameter): the ends of {theta: J(theta) <= (1 + tolerance) J*} by
  bisection in log10 theta inside the domain, and ``points`` members evenly spaced in log10
  theta from end to end (:func:`interval_members`).

A point belongs to the set when ``J <= (1 + tolerance) J*`` (:func:`in_set`); the optimum
itself is member 0, carried over from the fit, never re-evaluated into the set. Each member's
predictions are then a list per prediction, member 0 first; :func:`spread` is ``[lo, hi]``
over them, and :func:`edges` names the coordinates where the set reaches the domain's edge
(the spread is then a lower bound). Pure numerics: no files, no paper.
"""
from __future__ import annotations

import math

import numpy as np

__all__ = ["sobol_points", "local_points", "local_edges", "in_set", "interval_members", "edges", "spread", "summary",
           "from_stored", "SUMMARY_KEYS"]

#: the summary keys of every paper's ``near_optimal`` result (docs/formats.md "Calibration spread")
SUMMARY_KEYS = ("calibration", "coordinates", "sampler", "points_evaluated", "n_members", "objective_optimum",
                "member_objective", "member_weights", "member_sample", "edges", "members", "spread")


def sobol_points(center_log10, decades: float, n: int, seed: int, lo=None, hi=None) -> np.ndarray:
    """``(n, d)`` log10 points: scrambled Sobol (``seed``) uniform in ``center +- decades``, each
    coordinate clipped to ``[lo, hi]`` (log10 bounds of the fit, optional). ``n`` is a power of two."""
    from scipy.stats import qmc

    c = np.asarray(center_log10, dtype=float)
    if n <= 0 or n & (n - 1):
        raise ValueError(f"near_optimal: Sobol points must be a power of two, got {n}")
    u = qmc.Sobol(d=c.size, scramble=True, seed=seed).random_base2(m=int(round(math.log2(n))))
    x = c + decades * (2.0 * u - 1.0)
    if lo is not None or hi is not None:
        x = np.clip(x, -np.inf if lo is None else lo, np.inf if hi is None else hi)
    return x


def local_points(center_log10, jac_ln, J_opt: float, tolerance: float, axis_scale: float, cap_decades: float,
                 n: int, seed: int, lo=None, hi=None) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The ``sobol_local`` sampler (module docstring): ``(x, t, h, V)``. ``x``: ``(n, d)`` log10
    points (clipped to ``[lo, hi]``, log10 bounds); ``t``: their principal coordinates (natural
    log, before clipping); ``h``: the half-widths per principal axis; ``V``: the axes (columns,
    in the coordinates' order, each with its largest entry positive: a canonical sign).
    ``jac_ln``: ``(m, d)`` Jacobian of the residuals with respect to the natural-log parameters."""
    from scipy.stats import qmc

    c = np.asarray(center_log10, dtype=float)
    Jr = np.asarray(jac_ln, dtype=float)
    if n <= 0 or n & (n - 1):
        raise ValueError(f"near_optimal: Sobol points must be a power of two, got {n}")
    lam, V = np.linalg.eigh(Jr.T @ Jr)
    V = V * np.where(V[np.abs(V).argmax(axis=0), range(V.shape[1])] < 0, -1.0, 1.0)
    cap = cap_decades * math.log(10.0)
    with np.errstate(divide="ignore"):
        a = np.sqrt(2.0 * tolerance * J_opt / np.maximum(lam, 0.0))
    h = np.minimum(axis_scale * a, cap)
    u = qmc.Sobol(d=c.size, scramble=True, seed=seed).random_base2(m=int(round(math.log2(n))))
    t = h * (2.0 * u - 1.0)
    x = c + (t @ V.T) / math.log(10.0)
    if lo is not None or hi is not None:
        x = np.clip(x, -np.inf if lo is None else lo, np.inf if hi is None else hi)
    return x, t, h, V


def local_edges(t_members, h, V, names, rtol: float = 0.05) -> list[str]:
    """The principal axes of a ``sobol_local`` box that some member reaches within ``rtol`` of
    its half-width (the set may go on beyond it), each named by its dominant coordinate
    (``"axis 2 (c_v)"``)."""
    t = np.atleast_2d(np.asarray(t_members, dtype=float))
    if t.size == 0:
        return []
    hit = (np.abs(t) >= (1.0 - rtol) * np.asarray(h)).any(axis=0)
    return [f"axis {i} ({names[int(np.abs(V[:, i]).argmax())]})" for i in np.nonzero(hit)[0]]


def in_set(J, J_opt: float, tolerance: float) -> np.ndarray:
    """Mask of the objectives within ``tolerance`` (relative) of the optimum's; a non-finite
    objective (a failed evaluation) is never in the set."""
    J = np.asarray(J, dtype=float)
    return np.isfinite(J) & (J <= (1.0 + tolerance) * J_opt)


def interval_members(objective, x_opt_log10: float, J_opt: float, tolerance: float, decades: float,
                     points: int, xtol: float = 1e-6) -> tuple[np.ndarray, list[str]]:
    """The ``interval`` sampler for one parameter: ``(log10 members, edges)``. Each end of the
    set is found by bisection of ``objective(10**x) - (1 + tolerance) J*`` between the optimum
    and the domain's edge (``x_opt +- decades``), to ``xtol`` in log10; an end whose objective
    stays within the limit up to the edge is the edge, and ``edges`` names it (``"lower"``,
    ``"upper"``). The members are ``points`` values evenly spaced in log10 from end to end."""
    limit = (1.0 + tolerance) * J_opt
    ends, touched = [], []
    for side, sign in (("lower", -1.0), ("upper", 1.0)):
        inside, outside = x_opt_log10, x_opt_log10 + sign * decades
        if objective(10.0**outside) <= limit:
            ends.append(outside)
            touched.append(side)
            continue
        while abs(outside - inside) > xtol:
            mid = 0.5 * (inside + outside)
            if objective(10.0**mid) <= limit:
                inside = mid
            else:
                outside = mid
        ends.append(inside)
    return np.linspace(ends[0], ends[1], points), touched


def edges(members_log10, center_log10, decades: float, names, lo=None, hi=None, rtol: float = 1e-3) -> list[str]:
    """The coordinates (``names``) in which some member lies within ``rtol x decades`` of the
    domain's edge (``center +- decades``, clipped to ``[lo, hi]``): the set may go on beyond it."""
    x = np.atleast_2d(np.asarray(members_log10, dtype=float))
    c = np.asarray(center_log10, dtype=float)
    a, b = c - decades, c + decades
    if lo is not None:
        a = np.maximum(a, lo)
    if hi is not None:
        b = np.minimum(b, hi)
    near = (np.abs(x - a) <= rtol * decades) | (np.abs(x - b) <= rtol * decades)
    return [str(n) for n, hit in zip(names, near.any(axis=0)) if hit]


def spread(values) -> list[float] | None:
    """``[lo, hi]`` of the finite numbers in ``values`` (a prediction per member); None when
    there is none (every member failed, or the prediction is not a number)."""
    xs = [float(v) for v in values if isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)]
    return [min(xs), max(xs)] if xs else None


def summary(calibration: str, coordinates, sampler: dict, points_evaluated: int, objective_optimum: float,
            member_objective, member_weights, member_sample, edges_: list, members: dict) -> dict:
    """The values of a ``near_optimal`` result (:data:`SUMMARY_KEYS`), member 0 (the optimum) first.

    ``member_weights``: one ``{coordinate: value}`` per member (the calibrated values, not
    their logs); ``member_sample``: each member's index in the sample (None for member 0);
    ``members``: ``{prediction: [value per member]}`` for the first ``m <= n`` members (those
    whose predictions were computed, ``predictions_on``; None where a member's evaluation has
    no such value, e.g. an infinite margin, never for "not computed"); ``spread`` is derived
    here, ``[lo, hi]`` per prediction over the finite values (:func:`spread`)."""
    n = len(member_objective)
    if not (len(member_weights) == len(member_sample) == n):
        raise ValueError(f"near_optimal: {n} members, but the weights and samples do not all have {n}")
    lengths = {len(v) for v in members.values()}
    if len(lengths) > 1 or (lengths and not 1 <= lengths.pop() <= n):
        raise ValueError(f"near_optimal: the predictions must be lists of one length, 1 to {n} (the first members)")
    if member_sample and member_sample[0] is not None:
        raise ValueError("near_optimal: member 0 is the optimum (carried over), not a sample point")
    return {"calibration": calibration, "coordinates": list(coordinates), "sampler": dict(sampler),
            "points_evaluated": int(points_evaluated), "n_members": n, "objective_optimum": float(objective_optimum),
            "member_objective": [float(j) for j in member_objective],
            "member_weights": [{k: float(v) for k, v in w.items()} for w in member_weights],
            "member_sample": [None if s is None else int(s) for s in member_sample],
            "edges": list(edges_), "members": {k: list(v) for k, v in members.items()},
            "spread": {k: spread(v) for k, v in members.items()}}


def from_stored(doc: dict) -> dict:
    """The values of a ``near_optimal`` result from a stored set (``data/<paper>/near_optimal.yaml``,
    :func:`summary`'s document): the same checks of the members' lengths, and ``spread``
    derived again from ``members`` rather than read (a hand-edited spread cannot pass).
    Raises ValueError (or KeyError, TypeError) for a document that is not such a set."""
    return summary(*(doc[k] for k in ("calibration", "coordinates", "sampler", "points_evaluated",
                                      "objective_optimum", "member_objective", "member_weights", "member_sample",
                                      "edges", "members")))


def units(coordinates_unit: str, predictions_unit: str) -> dict:
    """The units of the :data:`SUMMARY_KEYS` (``coordinates_unit``: what the weights are;
    ``predictions_unit``: the units of the predictions, per prediction in words)."""
    return {"calibration": "what is calibrated", "coordinates": "names of the calibrated parameters",
            "sampler": "parameters.yaml near_optimal as registered", "points_evaluated": "",
            "n_members": "", "objective_optimum": "the fit's objective at the optimum",
            "member_objective": "the fit's objective per member (member 0: the optimum)",
            "member_weights": coordinates_unit, "member_sample": "index in the sample (member 0: none)",
            "edges": "coordinates where the set reaches the domain's edge",
            "members": f"prediction per member, member 0 first ({predictions_unit})",
            "spread": f"[lo, hi] per prediction ({predictions_unit})"}
