"""Result ``fig5``: the estimate a_hat(t) of M_t under the adaptive law (41) at mu = 0.96,
and the two-parameter regressor W = [v_r', v_r] with a_hat = [M_t, D_t] (Damaren 2000,
Fig. 5 and the text after eq. 41).

``adaptation_time_constant`` is the first time a_hat reaches (1 - 1/e) of its final value
(the mean over the last period), from a_hat(0) = 0.

The claims after eq. (41), with criteria fixed from the wording before the results were
computed:

- "the estimate M_t improves" with W = [v_r', v_r]: the rms of M_t_hat / M_t - 1 over the
  last period is smaller with two parameters than with one (``two_param_improves_estimate``);
- "the tracking error in Fig. 4 showed little change": the peak tip error after the first
  period with two parameters over that with one (``tip_error_2param_over_1param``, within
  25 % of 1 in published.yaml);
- a_hat "oscillates about the true value on account of unmodeled effects such as drive and
  support joint friction": with friction off, the peak-to-peak oscillation of a_hat over the
  last period is below half of that with friction (``a_hat_oscillation_from_friction``).

Each is repeated over the friction range fixed first (parameters.yaml choices.friction_range,
:mod:`replicate.damaren2000.friction`: b1 = b3 on a 5-point log grid from 0.2 to 5 times the
chosen value) and with the friction off, outside the range (``friction_sensitivity``, the
``*_over_range`` lists in grid order, ``friction_verdicts``: holds / fails / flips over the
range). The second adaptation gain Gamma_D of the two-parameter law is not printed: a declared
choice (parameters.yaml choices.Gamma_D) with its sensitivity at 0.1 and 10 times
(``gamma_D_sensitivity``). ``adaptation_time_constant_by_reading``: the quasi-static time
constant Kd / (Gamma_eff <rho_d''^2>) under each reading of the adaptation gain (Gamma as
eq. 41 uses it, eq. 39 as printed (1 - mu) Gamma, eq. 39 corrected Gamma / (1 - mu)).
``a_hat_oscillates_about_M_t``: the true value lies inside the band a_hat spans over the last
period (the literal "oscillates about the true value"). Option ``periods`` (default 5).
"""
from __future__ import annotations

import numpy as np

from replicate.runtime.result import Result
from replicate.damaren2000 import friction, tracking

__all__ = ["compute", "MU", "FRICTION_SHARE", "GAMMA_D_SCALES", "readings_time_constant"]

MU = 0.96  # Fig. 5 caption
#: Gamma_D (not printed) scaled by these factors for its sensitivity
GAMMA_D_SCALES = {"0.1x": 0.1, "chosen": 1.0, "10x": 10.0}
#: friction causes the oscillation if removing it leaves less than this share of it
FRICTION_SHARE = 0.5


def _estimate_stats(run, M_t, period):
    last = run.t >= run.t[-1] - period
    y = run.a_hat[last, 0] / M_t
    return {"a_hat_final_over_Mt": float(np.mean(y)), "a_hat_oscillation_over_Mt": float(y.max() - y.min()),
            "a_hat_rms_error_over_Mt": float(np.sqrt(np.mean((y - 1.0) ** 2))),
            "tip_error_peak_deg": float(np.degrees(tracking.steady_peak(run, run.tip_error, period))),
            "a_hat_band_over_Mt": [float(y.min()), float(y.max())]}


def readings_time_constant(Kd: float, Gamma: float, mu: float, traj) -> dict:
    """The quasi-static adaptation time constant Kd / (Gamma_eff <rho_d''^2>) [s]
    (:func:`replicate.damaren2000.tracking.time_constant_quasistatic`) under each reading of
    the adaptation gain Gamma_eff."""
    return {"Gamma as printed in eq. (41)": tracking.time_constant_quasistatic(Kd, Gamma, traj),
            "eq. (39) as printed: (1 - mu) Gamma": tracking.time_constant_quasistatic(Kd, (1 - mu) * Gamma, traj),
            "eq. (39) corrected: Gamma / (1 - mu)": tracking.time_constant_quasistatic(Kd, Gamma / (1 - mu), traj)}


def compute(options, data_dir, needs) -> Result:
    """The estimate a_hat(t) of M_t under the adaptive law (41) at mu = 0.96, one and
    two parameters (Fig. 5 and the claims after eq. 41).

    Parameters
    ----------
    options : dict
        ``periods`` (default 5, at least 2): trajectory periods of 2 s to simulate
        (:func:`replicate.damaren2000.tracking.setup`).
    data_dir : Path
        ``data/damaren2000/``: ``parameters.yaml`` (apparatus, controller, trajectory).
    needs : dict
        ``{"table2": values}``: ``zeta_calibrated``, the modal damping calibrated on Table 2.

    Returns
    -------
    Result
        Final estimates over M_t [-], adaptation time constants [s], the oscillation of
        a_hat, the one- vs two-parameter comparisons and the friction sensitivity; logs
        ``adaptive``, ``adaptive2``, ``printed_sign``.
    """
    st = tracking.setup(options, data_dir, needs)
    P, a, periods, period = st.params, st.apparatus, st.periods, st.period
    c, traj = P.controller, P.trajectory
    Gamma_D = P.choices.Gamma_D
    one = tracking.simulate(a, c, traj, MU, "adaptive", periods)
    two = tracking.simulate(a, c, traj, MU, "adaptive2", periods, Gamma_D=Gamma_D)
    printed = tracking.simulate(a, c, traj, MU, "adaptive", periods, gamma_sign=+1.0)
    points = {"off": 0.0, **friction.grid(*P.choices.friction_range, a.b1)}
    sens = {}
    for label, b in points.items():
        if label == "chosen":
            r1, r2 = one, two
        else:
            af = friction.at(a, b)
            r1 = tracking.simulate(af, c, traj, MU, "adaptive", periods)
            r2 = tracking.simulate(af, c, traj, MU, "adaptive2", periods, Gamma_D=Gamma_D)
        s1, s2 = _estimate_stats(r1, a.M_t, period), _estimate_stats(r2, a.M_t, period)
        band = s1["a_hat_band_over_Mt"]
        sens[label] = {"b": b, "one_param": s1, "two_param": s2,
                       "two_param_improves_estimate": s2["a_hat_rms_error_over_Mt"] < s1["a_hat_rms_error_over_Mt"],
                       "tip_error_2param_over_1param": s2["tip_error_peak_deg"] / s1["tip_error_peak_deg"],
                       "a_hat_oscillates_about_M_t": band[0] <= 1.0 <= band[1],
                       "adaptation_time_constant": tracking.time_constant(r1.t, r1.a_hat[:, 0], period)[0]}
    osc_off = sens["off"]["one_param"]["a_hat_oscillation_over_Mt"]
    for label in points:
        if label != "off":
            share = osc_off / sens[label]["one_param"]["a_hat_oscillation_over_Mt"]
            sens[label]["oscillation_share_without_friction"] = share
            sens[label]["a_hat_oscillation_from_friction"] = share < FRICTION_SHARE
    rng = [k for k in points if k != "off"]  # the range, in grid order
    over = {k: [sens[g][k] for g in rng] for k in ("two_param_improves_estimate", "a_hat_oscillation_from_friction",
                                                    "tip_error_2param_over_1param", "a_hat_oscillates_about_M_t",
                                                    "adaptation_time_constant")}
    gsens = {}
    for label, k in GAMMA_D_SCALES.items():
        r2 = two if k == 1.0 else tracking.simulate(a, c, traj, MU, "adaptive2", periods, Gamma_D=k * Gamma_D)
        s1, s2 = sens["chosen"]["one_param"], _estimate_stats(r2, a.M_t, period)
        gsens[label] = {"Gamma_D": k * Gamma_D,
                        "two_param_improves_estimate": s2["a_hat_rms_error_over_Mt"] < s1["a_hat_rms_error_over_Mt"],
                        "tip_error_2param_over_1param": s2["tip_error_peak_deg"] / s1["tip_error_peak_deg"]}
    tau, final = tracking.time_constant(one.t, one.a_hat[:, 0], period)
    _, final2 = tracking.time_constant(two.t, two.a_hat[:, 0], period)
    last = two.t >= two.t[-1] - period
    pk_printed = tracking.steady_peak(printed, printed.tip_error, period)
    ch, off, x5 = sens["chosen"], sens["off"], sens["5x"]
    values = {
        "M_t": a.M_t,
        "a_hat_final_over_Mt": final / a.M_t,
        "a_hat_oscillation_over_Mt": ch["one_param"]["a_hat_oscillation_over_Mt"],
        "adaptation_time_constant": tau,
        "adaptation_time_constant_fit": tracking.time_constant_fit(one.t, one.a_hat[:, 0], period),
        "adaptation_time_constant_quasistatic": tracking.time_constant_quasistatic(c.Kd, c.Gamma, traj),
        "a_hat_final_over_Mt_2param": final2 / a.M_t,
        "D_t_hat_final_2param": float(np.mean(two.a_hat[last, 1])),
        "D_t_true": a.b1 + a.b3,
        "a_hat_final_over_Mt_nofriction": off["one_param"]["a_hat_final_over_Mt"],
        "tip_error_peak_2param": tracking.steady_peak(two, two.tip_error, period),
        "tip_error_peak_1param": tracking.steady_peak(one, one.tip_error, period),
        "two_param_improves_estimate": ch["two_param_improves_estimate"],
        "two_param_improves_estimate_nofriction": off["two_param_improves_estimate"],
        "two_param_improves_estimate_friction5x": x5["two_param_improves_estimate"],
        "tip_error_2param_over_1param": ch["tip_error_2param_over_1param"],
        "tip_error_2param_over_1param_nofriction": off["tip_error_2param_over_1param"],
        "tip_error_2param_over_1param_friction5x": x5["tip_error_2param_over_1param"],
        "a_hat_oscillation_from_friction": ch["a_hat_oscillation_from_friction"],
        "a_hat_oscillation_from_friction_5x": x5["a_hat_oscillation_from_friction"],
        "friction_sensitivity": sens,
        "friction_grid": [points[g] for g in rng],
        "friction_grid_labels": rng,
        **{f"{k}_over_range": v for k, v in over.items()},
        "friction_verdicts": {k: friction.over_range(over[k]) for k in ("two_param_improves_estimate",
                                                                         "a_hat_oscillation_from_friction",
                                                                         "a_hat_oscillates_about_M_t")},
        "a_hat_oscillates_about_M_t": ch["a_hat_oscillates_about_M_t"],
        "a_hat_band_over_Mt": ch["one_param"]["a_hat_band_over_Mt"],
        "Gamma_D": Gamma_D,
        "gamma_D_sensitivity": gsens,
        "adaptation_time_constant_by_reading": readings_time_constant(c.Kd, c.Gamma, MU, traj),
        "printed_sign_tip_error_peak": pk_printed,
        "printed_sign_a_hat_final_over_Mt": float(printed.a_hat[-1, 0] / a.M_t)
        if np.isfinite(printed.a_hat[-1, 0]) else None,
    }
    units = {"M_t": "kg m^2", "a_hat_final_over_Mt": "", "a_hat_oscillation_over_Mt": "peak-to-peak, last period",
             "adaptation_time_constant": "s (first reach of 1 - 1/e of the final value)",
             "adaptation_time_constant_fit": "s (least-squares exponential, first two periods)",
             "adaptation_time_constant_quasistatic": "s (Kd / (Gamma <rho_d''^2>))", "a_hat_final_over_Mt_2param": "",
             "D_t_hat_final_2param": "N m s/rad",
             "D_t_true": "N m s/rad (b1 + b3)", "a_hat_final_over_Mt_nofriction": "",
             "tip_error_peak_2param": "rad", "tip_error_peak_1param": "rad",
             "two_param_improves_estimate": "rms(M_t_hat/M_t - 1), last period: two parameters < one",
             "two_param_improves_estimate_nofriction": "the same with b1 = b3 = 0",
             "two_param_improves_estimate_friction5x": "the same with 5 b1, 5 b3",
             "tip_error_2param_over_1param": "peak tip error after the first period, two parameters / one",
             "tip_error_2param_over_1param_nofriction": "", "tip_error_2param_over_1param_friction5x": "",
             "a_hat_oscillation_from_friction": f"a_hat oscillation with friction off < {FRICTION_SHARE} x with it",
             "a_hat_oscillation_from_friction_5x": "the same against 5 b1, 5 b3",
             "friction_sensitivity": "{off | <grid label>: {b, one_param, two_param: {a_hat stats, peak [deg]}, ...}}",
             "friction_grid": "N m s/rad, b1 = b3 per grid point of parameters.yaml choices.friction_range",
             "friction_grid_labels": "labels of friction_sensitivity in grid order",
             **{f"{k}_over_range": "per grid point, in grid order" for k in over},
             "friction_verdicts": "{quantity: holds | fails | flips over the friction range}",
             "a_hat_oscillates_about_M_t": "M_t inside [min, max] of a_hat over the last period (chosen friction)",
             "a_hat_band_over_Mt": "[min, max] of a_hat / M_t over the last period",
             "Gamma_D": "kg m^2 (parameters.yaml choices.Gamma_D)",
             "gamma_D_sensitivity": "{0.1x | chosen | 10x: {Gamma_D, two_param_improves_estimate, "
                                    "tip_error_2param_over_1param}}",
             "adaptation_time_constant_by_reading": "s, {reading of the adaptation gain: Kd / (Gamma_eff <rho_d''^2>)}",
             "printed_sign_tip_error_peak": "rad (null: diverged)", "printed_sign_a_hat_final_over_Mt": "(null: diverged)"}
    series = (tracking.series("adaptive", one, "adaptive", MU, c.Ts),
              tracking.series("adaptive2", two, "adaptive2", MU, c.Ts),
              tracking.series("printed_sign", printed, "adaptive", MU, c.Ts))
    return Result(values=values, units=units, series=series)
