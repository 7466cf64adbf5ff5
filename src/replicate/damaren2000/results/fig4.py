"""Result ``fig4``: PD, PD + feedforward and adaptive feedforward tracking of the
periodic quintic at mu = 0.96 with the Table 1 inertias (Damaren 2000, Fig. 4).

``adaptive_close_to_ff`` tests the paper's words "nearly as good as the fixed parameter
case" against the fixed-parameter (feedforward) case: the adaptive peak tip error after the
first period is at most ``NEARLY_AS_GOOD`` times the feedforward one (criterion fixed from
the wording before the result was computed). ``friction_sensitivity`` repeats the three
laws over the friction range fixed first (parameters.yaml choices.friction_range,
:mod:`replicate.damaren2000.friction`; ``*_over_range`` in grid order) and with the friction
off, outside it, and
``tip_error_peak_pd_printed_s_deg`` runs the PD law with s_mu built on rho_mu' as Sec. 5
prints it (errata.yaml, sec5_s_mu_rate).

Option ``periods`` (default 5): trajectory periods of 2 s to simulate.

``systems.json`` (:func:`systems`): the four control laws of Sec. 5 at mu = 0.96, PD and
adaptive (law (41) linearized about its converged estimate a_hat = M_t), continuous and
sampled, each closed around the Table 1 apparatus (no friction, no modal damping); the
robustness Monte Carlo reads its Damaren 2000 controllers from it.
"""
from __future__ import annotations

import numpy as np

from replicate.runtime.result import Result
from replicate.damaren2000 import friction, tracking

__all__ = ["compute", "systems", "sampled_controller", "MU", "NEARLY_AS_GOOD", "SYSTEM_LAWS"]

MU = 0.96  # Fig. 4 caption
#: "nearly as good as the fixed parameter case": adaptive peak <= 1.5 x feedforward peak
NEARLY_AS_GOOD = 1.5
LAWS = ("pd", "ff", "adaptive")
#: the laws of systems.json: a_hat = 0 (PD) or the converged estimate M_t (adaptive), continuous or sampled
SYSTEM_LAWS = ("pd", "pd_sampled", "adaptive", "adaptive_sampled")


def sampled_controller(kp: float, kv: float, Ts: float, delay: int = 0) -> dict:
    """The sampled law f[k] = -kp rho_mu[k] - kv (rho_mu[k] - rho_mu[k-1]) / Ts of Sec. 5,
    applied ``delay`` samples later, as a discrete controller ``{A, B, C, D}`` (a System with
    ``dt = Ts``) from y = rho_mu [rad] to u = f [N m] in the negative-feedback convention
    u = -(C x + D y).

    State ``x[k] = [rho_mu[k-1], v[k-1], ..., v[k-delay]]`` (v: the computed commands);
    the closed loop around the zero-order-hold plant is
    :func:`replicate.damaren2000.model.sampled_loop_matrix`.
    """
    from replicate.core.lti import System
    from replicate.io.systems import controller

    n = 1 + delay
    A, B, C, D = np.zeros((n, n)), np.zeros((n, 1)), np.zeros((1, n)), np.zeros((1, 1))
    B[0, 0] = 1.0  # rho_mu[k] becomes rho_mu[k-1]
    if delay == 0:
        C[0, 0], D[0, 0] = -kv / Ts, kp + kv / Ts
    else:
        A[1, 0], B[1, 0] = kv / Ts, -(kp + kv / Ts)  # v[k]
        for j in range(2, n):
            A[j, j - 1] = 1.0
        C[0, n - 1] = -1.0  # u[k] = v[k - delay]
    state = "rho_mu[k-1]" + (f", v[k-1] .. v[k-{delay}]" if delay else "")
    return controller(System(A, B, C, D, dt=Ts), parameters={"Ts": Ts, "delay_samples": delay, "kp": kp,
                                                             "kv": kv},
                      description=f"discrete (Ts = {Ts} s): y = rho_mu [rad] -> u = f [N m], x = [{state}]")


def systems(P) -> dict:
    """``systems.json``: each law of :data:`SYSTEM_LAWS` at mu = :data:`MU` on the Table 1
    apparatus ``P.apparatus`` (no friction; modal damping as in ``P``).

    Every law is ``{closed_loop}`` (sampled: ``{controller, closed_loop}``): the tracking loop
    x' = A x + B [rho_d, rho_d', rho_d''], theta3 = C x of
    :func:`replicate.damaren2000.model.tracking_loop` (sampled: z[k+1] = A z[k] + B R[k] of
    :func:`~replicate.damaren2000.model.sampled_tracking_loop`), with the law's numbers in
    ``parameters``: mu [-], Kd [N m s/rad], Lambda [1/s], a_hat [kg m^2] (and Ts [s],
    delay_samples). The continuous laws are static gains on [rho_mu, rho_mu'] (no state), so
    they have no controller entry of their own.
    """
    from replicate.damaren2000 import model
    from replicate.io.systems import system

    a, c = P.apparatus, P.controller
    out = {}
    for name in SYSTEM_LAWS:
        a_hat = a.M_t if name.startswith("adaptive") else 0.0
        pars = {"mu": MU, "Kd": c.Kd, "Lambda": c.Lambda, "a_hat": a_hat}
        if name.endswith("_sampled"):
            Z, G, row = model.sampled_tracking_loop(a, MU, c.Kd, c.Lambda, c.Ts, a_hat, c.delay_samples, damped=True)
            kp, kv, _ = model.pd_gains(c.Kd, c.Lambda, a_hat)
            out[name] = {"controller": sampled_controller(kp, kv, c.Ts, c.delay_samples),
                         "closed_loop": system(Z, G, row[None, :], parameters=dict(pars, Ts=c.Ts,
                                                                                     delay_samples=c.delay_samples),
                                               description="z[k+1] = A z[k] + B [rho_d, rho_d', rho_d''](k Ts), "
                                                           "theta3[k] = C z[k]")}
        else:
            A, G, row = model.tracking_loop(a, MU, c.Kd, c.Lambda, a_hat, damped=True)
            out[name] = {"closed_loop": system(A, G, row[None, :], parameters=pars,
                                               description="x' = A x + B [rho_d, rho_d', rho_d''], theta3 = C x, "
                                                           "x = [q, q'] of eq. (40)")}
    return out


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
        logs ``pd``, ``ff``, ``adaptive``; ``systems.json`` (:func:`systems`).
    """
    st = tracking.setup(options, data_dir, needs)
    P, a, periods, period = st.params, st.apparatus, st.periods, st.period
    c, traj = P.controller, P.trajectory
    runs = {law: tracking.simulate(a, c, traj, MU, law, periods) for law in LAWS}
    peak = {law: tracking.steady_peak(r, r.tip_error, period) for law, r in runs.items()}
    rms = {law: float(np.sqrt(np.mean(r.tip_error[r.t >= period] ** 2))) for law, r in runs.items()}
    fric = {}
    points = {"off": 0.0, **friction.grid(*P.choices.friction_range, a.b1)}
    for label, b in points.items():
        if label == "chosen":
            pk = peak
        else:
            af = friction.at(a, b)
            pk = {}
            for law in LAWS:
                r = tracking.simulate(af, c, traj, MU, law, periods)
                pk[law] = tracking.steady_peak(r, r.tip_error, period)
        fric[label] = {f"tip_error_peak_{law}_deg": float(np.degrees(pk[law])) for law in LAWS}
        fric[label]["adaptive_over_ff"] = pk["adaptive"] / pk["ff"]
        fric[label]["ff_improves_on_pd"] = pk["ff"] < 0.5 * pk["pd"]
        fric[label]["b"] = b
    rng = [k for k in points if k != "off"]  # the range, in grid order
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
        "friction_grid": [points[g] for g in rng],
        "adaptive_close_to_ff_over_range": [fric[g]["adaptive_over_ff"] <= NEARLY_AS_GOOD for g in rng],
        "ff_improves_on_pd_over_range": [fric[g]["ff_improves_on_pd"] for g in rng],
        "tip_error_peak_pd_deg_over_range": [fric[g]["tip_error_peak_pd_deg"] for g in rng],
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
                  "adaptive_close_to_ff_by_friction": "{off | <grid label>: bool}",
                  "friction_sensitivity": "{off | <grid label>: {b, peaks [deg], adaptive_over_ff, ff_improves_on_pd}}",
                  "friction_grid": "N m s/rad, b1 = b3 per grid point of parameters.yaml choices.friction_range",
                  "adaptive_close_to_ff_over_range": "per grid point", "ff_improves_on_pd_over_range": "per grid point",
                  "tip_error_peak_pd_deg_over_range": "deg, per grid point",
                  "tip_error_peak_pd_printed_s_deg": "deg, PD with s_mu = rho_mu' + Lambda rho~_mu as printed "
                                                     "(null: diverged)",
                  "periods": ""})
    series = tuple(tracking.series(law, r, law, MU, c.Ts) for law, r in runs.items())
    return Result(values=values, units=units, series=series, systems=systems(P))
