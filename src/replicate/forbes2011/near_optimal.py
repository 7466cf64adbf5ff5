"""The near-optimal set of the Forbes & Damaren 2011 weight calibration (issue 27, item 4),
drawn by hand::

    PYTHONPATH=src .venv/bin/python -m replicate.forbes2011.near_optimal [--workers N]

It writes ``data/forbes2011/near_optimal.yaml``; the result ``forbes2011/near_optimal``
(:mod:`replicate.forbes2011.results.near_optimal`) reads it back and refuses it when stale.

The calibration (result ``calibration``) fits five log weights of the primary family
(sigma_2, sigma_4, c_p, c_v, r; sigma_1 = 1) by ``scipy.optimize.least_squares`` of
:func:`replicate.forbes2011.results.calibration.residuals`. The objective here is that fit's
own: its cost, ``0.5 x sum of squared residuals`` (``least_squares``' ``cost`` and the
calibration's ``fit_cost``), for the optimum and for every point alike, so the set's
relative tolerance is the registered one whatever the factor.

Member 0 is the optimum, carried over: the primary family's weights of parameters.yaml
('families.sets'), the numbers every design result of the DAG uses (``calibration`` designs
under ``f.weights``, :func:`replicate.forbes2011.families.design_set`); never a refit. The
sample is parameters.yaml 'near_optimal' exactly (:func:`replicate.params.near_optimal`):
scrambled Sobol points of the ``sobol_local`` sampler (:func:`replicate.core.near_optimal.local_points`:
a box in the principal axes of the Gauss-Newton Hessian of the calibration's residuals at
member 0, :func:`jacobian`), clipped to the calibration's bounds
(:data:`~replicate.forbes2011.results.calibration.BOUNDS`, natural log, converted to log10);
the first registered sampler, ``sobol`` (a +- ``domain_decades`` box in log10), is kept for the
record (it held no member besides member 0).
A point is a member when its objective is within ``tolerance`` of J*
(:func:`~replicate.core.near_optimal.in_set`); members follow member 0 in sample order.

Predictions (:data:`PREDICTIONS`) are computed on member 0 and the first ``predictions_on`` - 1
other members with the DAG's own design code (:func:`replicate.forbes2011.families.design_set`,
the calibration's optimizer settings, starts and grids); the other members get None.

The file holds the :func:`replicate.core.near_optimal.summary` document (the result's values)
and, for the record (not values of the result), ``sample_diagnostics`` (:func:`sample_diagnostics`:
how the whole sample lies above J*, members or not) and ``numerics`` (the BLAS kernel the
predictions were computed on, :func:`numerics_label`).
"""
from __future__ import annotations

import math
import time

import numpy as np

from replicate.forbes2011.results.near_optimal import (COMMAND, COORDINATES, FILE, PREDICTIONS, STALE,  # noqa: F401
                                                       member0)

__all__ = ["COORDINATES", "PREDICTIONS", "FILE", "COMMAND", "STALE", "CALIBRATION", "fit_inputs", "log_weights",
           "objective", "jacobian", "member0", "sample", "domain", "weights_of", "predictions", "draw", "dump", "main", "DIAGNOSTICS",
           "NUMERICS", "sample_diagnostics", "numerics_label"]

CALIBRATION = ("forbes2011/calibration: the five log weights of the primary family 'torque + rate noise + tip "
               "force' (sigma_1 = 1; parameters.yaml families.sets); objective 0.5 x the sum of squared "
               "calibration.residuals (relative J2 error at the five printed Table 2 controllers and 0.1 x the "
               "stationarity conditions), the cost least_squares minimizes; domain: log10 weights within "
               "+- domain_decades of member 0, clipped to calibration.BOUNDS (natural log) in log10")


def fit_inputs(P):
    """``(H, dH, J_pub)``: the calibration's channel norms at the printed controllers, their
    derivatives (the stationarity rows) and the printed J2, as
    :func:`~replicate.forbes2011.results.calibration.compute` passes them to the fit."""
    from replicate.forbes2011.results import calibration as cal

    H, dH = cal.channel_norms(P)
    return H, dH, np.array([d.J2 for d in P.table2])


def log_weights(w: dict) -> np.ndarray:
    """The calibration's 6 natural-log weights (:data:`calibration.NAMES`) of ``{coordinate: value}``;
    a weight that is not a coordinate (a channel the family does not have) at ``calibration.OFF``."""
    from replicate.forbes2011.results import calibration as cal

    return np.array([math.log(w[n]) if n in w else cal.OFF for n in cal.NAMES])


def objective(w: dict, inputs) -> float:
    """The calibration's objective at the weights ``{coordinate: value}``: 0.5 x the sum of
    squared :func:`~replicate.forbes2011.results.calibration.residuals` (least_squares' cost);
    ``inf`` when it is not finite."""
    from replicate.forbes2011.results import calibration as cal

    H, dH, J_pub = inputs
    r = cal.residuals(log_weights(w), H, dH, J_pub, cal.LAMBDA)
    J = 0.5 * float(np.sum(r ** 2))
    return J if math.isfinite(J) else math.inf


def jacobian(w: dict, inputs) -> np.ndarray:
    """The Jacobian of :func:`~replicate.forbes2011.results.calibration.residuals` with respect
    to the natural-log :data:`COORDINATES` at the weights ``w`` (the calibration's own
    ``residuals_jac``, its columns in :data:`COORDINATES` order)."""
    from replicate.forbes2011.results import calibration as cal

    H, dH, J_pub = inputs
    Jr = cal.residuals_jac(log_weights(w), H, dH, J_pub, cal.LAMBDA)
    return Jr[:, [cal.NAMES.index(n) for n in COORDINATES]]


def sample(P, spec, inputs):
    """``(x, t, h, V)``: the registered sample in log10 weights (:func:`domain`'s bounds), and
    for ``sobol_local`` its principal coordinates, half-widths and axes
    (:func:`replicate.core.near_optimal.local_points`; None for ``sobol``)."""
    from replicate.core import near_optimal as N

    c, lo, hi = domain(P, spec)
    if spec.sampler == "sobol":
        return N.sobol_points(c, spec.domain_decades, spec.points, spec.seed, lo, hi), None, None, None
    w0 = member0(P)
    return N.local_points(c, jacobian(w0, inputs), objective(w0, inputs), spec.tolerance, spec.axis_scale,
                          spec.domain_decades, spec.points, spec.seed, lo, hi)


def domain(P, spec):
    """``(center, lo, hi)`` in log10 of :data:`COORDINATES`: member 0 and the calibration's
    bounds (natural log) converted to log10."""
    from replicate.forbes2011.results import calibration as cal

    c = np.log10([member0(P)[n] for n in COORDINATES])
    lo, hi = (b / math.log(10.0) for b in cal.BOUNDS)
    return c, lo, hi


def weights_of(P, w: dict):
    """The :class:`~replicate.forbes2011.params.Weights` of a member ``{coordinate: value}``
    (the coordinates, and the primary family's fixed weights, results.near_optimal.FIXED)."""
    from replicate.forbes2011.params import Weights
    from replicate.forbes2011.results.near_optimal import FIXED

    return Weights(**FIXED, **w)


def predictions(P, w: dict, inputs) -> dict:
    """:data:`PREDICTIONS` under the member's weights: the DAG's design set
    (:func:`~replicate.forbes2011.families.design_set`, as ``calibration`` runs it) and the
    calibrated J2 at the printed controllers (``sqrt(H p)``, as ``calibration`` computes
    ``J2_at_published``)."""
    from replicate.forbes2011 import families
    from replicate.forbes2011.results import calibration as cal

    W = weights_of(P, w)
    d = families.design_set(P, W)
    H = inputs[0]
    at_pub = np.sqrt(H @ cal.weight_vector(W))
    out = {f"J2_ritz_{k + 1}": float(j) for k, j in enumerate(d["ritz_J2"])}
    out.update({"J2_third_order": float(d["third_order_J2"]), "J2_full_order": float(d["full_order_J2"]),
                "J2_h2": float(d["h2_J2"]), "h2_is_spr": bool(d["h2_is_spr"])})
    out.update({f"J2_at_published_{k + 1}": float(j) for k, j in enumerate(at_pub)})
    for k, x in enumerate(d["ritz_x"]):  # x = [h_1..h_n, a, Kp] (the table2 result's order)
        out.update({f"Kp_ritz_{k + 1}": float(x[-1]), f"a_ritz_{k + 1}": float(x[-2])})
        out.update({f"h{i + 1}_ritz_{k + 1}": float(h) for i, h in enumerate(x[:-2])})
    return out


def _predict_task(ctx, w):
    P, inputs = ctx
    t = time.perf_counter()
    try:
        return predictions(P, w, inputs), None, time.perf_counter() - t
    except Exception as exc:  # noqa: BLE001 - a failed design is a member without predictions
        return None, f"{type(exc).__name__}: {exc}", time.perf_counter() - t


def draw(P, spec, *, workers: int = 1, log=print) -> dict:
    """The near-optimal set and its predictions: the :func:`replicate.core.near_optimal.summary`
    document (module docstring)."""
    from replicate.core import near_optimal as N
    from replicate.runtime.parallel import forked_map

    if spec.sampler not in ("sobol", "sobol_local"):
        raise ValueError(f"near_optimal: forbes2011 draws a Sobol sample, parameters.yaml says {spec.sampler!r}")
    t0 = time.perf_counter()
    inputs = fit_inputs(P)
    w0 = member0(P)
    J_opt = objective(w0, inputs)
    c, lo, hi = domain(P, spec)
    x, t, h, V = sample(P, spec, inputs)
    if spec.sampler == "sobol_local":
        log("principal half-widths [decade]: " + ", ".join(
            f"{hk / math.log(10.0):.3g} ({COORDINATES[int(np.abs(V[:, k]).argmax())]})" for k, hk in enumerate(h)),
            flush=True)
    pts = [dict(zip(COORDINATES, (10.0 ** xi).tolist())) for xi in x]
    J = np.array([objective(w, inputs) for w in pts])
    mask = N.in_set(J, J_opt, spec.tolerance)
    idx = [int(i) for i in np.nonzero(mask)[0]]
    log(f"objective at {len(pts)} Sobol points in {time.perf_counter() - t0:.1f} s: J* = {J_opt:.6g}, "
        f"{len(idx)} within {spec.tolerance:g} (min J {np.nanmin(J):.6g}, {int(np.sum(~np.isfinite(J)))} "
        "non-finite)", flush=True)
    weights = [w0] + [pts[i] for i in idx]
    objs = [J_opt] + [float(J[i]) for i in idx]
    samples = [None] + idx
    logs = [np.log10([w[n] for n in COORDINATES]) for w in weights]
    if spec.sampler == "sobol":
        touched = N.edges(logs, c, spec.domain_decades, COORDINATES, lo, hi)
    else:  # an axis of the box the set reaches, and a bound a member sits on
        touched = N.local_edges(t[idx], h, V, COORDINATES) + [
            f"{n} (bound)" for k, n in enumerate(COORDINATES)
            if any(abs(x_[k] - lo) < 1e-12 or abs(x_[k] - hi) < 1e-12 for x_ in logs)]
    log(f"set: {len(weights)} members (member 0 + {len(idx)} points); edges: {touched or 'none'}", flush=True)
    on = min(spec.predictions_on, len(weights))
    t1 = time.perf_counter()
    log(f"design sets of members 0..{on - 1} ({workers} worker{'s' if workers > 1 else ''}) ...", flush=True)
    runs = forked_map(_predict_task, weights[:on], workers, (P, inputs))
    members = {k: [None] * on for k in PREDICTIONS}  # the first `on` members only: never "not computed"
    for m, (pred, err, dt) in enumerate(runs):
        if pred is None:
            log(f"  member {m}: design failed ({err})", flush=True)
            continue
        for k in PREDICTIONS:
            members[k][m] = pred[k]
        log(f"  member {m} (sample {samples[m]}, J/J* = {objs[m] / J_opt:.4f}) {dt:.1f} s: "
            f"third {pred['J2_third_order']:.6f} full {pred['J2_full_order']:.6f} ritz4 {pred['J2_ritz_4']:.6f} ritz5 {pred['J2_ritz_5']:.6f} "
            f"h2 {pred['J2_h2']:.6f} h2_is_spr {pred['h2_is_spr']}", flush=True)
    log(f"design sets in {time.perf_counter() - t1:.1f} s; total {time.perf_counter() - t0:.1f} s", flush=True)
    doc = N.summary(CALIBRATION, COORDINATES, spec.as_dict(), len(pts), J_opt, objs, weights, samples, touched,
                    members)
    return {**doc, DIAGNOSTICS: sample_diagnostics(x, J, J_opt, lo, hi), NUMERICS: numerics_label()}


#: the key of the stored file's description of the whole sample (not part of the result's summary)
DIAGNOSTICS = "sample_diagnostics"
#: the key of the stored file's numerical environment (BLAS kernel: the searches' J2 differ
#: between kernels in the last digits, so member 0 equals a built calibration bit for bit only
#: on the kernel it was computed on)
NUMERICS = "numerics"


def numerics_label() -> str:
    """This process's BLAS library, kernel, threads and NumPy SIMD features, in one line
    (:func:`replicate.io.provenance.numerics_label`)."""
    from replicate.io import provenance

    return provenance.numerics_label(provenance.numerics(), simd=True)


def sample_diagnostics(x, J, J_opt: float, lo: float, hi: float) -> dict:
    """How the sample's objectives lie above the optimum's (members or not): the smallest
    ``J / J*`` and its sample index, quantiles of ``J / J*``, and per coordinate the number of
    points clipped to the calibration's bounds."""
    r = np.asarray(J, dtype=float) / J_opt
    ok = np.isfinite(r)
    i = int(np.argmin(np.where(ok, r, np.inf)))
    q = (0.001, 0.01, 0.1, 0.5)
    return {"objective_ratio_min": float(r[i]), "objective_ratio_min_sample": i,
            "objective_ratio_min_weights": dict(zip(COORDINATES, (10.0 ** x[i]).tolist())),
            "objective_ratio_quantiles": {f"{p:g}": float(v) for p, v in zip(q, np.quantile(r[ok], q))},
            "non_finite": int(np.sum(~ok)),
            "clipped_to_lower_bound": {n: int(np.sum(x[:, k] == lo)) for k, n in enumerate(COORDINATES)},
            "clipped_to_upper_bound": {n: int(np.sum(x[:, k] == hi)) for k, n in enumerate(COORDINATES)}}


def dump(doc: dict) -> bytes:
    """The text of ``near_optimal.yaml``: a header naming the command, then ``doc``."""
    import yaml

    head = (f"# written by PYTHONPATH=src .venv/bin/python -m replicate.forbes2011.near_optimal (do not edit: the\n"
            "# result forbes2011/near_optimal refuses this file when parameters.yaml near_optimal or the primary\n"
            "# family's weights change). The near-optimal set of the weight calibration (issue 27, item 4):\n"
            "# member 0 is the optimum, carried over; members in Sobol order; members beyond predictions_on have\n"
            "# no predictions (null).\n")
    return (head + yaml.safe_dump(doc, sort_keys=False, default_flow_style=None, width=120)).encode()


def main(argv=None) -> int:  # pragma: no cover - run by hand
    import argparse

    from replicate.forbes2011.params import load
    from replicate.io.atomic import atomic_write_bytes
    from replicate.params import DATA_ROOT, load_yaml, near_optimal

    ap = argparse.ArgumentParser(prog="python -m replicate.forbes2011.near_optimal", description=__doc__.split("\n")[0])
    ap.add_argument("--workers", type=int, default=1, help="forked processes of the design sets (default 1)")
    args = ap.parse_args(argv)
    data = DATA_ROOT / "forbes2011"
    P = load(data)
    spec = near_optimal(load_yaml(data / "parameters.yaml"), data / "parameters.yaml")
    log = print
    log(f"near_optimal: {spec!r}", flush=True)
    doc = draw(P, spec, workers=args.workers, log=log)
    atomic_write_bytes(data / FILE, dump(doc))
    log(f"wrote {data / FILE}", flush=True)
    return 0


if __name__ == "__main__":  # pragma: no cover - run by hand
    raise SystemExit(main())
