"""Cheap evaluations of Damaren 2000's results for the counterfactual engine (issue 31;
:mod:`replicate.runtime.counterfactual`). Each factory ``<result>(data_dir, needs)`` returns
``evaluate(overrides) -> {summary key: value}``: the result's numbers with printed inputs
replaced (``overrides``: dotted path of ``parameters.yaml`` -> value in that file's unit),
through ``dataclasses.replace`` on the frozen parameters and the functions the result itself
uses. The modal damping zeta is held at its Table 2 calibration (refitting it per evaluation
would cost a calibration, ~1 s, each time): a changed input is read against the damping the
paper's other rows fixed.
"""
from __future__ import annotations

import functools
from dataclasses import replace

import numpy as np

from replicate.damaren2000 import model
from replicate.damaren2000.params import G_M2, Params, load
from replicate.damaren2000.results.fig5 import MU as FIG5_MU, readings_time_constant
from replicate.damaren2000.results.table2 import CHOICES, sweep
from replicate.runtime.counterfactual import LazyList, LazyValues

__all__ = ["apply", "model_result", "table2", "fig5", "ROW_PATHS", "low_mu_excess", "rate_limit"]

#: the dotted paths an override may name, and where each goes
_APPARATUS = {f"apparatus.{n}": n for n in ("J1", "J2", "J3", "k1", "k2")}
_CONTROLLER = {f"controller.{n}": n for n in ("Kd", "Lambda", "Ts", "Gamma")}
_TRAJECTORY = {f"trajectory.{n}": n for n in ("amplitude", "T")}
#: Table 2's printed inertias: table2_configurations.rows.<row>.<0|1|2> [g m^2]
ROW_PATHS = "table2_configurations.rows"


@functools.lru_cache(maxsize=65536)
def rate_limit(r: float, delay: int) -> float:
    """``model.inertia_loop_rate_limit``: the closed form without delay; with a delay the root
    of max |root| - 1 of the same polynomial (``model.inertia_loop_polynomial``) by brentq to
    1e-12, where the model bisects to 1e-10 (a test holds the two to 1e-9)."""
    if delay == 0:
        return model.inertia_loop_rate_limit(r, 0)
    from scipy.optimize import brentq

    def excess(B):
        return float(np.max(np.abs(np.roots(model.inertia_loop_polynomial(B, r, delay))))) - 1.0

    lo, hi = 1e-6, 1.0
    if not (excess(lo) < 0 <= excess(hi)):
        raise ValueError(f"no stability threshold of B in ({lo}, {hi}) for r = {r}, delay = {delay}")
    return float(brentq(excess, lo, hi, xtol=1e-12))


def low_mu_excess(rows, c, lin: str, delay: int) -> float:
    """max over ``rows`` of B0 / B_max - 1: the closed form of ``model.low_mu_lower_bound`` (B0 =
    kv Ts / (2 J1), B_max = :func:`rate_limit`); <= 0 when every row is stable down to mu = 0."""
    worst = -np.inf
    for a in rows:
        kv = c.Kd + (a.M_t if lin == "converged" else 0.0) * c.Lambda
        worst = max(worst, kv * c.Ts / (2.0 * a.J1) / rate_limit(c.Kd * c.Lambda * c.Ts / kv, delay) - 1.0)
    return float(worst)


def apply(P: Params, overrides: dict) -> Params:
    """``P`` with ``overrides`` (dotted path -> value in parameters.yaml's unit) replaced; k1 and
    k2 move every Table 2 row too (the rows share Table 1's wires)."""
    a = {v: overrides[k] for k, v in _APPARATUS.items() if k in overrides}
    c = {v: overrides[k] for k, v in _CONTROLLER.items() if k in overrides}
    t = {v: overrides[k] for k, v in _TRAJECTORY.items() if k in overrides}
    rows = list(P.table2)
    for i, r in enumerate(rows):
        upd = {n: overrides[f"{ROW_PATHS}.{i}.{j}"] * G_M2 for j, n in enumerate(("J1", "J2", "J3"))
               if f"{ROW_PATHS}.{i}.{j}" in overrides}
        upd.update({n: a[n] for n in ("k1", "k2") if n in a})
        if upd:
            rows[i] = replace(r, **upd)
    unknown = set(overrides) - set(_APPARATUS) - set(_CONTROLLER) - set(_TRAJECTORY) - {
        f"{ROW_PATHS}.{i}.{j}" for i in range(len(rows)) for j in range(3)}
    if unknown:
        raise ValueError(f"no override for {sorted(unknown)[0]!r} in damaren2000")
    return replace(P, apparatus=replace(P.apparatus, **a), controller=replace(P.controller, **c),
                   trajectory=replace(P.trajectory, **t), table2=tuple(rows))


def model_result(data_dir, needs):
    """The ``model`` result's frequencies, mu*, passive limits and rigid eigenvalues (eq. 40,
    Table 1), and two residuals of its boolean rows: ``mode2_limit_minus_mu_star`` (mode 2's
    passive limit above mu*: small rate feedback leaves mode 2 stable just above mu* while it is
    > 0) and ``nonminimum_phase_margin`` (the largest real part of G's zeros at mu* + 0.01 less
    the model result's 1e-6 w_max threshold: a right-half-plane zero just above mu* needs > 0)."""
    P0 = load(data_dir)

    def evaluate(overrides):
        P = apply(P0, overrides)
        a, c = P.apparatus, P.controller
        w = model.natural_frequencies(a)
        lim = [float(v) if np.isfinite(v) else None for v in model.mu_passive_limits(a)]
        lam = np.roots([a.M_t, c.Kd, c.Kd * c.Lambda])
        lam = lam[np.argsort(-lam.imag)]
        mu = a.mu_star
        zmax = float(np.max(model.zeros_undamped(a, mu + 0.01).real))
        return {"natural_frequencies": w.tolist(), "natural_frequencies_hz": (w / (2 * np.pi)).tolist(),
                "mu_star": mu, "mu_passive_limits": lim, "M_t": a.M_t,
                "rigid_eigenvalues": [[float(z.real), float(z.imag)] for z in lam],
                "mode2_limit_minus_mu_star": (lim[1] - mu) if lim[1] is not None else None,
                "nonminimum_phase_margin": zmax - 1e-6 * float(np.max(w))}

    return evaluate


def table2(data_dir, needs):
    """Table 2's mu* and sampled-data mu_cr of every row (``table2.sweep``, the result's own
    boundary search, at the calibrated zeta of ``needs['table2']``) and the low-mu residual of
    the literal "stable for every mu < mu_cr": ``low_mu_rate_excess_by_choice`` = max over the
    rows of B0 / B_max - 1 (``model.low_mu_lower_bound``'s closed form; <= 0: every row stable
    down to mu = 0) under each a_hat / delay choice."""
    P0 = load(data_dir)
    zeta = float(needs["table2"]["zeta_calibrated"])
    lin, delay = P0.choices.a_hat_linearization, P0.controller.delay_samples

    @functools.lru_cache(maxsize=4096)
    def row_mu_cr(a, c):  # one row's boundary (frozen dataclasses: a row not overridden is computed once)
        return sweep([a], c, zeta, lin=lin, delay=delay, intervals=False)[0][1]

    def evaluate(overrides):
        P = apply(P0, overrides)
        c = P.controller
        mu_cr = LazyList(len(P.table2), lambda i: row_mu_cr(P.table2[i], c))
        excess = LazyValues(CHOICES, lambda label: low_mu_excess(P.table2, c, *CHOICES[label]))
        return {"mu_cr": mu_cr, "mu_star": [a.mu_star for a in P.table2], "low_mu_rate_excess_by_choice": excess}

    return evaluate


def fig5(data_dir, needs):
    """Fig. 5's quasi-static adaptation time constant Kd / (Gamma_eff <rho_d''^2>) under each
    reading of the adaptation gain (``fig5.readings_time_constant``, the result's own closed form)."""
    P0 = load(data_dir)

    def evaluate(overrides):
        P = apply(P0, overrides)
        by = readings_time_constant(P.controller.Kd, P.controller.Gamma, FIG5_MU, P.trajectory)
        return {"adaptation_time_constant_by_reading": by,
                "adaptation_time_constant_quasistatic": by["Gamma as printed in eq. (41)"]}

    return evaluate
