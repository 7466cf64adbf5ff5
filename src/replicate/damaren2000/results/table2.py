"""Result ``table2``: mu* and the stability boundary mu_cr for the ten inertia
configurations of Table 2 (Damaren 2000, Sec. 5, Table 2 and Fig. 7).

The experimental mu_cr was observed with the adaptive law (41) sampled at Ts with
differenced encoder rates. Here it is the boundary of the sampled-data closed loop
(:func:`replicate.damaren2000.model.sampled_pd_closed_loop`): plant under zero-order hold,
rate by differencing, eq. (41) with rho_d = 0 linearized about the converged estimate
a_hat = M_t (a PD loop with rate gain Kd + M_t Lambda). Stability is spectral radius < 1.

The paper states no structural damping. Damping is needed because of mode 1: undamped, the
boundary sits exactly at the passivity limit of the first mode (eq. 21 to first order),
below the measured mu_cr of rows 2-5 (``mu_cr_undamped_delay1`` against
``mu_cr_measured``); damping moves it up. Undamped with zero delay the loop is also
unstable at every mu in nine rows, but that is a knife-edge of the zero-delay choice: the
132 Hz second mode, next to the 141 Hz Nyquist frequency, with spectral radius exceeding 1
by less than 1e-3 (``undamped_radius_excess``), removed by damping ratios below 1e-3
(``zeta_removing_undamped_instability``) and absent with one sample of delay
(``undamped_radius_excess_delay1``). A modal damping ratio zeta is therefore *calibrated*:
one scalar fitted by least squares to the five rows with the nominal disk 3 (rows 1-5);
rows 6-10 are predictions. It is refitted under each combination of the open choices
(a_hat linearization, delay samples), with the statuses of the Table 2 rows under each
(``zeta_by_choice``, ``mu_cr_by_choice``, ``status_by_choice``); the lower end of the stable
interval that contains mu* is ``mu_cr_lower`` (null when stable down to mu = 0).
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from replicate.core.lti import spectral_abscissa
from replicate.runtime.result import Result
from replicate.damaren2000 import agreement, cross_validation, model
from replicate.damaren2000.params import Apparatus, ControlLaw, load

__all__ = ["compute", "stable_intervals", "mu_cr", "mu_cr_lower", "calibrate_zeta", "calibration_cost",
           "tolerance_from_residuals",
           "undamped_knife_edge", "zeta_to_match", "mu_cr_local", "CALIBRATION_ROWS", "ZETA_SENSITIVITY",
           "CHOICES", "KNIFE_EDGE_MU", "CURRENT_LOOP_HZ", "LOW_MU_AGREEMENT", "low_mu_closed_form"]

#: rows (0-based) of Table 2 used to calibrate zeta: the nominal disk 3 (J3 = 18.725 g m^2)
CALIBRATION_ROWS = (0, 1, 2, 3, 4)
ZETA_SENSITIVITY = (0.0, 0.005, 0.01, 0.02, 0.05)
MU_GRID = np.linspace(0.0, 1.0, 101)
#: the combinations of the open choices of parameters.yaml: label -> (a_hat linearization, delay samples)
CHOICES = {"converged_delay0": ("converged", 0), "converged_delay1": ("converged", 1),
           "zero_delay0": ("zero", 0), "zero_delay1": ("zero", 1)}
#: where the undamped loop is probed, as a fraction of mu*: just below the boundary the
#: experiment approached, above row 1's low-mu instability of the collocated rate loop
KNIFE_EDGE_MU = 0.95
#: Sec. 5: "a high gain PI current loop which has a bandwidth of 500 Hz" (sensitivity only)
CURRENT_LOOP_HZ = 500.0
#: the closed-form low-mu lower end agrees with the sampled model's when both are null or
#: they differ by at most this (fixed before either was computed: the closed form neglects the
#: springs against J1 w^2 at the loop's frequency and the small motion of theta3)
LOW_MU_AGREEMENT = 0.05


def low_mu_closed_form(rows, c: ControlLaw, lin: str, delay: int) -> tuple[list, list]:
    """(rate gain kv, closed-form lower end of the stable mu interval) per row for one
    choice: kv = Kd + a_hat Lambda with a_hat = M_t ('converged') or 0 ('zero'), the lower
    end from :func:`replicate.damaren2000.model.low_mu_lower_bound` (None: stable down to 0)."""
    kv = [c.Kd + (a.M_t if lin == "converged" else 0.0) * c.Lambda for a in rows]
    return kv, [model.low_mu_lower_bound(a.J1, c.Kd * c.Lambda, k, c.Ts, delay) for a, k in zip(rows, kv)]


def _lower_agrees(cf, computed) -> bool:
    if cf is None or computed is None:
        return cf is None and computed is None
    return abs(cf - computed) <= LOW_MU_AGREEMENT


def _sampled_margin(a: Apparatus, c: ControlLaw, *, a_hat: float, delay: int = 0,
                    current_loop_hz: float | None = None):
    """mu -> spectral radius - 1, with the (mu-independent) discretization done once."""
    Ad, Bd, _ = model.discretize(a, 0.0, c.Ts, damped=True, current_loop_hz=current_loop_hz)
    rows = model.output_rows(1.0)
    nc, co = rows["rho_nc"], rows["rho_co"]
    kp, kv = c.Kd * c.Lambda, c.Kd + a_hat * c.Lambda

    pad = np.zeros(Ad.shape[0] - 3)

    def loop(mu):
        return model.sampled_loop_matrix(Ad, Bd, np.concatenate([mu * nc + (1 - mu) * co, pad]), kp, kv, c.Ts, delay)

    def margin(mu):
        return float(np.max(np.abs(np.linalg.eigvals(loop(mu))))) - 1.0

    def many(mus):  # the same for a grid, in one stacked eigenvalue call
        return np.max(np.abs(np.linalg.eigvals(np.stack([loop(mu) for mu in mus]))), axis=1) - 1.0

    margin.many = many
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
    refined by bisection to 1e-5. A ``margin.many(grid)`` (vectorized) is used when present."""
    many = getattr(margin, "many", None)
    m = np.asarray(many(grid)) if many is not None else np.array([margin(x) for x in grid])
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
    iv = _interval_of(intervals, mu_star)
    return None if iv is None else iv[1]


def _interval_of(intervals: list, mu_star: float):
    below = [iv for iv in intervals if iv[0] <= mu_star]
    return max(below, key=lambda iv: iv[0]) if below else None


def mu_cr_lower(intervals: list, mu_star: float):
    """Lower end of the stable interval that :func:`mu_cr` reads (the one containing mu*,
    else the nearest below): None when that interval reaches down to mu = 0, or when there
    is no such interval (then mu_cr is None too)."""
    iv = _interval_of(intervals, mu_star)
    return None if iv is None or iv[0] <= 0.0 else iv[0]


def tolerance_from_residuals(residuals, n_fitted: int = 1, resolution: float = 1e-3):
    """The mu_cr tolerance rule: twice the residual standard deviation of the calibration
    fit, s = sqrt(sum r_i^2 / (n - n_fitted)), rounded up to the printed resolution.
    Returns (s, tolerance)."""
    r = np.asarray(residuals, dtype=float)
    sd = float(np.sqrt(np.sum(r ** 2) / (r.size - n_fitted)))
    return sd, float(np.ceil(round(2 * sd / resolution, 6)) * resolution)


def undamped_knife_edge(a: Apparatus, c: ControlLaw, *, a_hat: float, fraction: float = KNIFE_EDGE_MU):
    """The undamped sampled loop at mu = fraction mu*: (spectral radius - 1 with zero delay,
    frequency of that eigenvalue [Hz], the smallest zeta that makes it stable (0 when it
    is), spectral radius - 1 with one sample of delay)."""
    from scipy.optimize import brentq

    mu = fraction * a.mu_star

    def excess(z, delay=0):
        return _sampled_margin(replace(a, zeta=z), c, a_hat=a_hat, delay=delay)(mu)

    Ad, Bd, _ = model.discretize(replace(a, zeta=0.0), 0.0, c.Ts, damped=True)
    r = np.concatenate([model.output_rows(mu)["rho_mu"], np.zeros(3)])
    ev = np.linalg.eigvals(model.sampled_loop_matrix(Ad, Bd, r, c.Kd * c.Lambda, c.Kd + a_hat * c.Lambda, c.Ts))
    k = int(np.argmax(np.abs(ev)))
    hz = float(abs(np.angle(ev[k])) / (2 * np.pi * c.Ts))
    e0 = excess(0.0)
    z_min = float(brentq(excess, 0.0, 0.01, xtol=1e-8)) if e0 > 0 else 0.0
    return float(e0), hz, z_min, float(excess(0.0, delay=1))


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


def _row(a: Apparatus, c: ControlLaw, *, a_hat: float, delay: int = 0, sampled: bool = True,
         intervals: bool = True, current_loop_hz: float | None = None):
    if sampled:
        margin = _sampled_margin(a, c, a_hat=a_hat, delay=delay, current_loop_hz=current_loop_hz)
    else:
        margin = lambda mu: spectral_abscissa(  # noqa: E731
            model.pd_closed_loop(a, mu, c.Kd, c.Lambda, a_hat=a_hat, damped=True)) + 1e-9
    if not intervals:
        m = mu_cr_local(margin, a.mu_star)
        if m is not None:
            return None, m
    iv = stable_intervals(margin)
    return iv, mu_cr(iv, a.mu_star)


def sweep(rows, c: ControlLaw, zeta: float, *, lin: str = "converged", delay: int = 0, sampled=True,
          intervals: bool = True, current_loop_hz: float | None = None):
    """(stable intervals, mu_cr) for every row at damping zeta; ``intervals=False`` finds
    mu_cr only (:func:`mu_cr_local`; the intervals are then None). ``current_loop_hz``: a
    first-order torque loop of that bandwidth (:func:`model.discretize`)."""
    out = []
    for a in rows:
        a = replace(a, zeta=zeta)
        out.append(_row(a, c, a_hat=a.M_t if lin == "converged" else 0.0, delay=delay, sampled=sampled,
                        intervals=intervals, current_loop_hz=current_loop_hz))
    return out


def zeta_to_match(a: Apparatus, c: ControlLaw, mu_cr_measured: float, lin="converged", delay=0):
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


def calibration_cost(rows, c: ControlLaw, mu_cr_measured, lin="converged", delay=0, cal_rows=CALIBRATION_ROWS):
    """zeta -> the sum over ``cal_rows`` (default ``CALIBRATION_ROWS``) of (mu_cr computed -
    mu_cr measured)^2, 1e3 when a row has no mu_cr: the objective of :func:`calibrate_zeta`
    (and of the result ``near_optimal``, the near-optimal set of this fit)."""
    cal = [rows[i] for i in cal_rows]
    meas = np.array([mu_cr_measured[i] for i in cal_rows])

    def cost(z):
        got = [m for _, m in sweep(cal, c, z, lin=lin, delay=delay, intervals=False)]
        return float(np.sum((np.array([np.nan if g is None else g for g in got]) - meas) ** 2)) \
            if None not in got else 1e3

    return cost


def calibrate_zeta(rows, c: ControlLaw, mu_cr_measured, lin="converged", delay=0, cal_rows=CALIBRATION_ROWS):
    """Least-squares modal damping ratio over ``cal_rows`` (default ``CALIBRATION_ROWS``; bounded
    scalar search of :func:`calibration_cost`); returns (zeta, rms residual)."""
    from scipy.optimize import minimize_scalar

    cost = calibration_cost(rows, c, mu_cr_measured, lin=lin, delay=delay, cal_rows=cal_rows)
    res = minimize_scalar(cost, bounds=(0.001, 0.08), method="bounded", options={"xatol": 1e-5})
    return float(res.x), float(np.sqrt(res.fun / len(cal_rows)))


def _status(e: dict, value) -> str:
    """'reproduced' or 'outside tolerance' of one published mu_cr entry (its deviation text
    belongs to the chosen configuration, so it is not used here)."""
    from replicate.check import check_entry, plain

    return "reproduced" if check_entry({**plain(e), "deviation": ""}, value)["status"] == "reproduced" \
        else "outside tolerance"


def compute(options, data_dir) -> Result:
    """mu* and the sampled-data stability boundary mu_cr of the ten Table 2 rows,
    with the damping ratio zeta calibrated on rows 1-5 (module docstring).

    Parameters
    ----------
    options : dict
        Unused (the result has no options).
    data_dir : Path
        ``data/damaren2000/``: ``parameters.yaml`` (Table 2 inertias, controller, the open
        choices) and ``published.yaml`` (the printed mu_cr, the calibration input).

    Returns
    -------
    Result
        mu* and mu_cr per row (computed, measured, under each open choice and each zeta),
        the stable intervals, the calibrated zeta and its residuals, the undamped and
        zero-delay diagnostics.
    """
    from replicate.check import load_published

    P = load(data_dir)
    c = P.controller
    rows = P.table2
    entries = {e["index"]: e for e in load_published(data_dir / "published.yaml")
               if e["result"] == "table2" and e["key"] == "mu_cr"}
    measured = [entries[i]["value"] if i in entries else None for i in range(len(rows))]
    lin0, delay0 = P.choices.a_hat_linearization, c.delay_samples
    chosen = next(k for k, v in CHOICES.items() if v == (lin0, delay0))
    by_choice = {}
    for label, (lin, delay) in CHOICES.items():
        z, rms = calibrate_zeta(rows, c, measured, lin=lin, delay=delay)
        by_choice[label] = (z, rms, sweep(rows, c, z, lin=lin, delay=delay))
    zeta, rms, main = by_choice[chosen]
    cont = sweep(rows, c, zeta, lin=lin0, sampled=False, intervals=False)
    cont0 = sweep(rows, c, 0.0, lin=lin0, sampled=False, intervals=False)
    pd = sweep(rows, c, zeta, lin="zero", delay=delay0, intervals=False)
    d1 = sweep(rows, c, zeta, lin=lin0, delay=delay0 + 1, intervals=False)
    und1 = sweep(rows, c, 0.0, lin=lin0, delay=delay0 + 1, intervals=False)
    cur = sweep(rows, c, zeta, lin=lin0, delay=delay0, current_loop_hz=CURRENT_LOOP_HZ)
    sens = {f"{z:g}": [m for _, m in sweep(rows, c, z, lin=lin0, delay=delay0, intervals=False)]
            for z in ZETA_SENSITIVITY}
    mu_cr_vals = [m for _, m in main]
    zeta_match = [zeta_to_match(a, c, m, lin=lin0, delay=delay0) for a, m in zip(rows, measured)]
    pred = [i for i in range(len(rows)) if i not in CALIBRATION_ROWS]
    pred_err = [abs(mu_cr_vals[i] - measured[i]) if mu_cr_vals[i] is not None else None for i in pred]
    resid = [mu_cr_vals[i] - measured[i] for i in CALIBRATION_ROWS]
    resid_sd, tol_in_sample = tolerance_from_residuals(resid)
    knife = [undamped_knife_edge(a, c, a_hat=a.M_t if lin0 == "converged" else 0.0) for a in rows]
    mu_cr_by = {k: [m for _, m in res] for k, (_, _, res) in by_choice.items()}
    lower_by = {k: [mu_cr_lower(iv, a.mu_star) for (iv, _), a in zip(res, rows)]
                for k, (_, _, res) in by_choice.items()}
    status_by = {k: [_status(entries[i], m) for i, m in enumerate(v)] for k, v in mu_cr_by.items()}
    closed = {k: low_mu_closed_form(rows, c, lin, delay) for k, (lin, delay) in CHOICES.items()}
    unstable_below = {k: [i + 1 for i, x in enumerate(v) if x is not None] for k, v in lower_by.items()}
    loo = cross_validation.leave_one_out_errors(
        CALIBRATION_ROWS, lambda cal: calibrate_zeta(rows, c, measured, lin=lin0, delay=delay0, cal_rows=cal)[0],
        lambda i, z: (lambda m: None if m is None else m - measured[i])(
            sweep([rows[i]], c, z, lin=lin0, delay=delay0, intervals=False)[0][1]))
    loo_rms, loo_tol = cross_validation.tolerance(loo)
    printed_star = {e["index"]: e["value"] for e in load_published(data_dir / "published.yaml")
                    if e["result"] == "table2" and e["key"] == "mu_star"}
    mu_star_printed = [printed_star.get(i) for i in range(len(rows))]
    agree = P.choices.agreement_quite_good
    values = {
        "mu_star": [a.mu_star for a in rows],
        "mu_cr": mu_cr_vals,
        "mu_cr_lower": lower_by[chosen],
        "mu_cr_measured": measured,
        "stable_intervals": [iv for iv, _ in main],
        "unstable_intervals": [_unstable(iv) for iv, _ in main],
        "choice_chosen": chosen,
        "zeta_by_choice": {k: z for k, (z, _, _) in by_choice.items()},
        "zeta_calibration_rms_by_choice": {k: r for k, (_, r, _) in by_choice.items()},
        "mu_cr_by_choice": mu_cr_by,
        "mu_cr_lower_by_choice": lower_by,
        "stable_intervals_by_choice": {k: [iv for iv, _ in res] for k, (_, _, res) in by_choice.items()},
        "status_by_choice": status_by,
        "status_changed_rows_by_choice": {k: [i + 1 for i, (x, y) in enumerate(zip(v, status_by[chosen])) if x != y]
                                          for k, v in status_by.items()},
        "mu_star_le_mu_cr_by_choice": {k: all(m is not None and a.mu_star <= m + 1e-9 for a, m in zip(rows, v))
                                       for k, v in mu_cr_by.items()},
        # flat copies of the per-choice row-1 lower ends (published.yaml indexes lists only)
        **{f"mu_cr_lower_{k}": v for k, v in lower_by.items() if k != chosen},
        "mu_cr_continuous": [m for _, m in cont],
        "mu_cr_continuous_undamped": [m for _, m in cont0],
        "mu_cr_undamped_delay1": [m for _, m in und1],
        "mu_passive_limit": [float(np.min(model.mu_passive_limits(a))) for a in rows],
        "undamped_radius_excess": [k[0] for k in knife],
        "undamped_unstable_hz": [k[1] for k in knife],
        "zeta_removing_undamped_instability": [k[2] for k in knife],
        "undamped_radius_excess_delay1": [k[3] for k in knife],
        "undamped_unstable_every_mu_rows": [i + 1 for i, m in enumerate(sens["0"]) if m is None],
        "mu_cr_current_loop": [m for _, m in cur],
        "mu_cr_lower_current_loop": [mu_cr_lower(iv, a.mu_star) for (iv, _), a in zip(cur, rows)],
        "mu_cr_pd": [m for _, m in pd],
        "mu_cr_delay1": [m for _, m in d1],
        "mu_cr_zeta_sensitivity": sens,
        "zeta_calibrated": zeta,
        "zeta_row_match": zeta_match,
        "zeta_calibration_rms": rms,
        "mu_cr_calibration_residuals": resid,
        "mu_cr_residual_sd": resid_sd,
        "mu_cr_tolerance_in_sample": tol_in_sample,
        "mu_cr_loo_errors": loo,
        "mu_cr_loo_rms": loo_rms,
        "mu_cr_tolerance": loo_tol,
        "stable_below_mu_cr_by_choice": {k: not v for k, v in unstable_below.items()},
        "unstable_below_mu_cr_rows_by_choice": unstable_below,
        **{f"stable_below_mu_cr_every_row_{k}": not v for k, v in unstable_below.items()},
        "low_mu_rate_gain_by_choice": {k: kv for k, (kv, _) in closed.items()},
        "mu_lower_closed_form_by_choice": {k: lo for k, (_, lo) in closed.items()},
        "low_mu_closed_form_agrees": [all(_lower_agrees(closed[k][1][i], lower_by[k][i]) for k in CHOICES)
                                      for i in range(len(rows))],
        "agreement_threshold": agree,
        "agreement_gap_printed": agreement.gaps(mu_star_printed, measured),
        "agreement_quite_good_printed": agreement.quite_good(mu_star_printed, measured, agree),
        "agreement_gap_model": agreement.gaps([a.mu_star for a in rows], mu_cr_vals),
        "agreement_quite_good_model": agreement.quite_good([a.mu_star for a in rows], mu_cr_vals, agree),
        "calibration_rows": [i + 1 for i in CALIBRATION_ROWS],
        "prediction_rows": [i + 1 for i in pred],
        "prediction_abs_error": pred_err,
        "mu_star_le_mu_cr": all(m is not None and a.mu_star <= m + 1e-9 for a, m in zip(rows, mu_cr_vals)),
        "mu_star_le_mu_cr_measured": all(round(a.mu_star, 3) <= m for a, m in zip(rows, measured)),
        "passivity_gap_worst_row": int(np.argmax([float(np.min(model.mu_passive_limits(a))) - a.mu_star
                                                  for a in rows])) + 1,
        "J_g_m2": [[a.J1 * 1e3, a.J2 * 1e3, a.J3 * 1e3] for a in rows],
    }
    labels = "{" + ", ".join(f"{k}: ..." for k in CHOICES) + "}"
    units = {
        "mu_star": "", "mu_cr": "(null: no stable interval at or below mu*)",
        "mu_cr_lower": "lower end of the stable interval containing mu* (null: stable down to mu = 0)",
        "mu_cr_measured": "Table 2 as printed (the calibration input, from published.yaml)",
        "stable_intervals": "[[mu_lo, mu_hi], ...] per row, mu in [0, 1]",
        "unstable_intervals": "[[mu_lo, mu_hi], ...] per row, mu in [0, 1]",
        "choice_chosen": "label of CHOICES that parameters.yaml chose (a_hat linearization, delay samples)",
        "zeta_by_choice": f"{labels} zeta refitted to rows 1-5 under each choice",
        "zeta_calibration_rms_by_choice": "{label: rms residual of the fit}",
        "mu_cr_by_choice": "{label: [mu_cr per row] at that choice's zeta}",
        "mu_cr_lower_by_choice": "{label: [mu_cr_lower per row]} (null: stable down to 0)",
        "stable_intervals_by_choice": "{label: [[[mu_lo, mu_hi], ...] per row]}",
        "status_by_choice": "{label: ['reproduced' | 'outside tolerance' per row]} against published.yaml",
        "status_changed_rows_by_choice": "{label: [1-based rows whose status differs from the chosen one]}",
        "mu_star_le_mu_cr_by_choice": "{label: bool}",
        **{f"mu_cr_lower_{k}": f"= mu_cr_lower_by_choice['{k}']" for k in CHOICES if k != chosen},
        "mu_cr_continuous": "", "mu_cr_continuous_undamped": "",
        "mu_cr_undamped_delay1": "zeta = 0, one sample of delay: the mode-1 boundary", "mu_passive_limit": "",
        "undamped_radius_excess": f"spectral radius - 1, zeta = 0, zero delay, mu = {KNIFE_EDGE_MU} mu*",
        "undamped_unstable_hz": "Hz, the eigenvalue of largest modulus there",
        "zeta_removing_undamped_instability": "smallest zeta stable there (0: stable undamped)",
        "undamped_radius_excess_delay1": "spectral radius - 1 there with one sample of delay (< 0: stable)",
        "undamped_unstable_every_mu_rows": "1-based rows with no stable mu at or below mu* (zeta = 0, zero delay)",
        "mu_cr_current_loop": f"a first-order {CURRENT_LOOP_HZ:g} Hz torque loop (Sec. 5), chosen zeta",
        "mu_cr_lower_current_loop": "the same, lower end (null: stable down to 0)",
        "mu_cr_pd": "", "mu_cr_delay1": "", "mu_cr_zeta_sensitivity": "{zeta: [mu_cr per row]}",
        "zeta_calibrated": "", "zeta_calibration_rms": "",
        "mu_cr_calibration_residuals": "computed - measured, calibration rows",
        "mu_cr_residual_sd": "sqrt(sum r^2 / (5 - 1)): one parameter fitted to five rows",
        "mu_cr_tolerance_in_sample": "2 x residual sd rounded up to 0.001 (the rule before issue 28; a record)",
        "mu_cr_loo_errors": "leave-one-out: row i predicted by zeta refitted on the other calibration rows, minus "
                            "measured",
        "mu_cr_loo_rms": "rms of mu_cr_loo_errors",
        "mu_cr_tolerance": "2 x mu_cr_loo_rms rounded up to 0.001 (parameters.yaml choices.mu_cr_tolerance_rule)",
        "stable_below_mu_cr_by_choice": "{label: every row stable for every mu in [0, mu_cr)}",
        "unstable_below_mu_cr_rows_by_choice": "{label: [1-based rows with an unstable mu below the interval "
                                               "containing mu*]}",
        **{f"stable_below_mu_cr_every_row_{k}": f"= stable_below_mu_cr_by_choice['{k}']" for k in CHOICES},
        "low_mu_rate_gain_by_choice": "{label: [kv = Kd + a_hat Lambda per row]} N m s/rad",
        "mu_lower_closed_form_by_choice": "{label: [closed-form lower end per row]} (model.low_mu_lower_bound; "
                                          "null: stable down to 0)",
        "low_mu_closed_form_agrees": f"per row: closed form and sampled model both null, or within "
                                     f"{LOW_MU_AGREEMENT}, under every choice",
        "agreement_threshold": "|mu_cr - mu*| read as 'quite good' (parameters.yaml choices.agreement_quite_good)",
        "agreement_gap_printed": "|printed mu_cr - printed mu*| per row",
        "agreement_quite_good_printed": "every printed gap <= agreement_threshold",
        "agreement_gap_model": "|model mu_cr - mu*| per row (chosen configuration)",
        "agreement_quite_good_model": "every model gap <= agreement_threshold",
        "zeta_row_match": "zeta that reproduces each row alone (null: none in [0.001, 0.1])", "calibration_rows": "1-based",
        "prediction_rows": "1-based", "prediction_abs_error": "", "mu_star_le_mu_cr": "",
        "mu_star_le_mu_cr_measured": "computed mu*, to the printed three decimals, <= printed mu_cr in every row",
        "passivity_gap_worst_row": "1-based row where the exact passivity limit departs most from mu*",
        "J_g_m2": "g m^2",
    }
    prov = {"method": "sampled-data spectral radius, grid of 101 mu + bisection to 1e-5",
            "calibration": f"zeta fitted to Table 2 rows {[i + 1 for i in CALIBRATION_ROWS]} (bounded Brent), "
                           f"once per choice of {list(CHOICES)}"}
    return Result(values=values, units=units, provenance=prov)
