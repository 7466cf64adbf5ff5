"""Shared machinery of the two-link design results (Forbes & Damaren 2011, Sec. 6):
setup from ``twolink.yaml``, SPR certification, frequency data for the figures, the
nonlinear tracking runs (nominal and link-2 payload x0.5 / x1.5) and ``systems.json``.
"""
from __future__ import annotations

import numpy as np

from replicate.core.h2 import closed_loop, spectral_abscissa
from replicate.runtime.parallel import default_workers, forked_map
from replicate.runtime.result import ComputeError, Series
from replicate.forbes2011 import time_response
from replicate.forbes2011.twolink import plant as gplant
from replicate.forbes2011.twolink import model as mdl
from replicate.forbes2011.twolink.params import load

__all__ = ["closed_loop", "spectral_abscissa", "Setup", "setup", "certify", "frequency_data", "track_all", "systems_entry", "PAYLOAD_SCALES",
           "ERROR_BAND"]

#: link-2 payload multipliers of the robustness runs (mass and inertia together)
PAYLOAD_SCALES = (1.0, 1.5, 0.5)
#: tip error band for the settling time [m]
ERROR_BAND = 1e-3


class Setup:
    """Parameters, arm, linear model (about theta_b), weights and SPR grid."""

    def __init__(self, data_dir, options=None):
        from replicate.forbes2011.twolink.params import grid_of

        options = dict(options or {})
        P = load(data_dir)
        if "horizon" in options:
            h = float(options["horizon"])
            if h < P.choices.tb_minus_ta:
                raise ComputeError(f"option horizon = {h} s is shorter than the slew ({P.choices.tb_minus_ta} s)")
            P = P.with_choices(horizon=h)
        self.P = P
        self.arm = P.arm()
        self.lin = mdl.linearize(self.arm, np.array(P.manoeuvre.theta_b), P.manoeuvre.mu)
        self.W = P.W()
        fam = options.get("weights_family", "position_noise")
        if fam == "torque_noise":
            # issue 12: the family used before (no Kp penalty): sigma_p = 0, all sigmas times option
            # 'weight_scale' (J2 is proportional to it; 1 / 0.857179 restores its Table 4 row 1 fit)
            from dataclasses import replace

            k = float(options.get("weight_scale", 1.0))
            self.W = replace(self.W, sigma_tau=k * self.W.sigma_tau, sigma_n=k * self.W.sigma_n, sigma_p=0.0)
        elif fam == "position_noise":
            from dataclasses import replace

            k = float(options.get("weight_scale", 1.0))
            self.W = replace(self.W, sigma_tau=k * self.W.sigma_tau, sigma_n=k * self.W.sigma_n,
                             sigma_p=k * self.W.sigma_p)
        else:
            raise ComputeError(f"option weights_family must be 'position_noise' or 'torque_noise', got {fam!r}")
        self.grid = grid_of(P.choices)
        #: forked worker processes of the independent design searches (option 'workers',
        #: else min(2, cores)) and of the slews (:func:`track_all`: option 'workers', else one
        #: per payload scale: three slews of equal cost on two cores end together after 1.5
        #: slew times, two workers need 2)
        try:
            self.workers = default_workers(options)
        except ValueError as exc:
            raise ComputeError(str(exc)) from None
        self.slew_workers = self.workers if "workers" in options else len(PAYLOAD_SCALES)

    def plant(self, Kp):
        return gplant.generalized_plant(self.lin, self.W, Kp)


def setup(data_dir, options=None) -> Setup:
    return Setup(data_dir, options)


def certify(Ac, Bc, Cc, Pgen=None, *, solver="CLARABEL") -> dict:
    """SPR certificate of G = Cc (sI - Ac)^-1 Bc (:func:`replicate.core.passivity.certify_spr`):
    frequency sweep (200 per decade over 1e-4..1e8 rad/s, never the optimizer's grid) and the
    KYP LMI (eqs. 1a-1b) with a named cvxpy solver, in the congruence-scaled balanced
    coordinates (``kyp_coordinates="balanced"``) and accepted a posteriori (a returned P with
    P > 0, Q > 0 and P B = C^T to 1e-9 is a certificate whatever the solver's status string
    says: "optimal_inaccurate" on the 10th-order Ritz controllers); plus closed-loop
    stability on the linear model when ``Pgen`` is given. Keys: ``spr_frequency`` =
    ``frequency_spr``, ``high_frequency_limit``, ``controller_hurwitz`` = ``hurwitz``,
    ``kyp_feasible`` (accepted), ``kyp_solver_says_feasible`` (the solver's verdict),
    ``spr_certified`` = ``spr``."""
    from replicate.core.passivity import certify_spr, default_grid

    c = certify_spr(Ac, Bc, Cc, default_grid(1e-4, 1e8, 200), kyp=True, kyp_solver=solver,
                    kyp_coordinates="balanced", kyp_accept="a_posteriori")
    ky = c.kyp
    out = {"spr_frequency": c.frequency_spr, "min_hermitian_part": c.min_hermitian_part,
           "min_hermitian_omega": c.omega_min, "high_frequency_limit": c.high_frequency_limit,
           "controller_hurwitz": c.hurwitz, "kyp_feasible": c.kyp_feasible,
           "kyp_solver_says_feasible": bool(ky.feasible),
           "kyp_solver": ky.solver, "kyp_status": ky.status,
           "kyp_min_eig_P": ky.min_eig_P, "kyp_min_eig_Q": ky.min_eig_Q, "kyp_equality_residual": ky.equality_residual,
           "kyp_realization": c.kyp_realization,
           "kyp_scaling": c.kyp_scaling}
    out["spr_certified"] = c.spr
    if Pgen is not None:
        cl = closed_loop(Pgen, Ac, Bc, Cc)
        out["closed_loop_spectral_abscissa"] = spectral_abscissa(cl.A)
        out["closed_loop_stable"] = bool(out["closed_loop_spectral_abscissa"] < 0)
    return out


def frequency_data(Ac, Bc, Cc, omega=None) -> dict:
    """Max singular value and minimum Hermitian part of G(j omega) (Figs. 9, 11, 13)."""
    from replicate.core.lti import freqresp
    from replicate.core.passivity import min_hermitian_part

    omega = np.logspace(-2, 6, 161) if omega is None else np.asarray(omega)
    G = freqresp(Ac, Bc, Cc, None, omega)
    return {"omega": omega.tolist(), "sigma_max": np.linalg.norm(G, ord=2, axis=(1, 2)).tolist(),
            "min_hermitian": min_hermitian_part(G).tolist()}


def _metrics(sim, t_slew_end) -> dict:
    e = np.linalg.norm(sim.rho - sim.rho_d, axis=1)
    late = sim.t >= t_slew_end
    out_band = np.nonzero(e > ERROR_BAND)[0]
    settle = float(sim.t[out_band[-1]]) if out_band.size else 0.0
    return {"peak_error": float(e.max()), "rms_error": float(np.sqrt(np.mean(e**2))),
            "final_error": float(e[-1]), "peak_error_after_slew": float(e[late].max()) if late.any() else None,
            "settling_time": settle if out_band.size == 0 or out_band[-1] < e.size - 1 else None,
            "peak_torque": np.abs(sim.tau).max(axis=0).tolist(),
            "peak_elastic": float(np.abs(sim.q[:, 2:]).max()),
            # residual motion once the slew has ended (rho_d' = 0 there): Secs. 6.1.1-6.3.1
            "residual_rate": time_response.rms_after(sim.t, sim.rho_dot, t_slew_end)}


def _track_one(args, sc):
    """One nonlinear slew of :func:`track_all` at link-2 payload scale ``sc``: ``(sc, sim, metrics)``."""
    from replicate.forbes2011.twolink.simulate import simulate

    S, Kp, Ac, Bc, Cc, G = args
    P = S.P
    ch, mv = P.choices, P.manoeuvre
    arm = S.arm if sc == 1.0 else P.arm(payload_scale=sc)
    lin = S.lin if sc == 1.0 else mdl.linearize(arm, np.array(mv.theta_b), mv.mu)
    Pg = gplant.generalized_plant(lin, S.W, Kp)
    cl = closed_loop(Pg, Ac, Bc, Cc)
    sim = simulate(arm, Kp, G, mu=mv.mu, theta_a=mv.theta_a, theta_b=mv.theta_b, ta=0.0, tb=ch.tb_minus_ta,
                   horizon=ch.horizon, method=ch.method, rtol=ch.rtol, atol=ch.atol, n_out=ch.n_out, jac=cl.A)
    if not sim.success:
        raise ComputeError(f"nonlinear simulation (payload x{sc}) failed: {sim.message}")
    m = _metrics(sim, ch.tb_minus_ta)
    m["linear_spectral_abscissa"] = spectral_abscissa(cl.A)
    m["linear_stable"] = bool(m["linear_spectral_abscissa"] < 0)
    m["J2_linear"] = gplant.j2(Pg, Ac, Bc, Cc)
    m["nfev"] = sim.nfev
    return sc, sim, m


def track_all(S: Setup, Kp, Ac, Bc, Cc, stem: str = "tracking", scales=PAYLOAD_SCALES, workers: int | None = None):
    """Nonlinear slew theta_a -> theta_b for each link-2 payload scale.

    The slews are independent and cost ~0.65 s each (the integrator, stability-limited), so they
    run in ``workers`` forked processes (default ``S.slew_workers``: option 'workers', else one
    per scale);
    each slew is a pure function of its inputs, so the results do not depend on ``workers``
    (tested). Returns ``(series, metrics)``: one Series per run (``<stem>`` nominal,
    ``<stem>_payload150`` / ``<stem>_payload050``) and a dict of tracking summaries keyed by scale.
    """
    from replicate.core.lti import System

    ch = S.P.choices
    args = (S, np.asarray(Kp), np.asarray(Ac), np.asarray(Bc), np.asarray(Cc), System(Ac, Bc, Cc))
    runs = forked_map(_track_one, scales, S.slew_workers if workers is None else workers, args)
    series, metrics = [], {}
    for sc, sim, m in runs:
        arm = S.arm if sc == 1.0 else S.P.arm(payload_scale=sc)
        name = stem if sc == 1.0 else f"{stem}_payload{int(round(sc * 100)):03d}"
        n1 = arm.n1
        channels = {
            "/joints": {"theta": sim.q[:, :2], "theta_d": sim.theta_d, "theta_dot": sim.qd[:, :2]},
            "/tip": {"rho": sim.rho, "rho_d": sim.rho_d, "rho_dot": sim.rho_dot, "rho_d_dot": sim.rho_d_dot,
                    "rho_mu": sim.rho_mu, "error_norm": np.linalg.norm(sim.rho - sim.rho_d, axis=1)},
            "/elastic": {"q_e1": sim.q[:, 2:2 + n1], "q_e2": sim.q[:, 2 + n1:], "q_e1_dot": sim.qd[:, 2:2 + n1],
                        "q_e2_dot": sim.qd[:, 2 + n1:]},
            "/torques": {"tau": sim.tau, "tau_ff": sim.tau_ff, "tau_fb": sim.tau - sim.tau_ff},
            "/controller": {"x_c": sim.xc},
        }
        units = {"theta": "rad", "theta_d": "rad", "theta_dot": "rad/s", "rho": "m", "rho_d": "m", "rho_dot": "m/s",
                 "rho_d_dot": "m/s", "rho_mu": "m", "error_norm": "m", "q_e1": "m", "q_e2": "m",
                 "q_e1_dot": "m/s", "q_e2_dot": "m/s", "tau": "N m", "tau_ff": "N m", "tau_fb": "N m", "x_c": "a.u."}
        notes = {"q_e1": "elastic coordinates of link 1, unit-mean-square mode basis",
                 "q_e2": "elastic coordinates of link 2, unit-mean-square mode basis",
                 "x_c": "state of the controller realization (Ac, Bc, Cc): arbitrary units (a.u.), fixed by the "
                        "realization"}
        series.append(Series(name, sim.t, channels, units, descriptions=notes,
                             solver={"method": ch.method, "rtol": ch.rtol, "atol": ch.atol,
                                     "jacobian": "linearized closed loop about theta_b", "nfev": sim.nfev,
                                     "payload_scale": sc, "horizon": ch.horizon, "tb_minus_ta": ch.tb_minus_ta}))
        metrics[f"{sc:g}"] = m
    return series, metrics


def systems_entry(Pgen, Kp, Ac, Bc, Cc) -> dict:
    """``{plant, controller, closed_loop}``, each ``{A, B, C, D}`` (``systems.schema.json``, the
    single-link format): the generalized plant with the Kp loop closed (``parameters.Kp``
    [N/m], 2 x 2), the controller ``u = -G y`` and the closed loop w -> z."""
    from replicate.io.systems import controller, generalized_plant, system

    cl = closed_loop(Pgen, Ac, Bc, Cc)
    note = ("A is the linearized arm about theta_b with the Kp loop closed: A = A_lin - B2 Kp C_mu_pos; "
            "state x = [theta (2), q_e (4), theta' (2), q_e' (4)]; w = [w1 (joint torques), w2 (noise)]; "
            "u = J_theta^-T tau; y = rho_mu' + sigma_n w2; z = [q_p rho_tip; q_v rho_tip'; r u]")
    return {"plant": generalized_plant(Pgen, parameters={"Kp": np.asarray(Kp, dtype=float)}, description=note),
            "controller": controller(Ac, Bc, Cc),
            "closed_loop": system(cl.A, cl.B, cl.C, cl.D)}


def flatten_tracking(metrics: dict) -> dict:
    """Summary keys from :func:`track_all` metrics (SI)."""
    out = {}
    for sc, m in metrics.items():
        tag = "" if sc == "1" else f"_payload_x{sc}"
        for k in ("peak_error", "rms_error", "final_error", "settling_time", "peak_torque", "linear_stable",
                  "J2_linear", "peak_elastic", "residual_rate"):
            out[f"tracking{tag}_{k}"] = m[k]
    out["tracking_stable_all_payloads"] = bool(all(m["linear_stable"] and m["final_error"] <= m["peak_error"]
                                                   for m in metrics.values()))
    return out


TRACKING_UNITS = {"peak_error": "m", "rms_error": "m", "final_error": "m",
                  "settling_time": "s (last exit from the 1 mm band; null: not settled within the horizon)",
                  "peak_torque": "N m (joint 1, joint 2)", "linear_stable": "", "J2_linear": "",
                  "peak_elastic": "m", "residual_rate": "m/s (x, y): RMS of the tip rate from t_b to the horizon"}


def tracking_units(metrics: dict) -> dict:
    out = {}
    for sc in metrics:
        tag = "" if sc == "1" else f"_payload_x{sc}"
        for k, u in TRACKING_UNITS.items():
            out[f"tracking{tag}_{k}"] = u
    out["tracking_stable_all_payloads"] = ("for payload x1, x1.5, x0.5: linearized closed loop Hurwitz and the "
                                           "nonlinear tip error at the horizon below its peak (bounded, decaying)")
    return out
