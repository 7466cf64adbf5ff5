"""Result ``table2``: mu* and the stability boundary mu_cr for the ten inertia
configurations of Table 2 (Damaren 2000, Sec. 5, Table 2 and Fig. 7).

The experimental mu_cr was observed with the adaptive law (41) sampled at Ts with
differenced encoder rates. Here it is the boundary of the sampled-data closed loop
(:func:`replicate.damaren2000.model.sampled_pd_closed_loop`): plant under zero-order hold,
rate by differencing, eq. (41) with rho_d = 0 linearized about the converged estimate
a_hat = M_t (a PD loop with rate gain Kd + M_t Lambda). Stability is spectral radius < 1.

The paper states no structural damping. The undamped model is unstable at every mu for
nine of the ten rows once sampling is included (the second mode, 132 Hz, sits near the
141 Hz Nyquist frequency), so a modal damping ratio zeta is needed. It is *calibrated*:
one scalar fitted by least squares to the five rows with the nominal disk 3 (rows 1-5);
rows 6-10 are predictions. The sensitivity to zeta, to the linearization choice (a_hat = 0:
plain PD) and to one sample of computational delay is reported beside the result.
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from replicate.core.result import Result
from replicate.damaren2000 import model
from replicate.damaren2000.params import Apparatus, Controller, load

__all__ = ["compute", "stable_intervals", "mu_cr", "calibrate_zeta",
           "zeta_to_match", "mu_cr_local", "CALIBRATION_ROWS", "ZETA_SENSITIVITY"]

#: rows (0-based) of Table 2 used to calibrate zeta: the nominal disk 3 (J3 = 18.725 g m^2)
CALIBRATION_ROWS = (0, 1, 2, 3, 4)
ZETA_SENSITIVITY = (0.0, 0.005, 0.01, 0.02, 0.05)
MU_GRID = np.linspace(0.0, 1.0, 101)


def _sampled_margin(a: Apparatus, c: Controller, *, a_hat: float, delay: int = 0):
    """mu -> spectral radius - 1, with the (mu-independent) discretization done once."""
    Ad, Bd, _ = model.discretize(a, 0.0, c.Ts, damped=True)
    rows = model.output_rows(1.0)
    nc, co = rows["rho_nc"], rows["rho_co"]
    kp, kv = c.Kd * c.Lambda, c.Kd + a_hat * c.Lambda

    def margin(mu):
        r = np.concatenate([mu * nc + (1 - mu) * co, np.zeros(3)])
        Z = model.sampled_loop_matrix(Ad, Bd, r, kp, kv, c.Ts, delay)
        return float(np.max(np.abs(np.linalg.eigvals(Z)))) - 1.0

    return margin


def _bisect(f, lo, hi, tol=1e-5):
    """Boundary between f(lo) and f(hi) of different sign (f > 0 means unstable)."""
    flo = f(lo) > 0
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        if (f(mid) > 0) == flo:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def stable_intervals(margin, grid=MU_GRID) -> list:
    """Intervals of mu in [grid[0], grid[-1]] where ``margin(mu) < 0`` (stable), with ends
    refined by bisection to 1e-5."""
    m = np.array([margin(x) for x in grid])
    st = m < 0
    out, i = [], 0
    while i < len(grid):
        if not st[i]:
            i += 1
            continue
        j = i
        while j + 1 < len(grid) and st[j + 1]:
            j += 1
        lo = grid[0] if i == 0 else _bisect(margin, grid[i - 1], grid[i])
        hi = grid[-1] if j == len(grid) - 1 else _bisect(margin, grid[j], grid[j + 1])
        out.append([float(lo), float(hi)])
        i = j + 1
    return out


def mu_cr(intervals: list, mu_star: float):
    """Upper end of the stable interval the experiment operated in: the one containing
    mu*, else the nearest one below it (None if there is none)."""
    below = [iv for iv in intervals if iv[0] <= mu_star]
    if not below:
        return None
    return max(below, key=lambda iv: iv[0])[1]


def _unstable(intervals: list, lo=0.0, hi=1.0) -> list:
    out, x = [], lo
    for a, b in intervals:
        if a > x + 1e-9:
            out.append([x, a])
        x = b
    if x < hi - 1e-9:
        out.append([x, hi])
    return out


def mu_cr_local(margin, mu_star: float, step: float = 0.01):
    """mu_cr without mapping every interval: from mu* - 2 step, march up in ``step`` until
    unstable, then bisect. None if mu* - 2 step is unstable (use :func:`stable_intervals`)."""
    lo = max(0.0, mu_star - 2 * step)
    if margin(lo) >= 0:
        return None
    hi = lo + step
    while hi < 1.0 and margin(hi) < 0:
        lo, hi = hi, hi + step
    if hi >= 1.0:
        if margin(1.0) < 0:
            return 1.0
        hi = 1.0
    return float(_bisect(margin, lo, hi))


def _row(a: Apparatus, c: Controller, *, a_hat: float, delay: int = 0, sampled: bool = True,
         intervals: bool = True):
    if sampled:
        margin = _sampled_margin(a, c, a_hat=a_hat, delay=delay)
    else:
        margin = lambda mu: model.spectral_abscissa(  # noqa: E731
            model.pd_closed_loop(a, mu, c.Kd, c.Lambda, a_hat=a_hat, damped=True)) + 1e-9
    if not intervals:
        m = mu_cr_local(margin, a.mu_star)
        if m is not None:
            return None, m
    iv = stable_intervals(margin)
    return iv, mu_cr(iv, a.mu_star)


def sweep(rows, c: Controller, zeta: float, *, lin: str = "converged", delay: int = 0, sampled=True,
          intervals: bool = True):
    """(stable intervals, mu_cr) for every row at damping zeta; ``intervals=False`` finds
    mu_cr only (:func:`mu_cr_local`; the intervals are then None)."""
    out = []
    for a in rows:
        a = replace(a, zeta=zeta)
        out.append(_row(a, c, a_hat=a.M_t if lin == "converged" else 0.0, delay=delay, sampled=sampled,
                        intervals=intervals))
    return out


def zeta_to_match(a: Apparatus, c: Controller, mu_cr_measured: float, lin="converged", delay=0):
    """The modal damping ratio for which this one row's computed mu_cr equals the measured
    one (None when no zeta in [0.001, 0.1] does): how much damping each row would need."""
    from scipy.optimize import brentq

    def g(z):
        m = sweep([a], c, z, lin=lin, delay=delay, intervals=False)[0][1]
        return (m if m is not None else 0.0) - mu_cr_measured

    lo, hi = 0.001, 0.1
    glo, ghi = g(lo), g(hi)
    if glo * ghi > 0:
        return None
    return float(brentq(g, lo, hi, xtol=1e-3))


def calibrate_zeta(rows, c: Controller, mu_cr_measured, lin="converged", delay=0):
    """Least-squares modal damping ratio over ``CALIBRATION_ROWS`` (bounded scalar search)."""
    from scipy.optimize import minimize_scalar

    cal = [rows[i] for i in CALIBRATION_ROWS]
    meas = np.array([mu_cr_measured[i] for i in CALIBRATION_ROWS])

    def cost(z):
        got = [m for _, m in sweep(cal, c, z, lin=lin, delay=delay, intervals=False)]
        return float(np.sum((np.array([np.nan if g is None else g for g in got]) - meas) ** 2)) \
            if None not in got else 1e3

    res = minimize_scalar(cost, bounds=(0.001, 0.08), method="bounded", options={"xatol": 1e-5})
    return float(res.x), float(np.sqrt(res.fun / len(cal)))


def compute(options, data_dir) -> Result:
    from replicate.check import load_published

    P = load(data_dir)
    c = P.controller
    rows = P.table2
    pub = {e["index"]: e["value"] for e in load_published(data_dir / "published.yaml")
           if e["result"] == "table2" and e["key"] == "mu_cr"}
    measured = [pub.get(i) for i in range(len(rows))]
    zeta, rms = calibrate_zeta(rows, c, measured, lin=P.choices.a_hat_linearization, delay=c.delay_samples)
    main = sweep(rows, c, zeta, lin=P.choices.a_hat_linearization, delay=c.delay_samples)
    cont = sweep(rows, c, zeta, lin=P.choices.a_hat_linearization, sampled=False, intervals=False)
    cont0 = sweep(rows, c, 0.0, lin=P.choices.a_hat_linearization, sampled=False, intervals=False)
    pd = sweep(rows, c, zeta, lin="zero", delay=c.delay_samples, intervals=False)
    d1 = sweep(rows, c, zeta, lin=P.choices.a_hat_linearization, delay=c.delay_samples + 1, intervals=False)
    sens = {f"{z:g}": [m for _, m in sweep(rows, c, z, lin=P.choices.a_hat_linearization, delay=c.delay_samples,
                                           intervals=False)]
            for z in ZETA_SENSITIVITY}
    mu_cr_vals = [m for _, m in main]
    zeta_match = [zeta_to_match(a, c, m, lin=P.choices.a_hat_linearization, delay=c.delay_samples)
                  for a, m in zip(rows, measured)]
    pred = [i for i in range(len(rows)) if i not in CALIBRATION_ROWS]
    pred_err = [abs(mu_cr_vals[i] - measured[i]) if mu_cr_vals[i] is not None else None for i in pred]
    values = {
        "mu_star": [a.mu_star for a in rows],
        "mu_cr": mu_cr_vals,
        "mu_cr_measured": measured,
        "stable_intervals": [iv for iv, _ in main],
        "unstable_intervals": [_unstable(iv) for iv, _ in main],
        "mu_cr_continuous": [m for _, m in cont],
        "mu_cr_continuous_undamped": [m for _, m in cont0],
        "mu_passive_limit": [float(np.min(model.mu_passive_limits(a))) for a in rows],
        "mu_cr_pd": [m for _, m in pd],
        "mu_cr_delay1": [m for _, m in d1],
        "mu_cr_zeta_sensitivity": sens,
        "zeta_calibrated": zeta,
        "zeta_row_match": zeta_match,
        "zeta_calibration_rms": rms,
        "calibration_rows": [i + 1 for i in CALIBRATION_ROWS],
        "prediction_rows": [i + 1 for i in pred],
        "prediction_abs_error": pred_err,
        "mu_star_le_mu_cr": all(m is not None and a.mu_star <= m + 1e-9 for a, m in zip(rows, mu_cr_vals)),
        "J_g_m2": [[a.J1 * 1e3, a.J2 * 1e3, a.J3 * 1e3] for a in rows],
    }
    units = {
        "mu_star": "", "mu_cr": "(null: no stable interval at or below mu*)",
        "mu_cr_measured": "Table 2 as printed (the calibration input, from published.yaml)",
        "stable_intervals": "[[mu_lo, mu_hi], ...] per row, mu in [0, 1]",
        "unstable_intervals": "[[mu_lo, mu_hi], ...] per row, mu in [0, 1]",
        "mu_cr_continuous": "", "mu_cr_continuous_undamped": "", "mu_passive_limit": "",
        "mu_cr_pd": "", "mu_cr_delay1": "", "mu_cr_zeta_sensitivity": "{zeta: [mu_cr per row]}",
        "zeta_calibrated": "", "zeta_calibration_rms": "",
        "zeta_row_match": "zeta that reproduces each row alone (null: none in [0.001, 0.1])", "calibration_rows": "1-based",
        "prediction_rows": "1-based", "prediction_abs_error": "", "mu_star_le_mu_cr": "",
        "J_g_m2": "g m^2",
    }
    prov = {"method": "sampled-data spectral radius, grid of 101 mu + bisection to 1e-5",
            "calibration": f"zeta fitted to Table 2 rows {[i + 1 for i in CALIBRATION_ROWS]} (bounded Brent)"}
    return Result(values=values, units=units, provenance=prov)

