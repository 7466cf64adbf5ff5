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

Each is repeated with the unstated friction b1, b3 off, as chosen and at five times the
chosen value (``friction_sensitivity``). Option ``periods`` (default 5).
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from replicate.runtime.result import Result
from replicate.damaren2000 import tracking

__all__ = ["compute", "MU", "FRICTION_SCALES", "FRICTION_SHARE"]

MU = 0.96  # Fig. 5 caption
FRICTION_SCALES = {"off": 0.0, "chosen": 1.0, "5x": 5.0}
#: friction causes the oscillation if removing it leaves less than this share of it
FRICTION_SHARE = 0.5


def _estimate_stats(run, M_t, period):
    last = run.t >= run.t[-1] - period
    y = run.a_hat[last, 0] / M_t
    return {"a_hat_final_over_Mt": float(np.mean(y)), "a_hat_oscillation_over_Mt": float(y.max() - y.min()),
            "a_hat_rms_error_over_Mt": float(np.sqrt(np.mean((y - 1.0) ** 2))),
            "tip_error_peak_deg": float(np.degrees(tracking.steady_peak(run, run.tip_error, period)))}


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
    one = tracking.simulate(a, c, traj, MU, "adaptive", periods)
    two = tracking.simulate(a, c, traj, MU, "adaptive2", periods)
    printed = tracking.simulate(a, c, traj, MU, "adaptive", periods, gamma_sign=+1.0)
    sens = {}
    for label, k in FRICTION_SCALES.items():
        if k == 1.0:
            r1, r2 = one, two
        else:
            af = replace(a, b1=k * a.b1, b3=k * a.b3)
            r1, r2 = (tracking.simulate(af, c, traj, MU, law, periods) for law in ("adaptive", "adaptive2"))
        s1, s2 = _estimate_stats(r1, a.M_t, period), _estimate_stats(r2, a.M_t, period)
        sens[label] = {"one_param": s1, "two_param": s2,
                       "two_param_improves_estimate": s2["a_hat_rms_error_over_Mt"] < s1["a_hat_rms_error_over_Mt"],
                       "tip_error_2param_over_1param": s2["tip_error_peak_deg"] / s1["tip_error_peak_deg"]}
    osc_off = sens["off"]["one_param"]["a_hat_oscillation_over_Mt"]
    for label in ("chosen", "5x"):
        share = osc_off / sens[label]["one_param"]["a_hat_oscillation_over_Mt"]
        sens[label]["oscillation_share_without_friction"] = share
        sens[label]["a_hat_oscillation_from_friction"] = share < FRICTION_SHARE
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
             "friction_sensitivity": "{off | chosen | 5x: {one_param, two_param: {a_hat stats, peak [deg]}, ...}}",
             "printed_sign_tip_error_peak": "rad (null: diverged)", "printed_sign_a_hat_final_over_Mt": "(null: diverged)"}
    series = (tracking.series("adaptive", one, "adaptive", MU, c.Ts),
              tracking.series("adaptive2", two, "adaptive2", MU, c.Ts),
              tracking.series("printed_sign", printed, "adaptive", MU, c.Ts))
    return Result(values=values, units=units, series=series)
