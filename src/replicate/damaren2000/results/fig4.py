"""Result ``fig4``: PD, PD + feedforward and adaptive feedforward tracking of the
periodic quintic at mu = 0.96 with the Table 1 inertias (Damaren 2000, Fig. 4).

``adaptive_close_to_ff`` tests the paper's words "nearly as good as the fixed parameter
case" against the fixed-parameter (feedforward) case: the adaptive peak tip error after the
first period is at most ``NEARLY_AS_GOOD`` times the feedforward one (criterion fixed from
the wording before the result was computed). ``friction_sensitivity`` repeats the three
laws with the unstated friction b1, b3 off and at five times the chosen value, and
``tip_error_peak_pd_printed_s_deg`` runs the PD law with s_mu built on rho_mu' as Sec. 5
prints it (errata.yaml, sec5_s_mu_rate).

Option ``periods`` (default 5): trajectory periods of 2 s to simulate.
"""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from replicate.core.result import Result
from replicate.damaren2000 import tracking

__all__ = ["compute", "MU", "NEARLY_AS_GOOD", "FRICTION_SCALES"]

MU = 0.96  # Fig. 4 caption
#: "nearly as good as the fixed parameter case": adaptive peak <= 1.5 x feedforward peak
NEARLY_AS_GOOD = 1.5
#: friction b1, b3 (not printed) scaled by these factors for the sensitivity
FRICTION_SCALES = {"off": 0.0, "chosen": 1.0, "5x": 5.0}
LAWS = ("pd", "ff", "adaptive")


def compute(options, data_dir, needs) -> Result:
    """PD, PD + feedforward and adaptive tracking at mu = 0.96 (Fig. 4).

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
        Peak and rms tip errors [rad] of the three laws after the first period, the
        Fig. 4 comparisons (booleans), the friction sensitivity and the printed-s_mu PD run;
        logs ``pd``, ``ff``, ``adaptive``.
    """
    st = tracking.setup(options, data_dir, needs)
    P, a, periods, period = st.params, st.apparatus, st.periods, st.period
    c, traj = P.controller, P.trajectory
    runs = {law: tracking.simulate(a, c, traj, MU, law, periods) for law in LAWS}
    peak = {law: tracking.steady_peak(r, r.tip_error, period) for law, r in runs.items()}
    rms = {law: float(np.sqrt(np.mean(r.tip_error[r.t >= period] ** 2))) for law, r in runs.items()}
    fric = {}
    for label, k in FRICTION_SCALES.items():
        if k == 1.0:
            pk = peak
        else:
            af = replace(a, b1=k * a.b1, b3=k * a.b3)
            pk = {}
            for law in LAWS:
                r = tracking.simulate(af, c, traj, MU, law, periods)
                pk[law] = tracking.steady_peak(r, r.tip_error, period)
        fric[label] = {f"tip_error_peak_{law}_deg": float(np.degrees(pk[law])) for law in LAWS}
        fric[label]["adaptive_over_ff"] = pk["adaptive"] / pk["ff"]
    printed_s = tracking.simulate(a, c, traj, MU, "pd", periods, s_rate="output")
    pk_printed_s = tracking.steady_peak(printed_s, printed_s.tip_error, period)
    values = {
        "mu": MU,
        "mu_star": a.mu_star,
        "tip_error_peak_pd": peak["pd"],
        "tip_error_peak_ff": peak["ff"],
        "tip_error_peak_adaptive": peak["adaptive"],
        "tip_error_peak_pd_deg": np.degrees(peak["pd"]),
        "tip_error_rms_pd": rms["pd"],
        "tip_error_rms_ff": rms["ff"],
        "tip_error_rms_adaptive": rms["adaptive"],
        "ff_improves_on_pd": peak["ff"] < 0.5 * peak["pd"],
        "adaptive_over_ff": peak["adaptive"] / peak["ff"],
        "adaptive_close_to_ff": peak["adaptive"] <= NEARLY_AS_GOOD * peak["ff"],
        "adaptive_close_to_ff_by_friction": {k: v["adaptive_over_ff"] <= NEARLY_AS_GOOD for k, v in fric.items()},
        "friction_sensitivity": fric,
        "tip_error_peak_pd_printed_s_deg": None if pk_printed_s is None else float(np.degrees(pk_printed_s)),
        "zeta": a.zeta,
        "b1": a.b1,
        "b3": a.b3,
        "periods": periods,
    }
    units = {k: "rad" for k in values if k.startswith("tip_error")}
    units.update({"tip_error_peak_pd_deg": "deg", "mu": "", "mu_star": "", "zeta": "",
                  "b1": "N m s/rad", "b3": "N m s/rad",
                  "ff_improves_on_pd": "FF peak < half the PD peak",
                  "adaptive_over_ff": "adaptive peak / FF peak, after the first period",
                  "adaptive_close_to_ff": f"adaptive peak <= {NEARLY_AS_GOOD} x FF peak",
                  "adaptive_close_to_ff_by_friction": "{off | chosen | 5x: bool}",
                  "friction_sensitivity": "{off | chosen | 5x: {peaks [deg], adaptive_over_ff}} b1, b3 scaled",
                  "tip_error_peak_pd_printed_s_deg": "deg, PD with s_mu = rho_mu' + Lambda rho~_mu as printed "
                                                     "(null: diverged)",
                  "periods": ""})
    series = tuple(tracking.series(law, r, law, MU, c.Ts) for law, r in runs.items())
    return Result(values=values, units=units, series=series)
