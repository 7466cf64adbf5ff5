"""Result ``fig6``: adaptive tracking with mu* = 0.567 (Table 2 row 5, J1 = 14.283 g m^2)
at mu = 0.55 (Damaren 2000, Fig. 6). Option ``periods`` (default 5)."""
from __future__ import annotations

import numpy as np

from replicate.runtime.result import Result
from replicate.damaren2000 import tracking

__all__ = ["compute", "MU", "ROW"]

MU = 0.55  # Fig. 6 caption
ROW = 4  # Table 2 row 5 (0-based): mu* = 0.567


def compute(options, data_dir, needs) -> Result:
    """Adaptive tracking of Table 2 row 5 (mu* = 0.567) at mu = 0.55 (Fig. 6).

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
        Steady peak tip and rho_mu errors [rad], the final a_hat / M_t [-]; log ``adaptive``.
    """
    st = tracking.setup(options, data_dir, needs, row=ROW)
    P, a, periods, period = st.params, st.apparatus, st.periods, st.period
    c, traj = P.controller, P.trajectory
    run = tracking.simulate(a, c, traj, MU, "adaptive", periods)
    tip = tracking.steady_peak(run, run.tip_error, period, last=True)
    rho = tracking.steady_peak(run, run.rho_mu_error, period, last=True)
    _, final = tracking.time_constant(run.t, run.a_hat[:, 0], period)
    values = {
        "mu": MU,
        "mu_star": a.mu_star,
        "tip_error_peak_steady": tip,
        "tip_error_peak_steady_deg": np.degrees(tip) if tip is not None else None,
        "rho_mu_error_peak": rho,
        "rho_mu_error_smaller": rho is not None and tip is not None and rho < tip,
        "a_hat_final_over_Mt": final / a.M_t,
        "zeta": a.zeta,
    }
    units = {"mu": "", "mu_star": "", "tip_error_peak_steady": "rad", "tip_error_peak_steady_deg": "deg",
             "rho_mu_error_peak": "rad", "rho_mu_error_smaller": "", "a_hat_final_over_Mt": "", "zeta": ""}
    return Result(values=values, units=units, series=(tracking.series("adaptive", run, "adaptive", MU, c.Ts),))
