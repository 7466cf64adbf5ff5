"""The H2 weight fit that uses everything Forbes 2012 prints about its controllers (issue 13).

Not part of the DAG (an SDP inside every evaluation); run by hand::

    PYTHONPATH=src .venv/bin/python -m replicate.forbes2012.weight_fit [tau|tau_over_J_theta ...]

It writes ``data/forbes2012/weight_fit.yaml`` (per input scaling: the fitted weights, the
objective, every target's residual and the spread of each prediction over the evaluated
weights whose objective is within ``SPREAD_TOLERANCE`` of the optimum: the points the search
happened to visit, kept as a record; the rows use the registered near-optimal set of
:mod:`replicate.forbes2012.near_optimal` instead, issue 27 item 4); the weights are then
copied by hand into ``parameters.yaml`` and ``tests/forbes2012/test_weight_fit.py`` checks
that they are still a local optimum of :func:`objective`.

The family is the one of :func:`replicate.forbes2012.design.h2_generalized_plant`:
``(sigma_d, q_p, q_v)``, searched in log coordinates (Nelder-Mead from several starts).

Fitted (``FIT_TARGETS``, kind ``calibrated`` in published.yaml): the four H2 margins on g1*,
the gain peaks of g2* and g2 near 19.6 and 66.0 rad/s, the phase dips of g2* (below -135 deg)
and g2 (-65 deg), the roll-off of g2 above omega_c (|g2(j 10 omega_c)| <= |g2(0)| / 2), and the
hybrid phase margin on g1 (64.3 deg at 8.1 rad/s).
Predicted (never in the objective): the hybrid margins on g1* (86.9 deg at 8.16 rad/s,
infinite gain margin), the hybrid gain margin on g1 (14.3 dB at 66.0 rad/s), the tracking
numbers of Table I, SPR, the DC-gain and omega_o claims.
The criterion and the targets were committed together with this fitting code (c58c3a6), before
the fit's stored results (weight_fit.yaml, e4913b3); git cannot show that they preceded the code,
so data/forbes2012/criteria.yaml records them as not fixed first (input_scaling).
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np

__all__ = ["FIT_TARGETS", "SCALINGS", "SPREAD_TOLERANCE", "params_for_scaling", "features", "residuals",
           "objective", "fit", "START"]

# name: (printed value, kind, scale). kind "lin": (x - v) / scale; "log": log(x / v) / scale;
# "le": max(0, x - v) / scale (a one-sided printed bound). A feature the design does not have
# (no peak in the band, a failed design) costs MISSING.
FIT_TARGETS = {
    "h2_g1star_gm_db": (5.1, "lin", 0.5),
    "h2_g1star_gm_freq": (25.0, "log", 0.02),
    "h2_g1star_pm_deg": (49.6, "lin", 2.0),
    "h2_g1star_pm_freq": (131.0, "log", 0.02),
    "h2_controller_peak_mode1_freq": (19.6, "log", 0.05),
    "h2_controller_peak_mode2_freq": (66.0, "log", 0.05),
    "h2_controller_min_phase_deg": (-135.0, "le", 10.0),
    "hybrid_controller_peak_mode1_freq": (19.6, "log", 0.05),
    "hybrid_controller_peak_mode2_freq": (66.0, "log", 0.05),
    "hybrid_controller_min_phase_deg": (-65.0, "lin", 5.0),
    "hybrid_rolloff": (0.5, "le", 0.1),
    "hybrid_g1_pm_deg": (64.3, "lin", 2.0),
    "hybrid_g1_pm_freq": (8.1, "log", 0.02),
}
# the hybrid gain margin on g1 (14.3 dB at 66.0 rad/s) is left out of the fit as well: the weight
# sweep of the margins result shows that no weight in the family moves the smallest gain margin
# off mode 1 (claim hybrid_gm_infinite_g1star), so as a target it would only distort the fit
PREDICTIONS = ("hybrid_g1star_pm_deg", "hybrid_g1star_pm_freq", "hybrid_g1star_gm_db", "hybrid_g1_gm_db",
               "hybrid_g1_gm_freq", "hybrid_J_relative")
MISSING = 5.0
SPREAD_TOLERANCE = 0.10  # relative: evaluated weights with objective <= (1 + 0.10) x the optimum
SCALINGS = ("tau", "tau_over_J_theta")
# first start of the search, for every scaling: the earlier fit to the four H2 margins alone
# (calibration.fit_h2_weights); fixed here so that a rerun reproduces weight_fit.yaml
START = (1.64045681, 1409.93885, 0.00205092163)
GRID = np.logspace(-1, 3.5, 6001)


def params_for_scaling(P, scaling):
    """``P`` under the input scaling ``u = tau`` (``"tau"``) or ``u = tau / J_theta``
    (``"tau_over_J_theta"``): input lever and the hub damping calibrated to omega_c for it."""
    return P.for_scaling(scaling)


def _db(x):
    return float(20 * np.log10(x))


def features(P, pl, weights) -> dict:
    """Every fitted feature and prediction for H2 weights ``(sigma_d, q_p, q_v)`` on plants ``pl``,
    and ``margin_grid_warnings``: the MarginGridWarning messages of the margin searches (a
    crossing outside ``GRID``, not in the features; ``'loop: message'``).
    Raises ComputeError when the H2 synthesis or the hybrid SDP fails."""
    import warnings

    from replicate.core.margins import MarginGridWarning, margins_dense
    from replicate.forbes2012 import design as D
    from replicate.forbes2012.hybrid_design import design_hybrid
    from replicate.forbes2012.results.margins import controller_shape, loop_response
    from replicate.forbes2012.model import freqresp

    from replicate.params import ParameterError

    sd, qp, qv = (float(x) for x in weights)
    if not (np.isfinite([sd, qp, qv]).all() and sd > 0 and qp >= 0 and qv >= 0):
        raise ParameterError(f"weight_fit: weights (sigma_d, q_p, q_v) must be finite, sigma_d > 0, q >= 0; "
                             f"got {weights}")
    Pw = replace(P, h2=replace(P.h2, sigma_d=sd, q_p=qp, q_v=qv))
    syn = design_hybrid(Pw, pl)
    g2s, des, L = syn.g2star, syn.design, syn.L
    g2 = D.controller_ss(g2s, des.C)
    f, grid_notes = {}, []
    for name, (p, c) in {"h2_g1star": (pl.g1star, g2s), "hybrid_g1": (pl.g1, g2),
                         "hybrid_g1star": (pl.g1star, g2)}.items():
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", MarginGridWarning)  # recorded from m["outside_grid"]
            m = margins_dense(loop_response(p, c), GRID)
        grid_notes.extend(f"{name}: {msg}" for msg in m["outside_grid"])
        f[f"{name}_gm_db"] = None if m["gm_db"] is None else abs(m["gm_db"])
        f[f"{name}_gm_freq"] = m["gm_freq"]
        f[f"{name}_pm_deg"] = m["pm_deg"]
        f[f"{name}_pm_freq"] = m["pm_freq"]
    shape = controller_shape(g2s, g2)
    f.update({k: v for k, v in shape.items() if k.endswith("_freq")})
    wph = np.linspace(10.0, 30.0, 401)
    f["h2_controller_min_phase_deg"] = float(np.degrees(np.angle(freqresp(g2s, wph))).min())
    f["hybrid_controller_min_phase_deg"] = float(np.degrees(np.angle(freqresp(g2, wph))).min())
    g = np.abs(freqresp(g2, [0.0, 10 * P.hybrid.omega_c]))
    f["hybrid_rolloff"] = float(g[1] / g[0])
    f["hybrid_J_relative"] = des.J / D.objective(np.zeros(g2s.n_states), g2s.C, L)
    f["margin_grid_warnings"] = grid_notes
    return f


def residuals(f) -> dict:
    """Scaled residual of each fit target (``MISSING`` when the feature is absent)."""
    r = {}
    for k, (v, kind, s) in FIT_TARGETS.items():
        if k not in f:
            raise KeyError(f"weight_fit: fit target '{k}' is not a feature (features: {', '.join(sorted(f))})")
        x = f[k]
        if x is None:
            r[k] = MISSING
        elif kind == "lin":
            r[k] = (x - v) / s
        elif kind == "log":
            r[k] = float(np.log(x / v)) / s
        else:
            r[k] = max(0.0, x - v) / s
    return r


def objective(P, pl, weights, cache=None) -> float:
    """Sum of squared scaled residuals; a failed design costs ``MISSING^2`` per target."""
    from replicate.runtime.result import ComputeError

    w = np.asarray(weights, dtype=float)
    if not (np.isfinite(w).all() and w[0] > 0 and (w[1:] >= 0).all()):
        from replicate.params import ParameterError

        raise ParameterError(f"weight_fit: weights (sigma_d, q_p, q_v) must be finite, sigma_d > 0, q >= 0; got {weights}")
    try:
        f = features(P, pl, weights)
    except (ComputeError, np.linalg.LinAlgError):
        return MISSING**2 * len(FIT_TARGETS)
    if cache is not None:
        cache.append((list(map(float, weights)), f))
    return float(sum(x * x for x in residuals(f).values()))


def fit(P, scaling, starts=None, maxiter=120):
    """Nelder-Mead in log weights from ``starts``; returns a plain dict for weight_fit.yaml."""
    from scipy.optimize import minimize

    from replicate.forbes2012 import design as D

    Ps = params_for_scaling(P, scaling)
    pl = D.plants(Ps)
    w0 = np.array(START)
    starts = starts or [w0, w0 * [1.0, 0.01, 100.0], w0 * [0.1, 0.1, 1000.0], np.array([1.0, 100.0, 10.0])]
    seen = []
    best = None
    for x0 in starts:
        r = minimize(lambda p: objective(Ps, pl, np.exp(p), seen), np.log(x0), method="Nelder-Mead",
                     options={"maxiter": maxiter, "xatol": 1e-3, "fatol": 1e-4})
        if best is None or r.fun < best.fun:
            best = r
    w = np.exp(best.x)
    f = features(Ps, pl, w)
    res = residuals(f)
    J = float(sum(x * x for x in res.values()))
    near = [ff for ww, ff in seen if sum(x * x for x in residuals(ff).values()) <= (1 + SPREAD_TOLERANCE) * J]
    spread = {k: [min(ff[k] for ff in near if ff.get(k) is not None),
                  max(ff[k] for ff in near if ff.get(k) is not None)]
              for k in PREDICTIONS if any(ff.get(k) is not None for ff in near)}
    return {"scaling": scaling, "sigma_d": float(w[0]), "q_p": float(w[1]), "q_v": float(w[2]),
            "objective": J, "evaluations": len(seen), "near_optimum_points": len(near),
            "residuals": {k: float(v) for k, v in res.items()},
            "features": {k: (None if v is None else float(v)) for k, v in f.items()
                         if k != "margin_grid_warnings"},
            "margin_grid_warnings": f["margin_grid_warnings"],
            "prediction_spread": spread}


if __name__ == "__main__":  # pragma: no cover - run by hand
    import sys

    import yaml

    from replicate.forbes2012.params import load
    from replicate.params import DATA_ROOT

    P = load(DATA_ROOT / "forbes2012")
    path = DATA_ROOT / "forbes2012" / "weight_fit.yaml"
    out = yaml.safe_load(path.read_text()) if path.is_file() else {}
    for sc in sys.argv[1:] or SCALINGS:  # one scaling per run is fine: the file keeps the others
        out[sc] = fit(P, sc)
        print(sc, out[sc]["objective"], out[sc]["sigma_d"], out[sc]["q_p"], out[sc]["q_v"], flush=True)
    from replicate.io.atomic import atomic_write_bytes

    text = ("# written by PYTHONPATH=src .venv/bin/python -m replicate.forbes2012.weight_fit (one scaling per run; "
            "objective:\n# FIT_TARGETS there, sum of squared scaled residuals). Copied into parameters.yaml: "
            "h2 (primary) and scaling.other_*.\n" + yaml.safe_dump({k: out[k] for k in SCALINGS if k in out},
                                                                   sort_keys=False))
    atomic_write_bytes(path, text.encode())
    print("wrote", path)
