"""Result ``fig6``: adaptive tracking with mu* = 0.567 (Table 2 row 5, J1 = 14.283 g m^2)
at mu = 0.55 (Damaren 2000, Fig. 6), also over the friction range fixed first
(parameters.yaml choices.friction_range; ``*_over_range`` in grid order). Option ``periods``
(default 5)."""
from __future__ import annotations

import numpy as np

from replicate.runtime.result import Result
from replicate.damaren2000 import friction, tracking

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
    grid = friction.grid(*P.choices.friction_range, a.b1)
    tips, smaller = [], []
    for label, b in grid.items():
        r = run if label == "chosen" else tracking.simulate(friction.at(a, b), c, traj, MU, "adaptive", periods)
        t_pk = tracking.steady_peak(r, r.tip_error, period, last=True)
        r_pk = tracking.steady_peak(r, r.rho_mu_error, period, last=True)
        tips.append(None if t_pk is None else float(np.degrees(t_pk)))
        smaller.append(t_pk is not None and r_pk is not None and r_pk < t_pk)
    values = {
        "mu": MU,
        "mu_star": a.mu_star,
        "tip_error_peak_steady": tip,
        "tip_error_peak_steady_deg": np.degrees(tip) if tip is not None else None,
        "rho_mu_error_peak": rho,
        "rho_mu_error_smaller": rho is not None and tip is not None and rho < tip,
        "a_hat_final_over_Mt": final / a.M_t,
        "zeta": a.zeta,
        "b1": a.b1,
        "b3": a.b3,
        "friction_grid": list(grid.values()),
        "tip_error_peak_steady_deg_over_range": tips,
        "rho_mu_error_smaller_over_range": smaller,
    }
    units = {"mu": "", "mu_star": "", "tip_error_peak_steady": "rad", "tip_error_peak_steady_deg": "deg",
             "rho_mu_error_peak": "rad", "rho_mu_error_smaller": "", "a_hat_final_over_Mt": "", "zeta": "", "b1": "N m s/rad", "b3": "N m s/rad",
             "friction_grid": "N m s/rad, b1 = b3 per grid point of parameters.yaml choices.friction_range",
             "tip_error_peak_steady_deg_over_range": "deg, per grid point",
             "rho_mu_error_smaller_over_range": "per grid point"}
    return Result(values=values, units=units, series=(tracking.series("adaptive", run, "adaptive", MU, c.Ts),))
