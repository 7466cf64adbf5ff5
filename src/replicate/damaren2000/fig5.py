"""Result ``fig5``: the estimate a_hat(t) of M_t under the adaptive law (41) at mu = 0.96,
and the two-parameter regressor W = [v_r', v_r] with a_hat = [M_t, D_t] (Damaren 2000,
Fig. 5 and the text after eq. 41).

``adaptation_time_constant`` is the first time a_hat reaches (1 - 1/e) of its final value
(the mean over the last period), from a_hat(0) = 0. Option ``periods`` (default 5).
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from replicate.core.result import Result
from replicate.damaren2000 import tracking

__all__ = ["compute", "MU"]

MU = 0.96  # Fig. 5 caption


def compute(options, data_dir, needs) -> Result:
    """``needs['table2']['zeta_calibrated']``: the modal damping calibrated on Table 2."""
    P, a, periods, period = tracking.setup(options, data_dir, needs)
    c, traj = P.controller, P.trajectory
    one = tracking.simulate(a, c, traj, MU, "adaptive", periods)
    two = tracking.simulate(a, c, traj, MU, "adaptive2", periods)
    nofric = tracking.simulate(replace(a, b1=0.0, b3=0.0), c, traj, MU, "adaptive", periods)
    printed = tracking.simulate(a, c, traj, MU, "adaptive", periods, gamma_sign=+1.0)
    tau, final = tracking.time_constant(one.t, one.a_hat[:, 0], period)
    _, final2 = tracking.time_constant(two.t, two.a_hat[:, 0], period)
    last = two.t >= two.t[-1] - period
    _, final_nf = tracking.time_constant(nofric.t, nofric.a_hat[:, 0], period)
    osc = one.a_hat[one.t >= one.t[-1] - period, 0]
    pk_printed = tracking.steady_peak(printed, printed.tip_error, period)
    values = {
        "M_t": a.M_t,
        "a_hat_final_over_Mt": final / a.M_t,
        "a_hat_oscillation_over_Mt": float((osc.max() - osc.min()) / a.M_t),
        "adaptation_time_constant": tau,
        "adaptation_time_constant_fit": tracking.time_constant_fit(one.t, one.a_hat[:, 0], period),
        "adaptation_time_constant_quasistatic": tracking.time_constant_quasistatic(c.Kd, c.Gamma, traj),
        "a_hat_final_over_Mt_2param": final2 / a.M_t,
        "D_t_hat_final_2param": float(np.mean(two.a_hat[last, 1])),
        "D_t_true": a.b1 + a.b3,
        "a_hat_final_over_Mt_nofriction": final_nf / a.M_t,
        "tip_error_peak_2param": tracking.steady_peak(two, two.tip_error, period),
        "tip_error_peak_1param": tracking.steady_peak(one, one.tip_error, period),
        "printed_sign_tip_error_peak": pk_printed,
        "printed_sign_a_hat_final_over_Mt": float(printed.a_hat[-1, 0] / a.M_t)
        if np.isfinite(printed.a_hat[-1, 0]) else None,
    }
    units = {"M_t": "kg m^2", "a_hat_final_over_Mt": "", "a_hat_oscillation_over_Mt": "peak-to-peak, last period",
             "adaptation_time_constant": "s (first reach of 1 - 1/e of the final value)",
             "adaptation_time_constant_fit": "s (least-squares exponential, first two periods)",
             "adaptation_time_constant_quasistatic": "s (Kd / (Gamma <rho_d''^2>))", "a_hat_final_over_Mt_2param": "", "D_t_hat_final_2param": "N m s/rad",
             "D_t_true": "N m s/rad (b1 + b3)", "a_hat_final_over_Mt_nofriction": "",
             "tip_error_peak_2param": "rad", "tip_error_peak_1param": "rad",
             "printed_sign_tip_error_peak": "rad (null: diverged)", "printed_sign_a_hat_final_over_Mt": "(null: diverged)"}
    series = (tracking.series("adaptive", one, "adaptive", MU, c.Ts),
              tracking.series("adaptive2", two, "adaptive2", MU, c.Ts),
              tracking.series("printed_sign", printed, "adaptive", MU, c.Ts))
    return Result(values=values, units=units, series=series)
