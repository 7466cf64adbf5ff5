"""Result ``fig4``: PD, PD + feedforward and adaptive feedforward tracking of the
periodic quintic at mu = 0.96 with the Table 1 inertias (Damaren 2000, Fig. 4).

Option ``periods`` (default 5): trajectory periods of 2 s to simulate.
"""
from __future__ import annotations

import numpy as np

from replicate.core.result import Result
from replicate.damaren2000 import tracking

__all__ = ["compute", "MU"]

MU = 0.96  # Fig. 4 caption


def compute(options, data_dir, needs) -> Result:
    """``needs['table2']['zeta_calibrated']``: the modal damping calibrated on Table 2."""
    P, a, periods, period = tracking.setup(options, data_dir, needs)
    c, traj = P.controller, P.trajectory
    runs = {law: tracking.simulate(a, c, traj, MU, law, periods) for law in ("pd", "ff", "adaptive")}
    peak = {law: tracking.steady_peak(r, r.tip_error, period) for law, r in runs.items()}
    rms = {law: float(np.sqrt(np.mean(r.tip_error[r.t >= period] ** 2))) for law, r in runs.items()}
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
        "adaptive_close_to_ff": peak["adaptive"] < 0.5 * peak["pd"],
        "zeta": a.zeta,
        "periods": periods,
    }
    units = {k: "rad" for k in values if k.startswith("tip_error")}
    units.update({"tip_error_peak_pd_deg": "deg", "mu": "", "mu_star": "", "zeta": "",
                  "ff_improves_on_pd": "FF peak < half the PD peak",
                  "adaptive_close_to_ff": "adaptive peak < half the PD peak", "periods": ""})
    series = tuple(tracking.series(law, r, law, MU, c.Ts) for law, r in runs.items())
    return Result(values=values, units=units, series=series)
