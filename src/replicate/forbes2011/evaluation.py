"""What every single-link design result reports (Forbes & Damaren 2011, Sec. 5): J2,
closed-loop poles, controller DC gain, an SPR certificate (independent frequency sweep
plus KYP LMI), the time response from the Sec. 5 initial condition, the tip-mass x1.5
perturbation, the robustness map and the ``systems.json`` object.
"""
from __future__ import annotations

import numpy as np

from replicate.core import passivity
from replicate.core.h2 import UnstableError, closed_loop, h2_norm, spectral_abscissa
from replicate.core.lti import freqresp
from replicate.runtime.result import Result, Series, Values, system_dict
from replicate.forbes2011 import model as mdl

__all__ = ["certify", "time_response", "response_metrics", "systems_object", "evaluate", "robustness_map",
           "VERIFY_GRID", "KYP_SOLVER", "to_series", "design_result", "EVALUATE_UNITS", "RESPONSE_UNIT", "EVALUATION_UNIT", "ROBUSTNESS_MAP_UNIT"]

#: independent SPR verification grid [rad/s] (never the optimizer's grid)
VERIFY_GRID = (1e-4, 1e7, 200)
KYP_SOLVER = "CLARABEL"


def certify(Ac, Bc, Cc, *, solver: str = KYP_SOLVER) -> dict:
    """SPR certificate (:func:`replicate.core.passivity.certify_spr`): frequency sweep on
    :data:`VERIFY_GRID` (Definition 1) and KYP feasibility (eqs. (1a)-(1b)) with a named
    cvxpy solver, skipped when the sweep already found ``Re g(jw) < 0``. ``spr_certified``
    needs both. Keys: ``min_re_g`` = ``min_hermitian_part``, ``omega_min_re_g`` =
    ``omega_min``, ``lim_w2_re_g`` = ``high_frequency_limit``, ``spr_frequency`` =
    ``frequency_spr``, ``spr_certified`` = ``spr``."""
    c = passivity.certify_spr(Ac, Bc, Cc, passivity.default_grid(*VERIFY_GRID), kyp=True, kyp_solver=solver,
                              kyp_skip_if_disproved=True)
    return {"hurwitz": c.hurwitz, "min_re_g": c.min_hermitian_part, "omega_min_re_g": c.omega_min,
            "lim_w2_re_g": c.high_frequency_limit, "spr_frequency": c.frequency_spr, "kyp_feasible": c.kyp_feasible,
            "kyp_solver": c.kyp_solver, "kyp_status": c.kyp_status, "spr_certified": c.spr}


def time_response(A, x0, t_final, dt, rows: dict) -> tuple[np.ndarray, dict]:
    """Free response ``x(t) = exp(A t) x0`` by exact stepping; ``rows`` maps names to output rows."""
    from scipy.linalg import expm

    n = int(round(t_final / dt))
    t = np.arange(n + 1) * dt
    Phi = expm(A * dt)
    X = np.empty((t.size, A.shape[0]))
    x = np.asarray(x0, dtype=float)
    for k in range(t.size):
        X[k] = x
        x = Phi @ x
    return t, {name: X @ np.asarray(r, dtype=float).ravel() for name, r in rows.items()}


def response_metrics(t, y, band=0.02) -> dict:
    """Regulation from y(0) to 0: overshoot = max(-y)/|y(0)| [%] (y(0) > 0), settling
    time [s] = last time |y| exceeds band*|y(0)| (null if not settled in the horizon)."""
    y0 = abs(y[0])
    over = float(max(0.0, -np.min(y)) / y0 * 100) if y0 > 0 else 0.0
    out = np.nonzero(np.abs(y) > band * y0)[0]
    ts = float(t[out[-1] + 1]) if out.size and out[-1] + 1 < t.size else (0.0 if not out.size else None)
    return {"overshoot_pct": over, "settling_time": ts}


def systems_object(P, Kp: float, Ac, Bc, Cc) -> dict:
    """``{plant, controller, closed_loop}``, each ``{A, B, C, D}`` (``systems.schema.json``):
    the generalized plant of eq. (4) with the Kp loop closed (``parameters.Kp`` [N/m]), the
    controller ``u = -G y`` and the closed loop w -> z."""
    from replicate.io.systems import controller, generalized_plant

    cl = closed_loop(P, Ac, Bc, Cc)
    return {"plant": generalized_plant(P, parameters={"Kp": float(Kp)}),
            "controller": controller(Ac, Bc, Cc),
            "closed_loop": system_dict(cl.A, cl.B, cl.C, cl.D)}


def evaluate(Pm, M, Kp: float, Ac, Bc, Cc, *, certify_spr: bool = True, ctrl_fn=None) -> tuple[dict, dict, dict]:
    """Summary numbers, time responses (nominal and tip mass x factor) and systems object.

    ``ctrl_fn(model, Kp) -> (Ac, Bc, Cc)`` rebuilds the controller on a perturbed plant
    only for designs defined by the plant (none here: controllers are fixed hardware,
    so the perturbed loops reuse Ac, Bc, Cc).
    """
    G = M.plant(Kp)
    cl = closed_loop(G, Ac, Bc, Cc)
    try:
        J = h2_norm(cl.A, cl.B, cl.C)
    except UnstableError:
        J = None
    poles = np.linalg.eigvals(cl.A)
    poles = poles[np.lexsort((poles.imag, poles.real))]
    dc = float(-(np.atleast_2d(Cc) @ np.linalg.solve(np.atleast_2d(Ac), np.atleast_2d(Bc)))[0, 0])
    out = {"J2": J, "Kp": float(Kp), "closed_loop_poles": [[float(z.real), float(z.imag)] for z in poles],
           "slowest_pole": float(-spectral_abscissa(cl.A)), "dc_gain_db": float(20 * np.log10(abs(dc))),
           "controller_order": int(np.atleast_2d(Ac).shape[0])}
    if certify_spr:
        out.update(certify(Ac, Bc, Cc))
    R = Pm.robustness
    series = {}
    for tag, factor in (("nominal", 1.0), ("tip_mass_x%.2g" % R.tip_mass_factor, R.tip_mass_factor)):
        link = Pm.link.scaled(tip_mass=factor)
        Gp = mdl.generalized_plant(link, Pm.disc, Pm.mu, Kp, Pm.weights, basis_link=Pm.link)
        clp = closed_loop(Gp, Ac, Bc, Cc)
        A_, _, C2, tip_pos, tip_rate, _ = mdl.plant_state_space(link, Pm.disc, Pm.mu, Kp, basis_link=Pm.link)
        nc = np.atleast_2d(Ac).shape[0]
        N = A_.shape[0]
        x0 = np.concatenate([mdl.initial_state(link, Pm.disc, Pm.rho0, Pm.rhodot0), np.zeros(nc)])
        rho_mu_row = np.concatenate([C2[0, N // 2:], np.zeros(N // 2)])
        rows = {"rho": np.concatenate([tip_pos[0], np.zeros(nc)]), "rhodot": np.concatenate([tip_rate[0], np.zeros(nc)]),
                "rho_mu": np.concatenate([rho_mu_row, np.zeros(nc)]),
                "u": np.concatenate([-Kp * rho_mu_row, -np.atleast_2d(Cc)[0]])}
        stable = spectral_abscissa(clp.A) < 0
        t, y = time_response(clp.A, x0, R.t_final, R.dt, rows)
        met = response_metrics(t, y["rho"])
        try:
            Jp = h2_norm(clp.A, clp.B, clp.C)
        except UnstableError:
            Jp = None
        out[tag] = {"stable": bool(stable), "J2": Jp, "slowest_pole": float(-spectral_abscissa(clp.A)), **met}
        series[tag] = (t, y)
    return out, series, systems_object(G, Kp, Ac, Bc, Cc)


def robustness_map(Pm, Kp: float, Ac, Bc, Cc):
    """Closed-loop stability and J2 over the (tip mass, EI) multiplier grid of
    ``parameters.yaml`` (robustness.map_*); the controller and Kp are kept fixed and the
    perturbed plant keeps the nominal assumed modes (only M and K change).

    Returns tip-mass factors, EI factors, J2 grid (None where unstable), spectral abscissa grid.
    """
    R = Pm.robustness
    fm = np.logspace(np.log10(R.map_tip_mass[0]), np.log10(R.map_tip_mass[1]), R.map_points)
    fe = np.logspace(np.log10(R.map_EI[0]), np.log10(R.map_EI[1]), R.map_points)
    J = np.full((fm.size, fe.size), np.nan)
    sa = np.zeros_like(J)
    for i, a in enumerate(fm):
        for j, b in enumerate(fe):
            G = mdl.generalized_plant(Pm.link.scaled(a, b), Pm.disc, Pm.mu, Kp, Pm.weights, basis_link=Pm.link)
            cl = closed_loop(G, Ac, Bc, Cc)
            sa[i, j] = spectral_abscissa(cl.A)
            if sa[i, j] < 0:
                J[i, j] = h2_norm(cl.A, cl.B, cl.C)
    return fm, fe, J, sa



def to_series(name: str, responses: dict) -> Series:
    """One MCAP file: topic per design label (``topic_name``: ``n5_tip_mass_x1.5`` ->
    ``/n5_tip_mass_x1p5``), fields rho [m], rhodot [m/s], rho_mu [m], u [N]."""
    from replicate.io.mcaplog import topic_name

    labels = list(responses)
    t = responses[labels[0]][0]
    channels = {topic_name(lab): {k: np.asarray(v) for k, v in responses[lab][1].items()} for lab in labels}
    return Series(name, t, channels, units={"rho": "m", "rhodot": "m/s", "rho_mu": "m", "u": "N"},
                  solver={"method": "exact matrix exponential (free response)", "dt": float(t[1] - t[0])})


def rolloff_frequency(Ac, Bc, Cc, omega=None) -> float:
    """Lowest frequency [rad/s] above which the controller gain |g(jw)| (max singular value)
    is non-increasing on ``omega`` (default 1e-2..1e6 rad/s, 100 points per decade): where
    the roll-off of Secs. 5.1.1 and 5.3.1 ("rolls off after 100 rad/s") begins."""
    omega = np.logspace(-2, 6, 801) if omega is None else np.asarray(omega, dtype=float)
    G = np.linalg.norm(freqresp(Ac, Bc, Cc, None, omega), ord=2, axis=(1, 2))
    up = np.nonzero(np.diff(G) > 1e-12 * G[:-1])[0]
    return float(omega[up[-1] + 1]) if up.size else float(omega[0])


#: one closed-loop response of :func:`evaluate` (``nominal``, ``tip_mass_x1.5``)
RESPONSE_UNIT = ("{stable: bool, J2 [-], slowest_pole [1/s], overshoot_pct [%], settling_time [s] (2 % band; "
                 "null: not settled)}")
#: units of the keys :func:`evaluate` returns (SPR certificate: :func:`certify`);
#: the controller g maps y = rho_mu' [m/s] to u [N]
EVALUATE_UNITS = {
    "J2": "", "Kp": "N/m", "closed_loop_poles": "1/s [re, im]", "slowest_pole": "1/s", "dc_gain_db": "dB",
    "controller_order": "states",
    "hurwitz": "bool (controller Ac Hurwitz)",
    "min_re_g": "N s/m (min of Re g(j omega) on evaluation.VERIFY_GRID)",
    "omega_min_re_g": "rad/s",
    "lim_w2_re_g": "N/(m s) (lim omega^2 Re g(j omega))",
    "spr_frequency": "bool (Definition 1 on evaluation.VERIFY_GRID)",
    "kyp_feasible": "bool (KYP LMI (1a)-(1b) feasible)",
    "kyp_solver": "cvxpy solver name",
    "kyp_status": "solver status (or why the LMI was not run)",
    "spr_certified": "bool (spr_frequency and kyp_feasible)",
    "nominal": RESPONSE_UNIT, "tip_mass_x1.5": RESPONSE_UNIT,
}
#: one whole :func:`evaluate` dict, as an element of a list (table2 published / optimized)
EVALUATION_UNIT = ("{J2 [-], Kp [N/m], closed_loop_poles [1/s [re, im]], slowest_pole [1/s], dc_gain_db [dB], "
                   "controller_order, SPR certificate (min_re_g [N s/m], omega_min_re_g [rad/s], lim_w2_re_g "
                   "[N/(m s)], bools, kyp_solver, kyp_status), nominal and tip_mass_x1.5 " + RESPONSE_UNIT + "}")
#: :func:`robustness_map` as a summary value
ROBUSTNESS_MAP_UNIT = ("{tip_mass_factor [-], EI_factor [-], J2 [-] (rows: tip mass; null where unstable), "
                       "spectral_abscissa [1/s]}")


def design_result(P, M, Kp, Ac, Bc, Cc, extra: Values, *, status="ok", message="", provenance=None,
                  spr_key="spr_certified") -> Result:
    """Evaluate one controller (J2, poles, DC gain, SPR certificate, responses, robustness map).

    ``extra`` holds the design's own values with their units; ``spr_key`` names the SPR
    certificate (``is_spr`` for the H2 design, which is not meant to be SPR)."""
    ev, series, sysobj = evaluate(P, M, Kp, Ac, Bc, Cc)
    fm, fe, Jmap, sa = robustness_map(P, Kp, Ac, Bc, Cc)
    ev = dict(ev)
    ev[spr_key] = ev.pop("spr_certified")
    v = Values()
    v.update(ev, dict(EVALUATE_UNITS, **{spr_key: EVALUATE_UNITS["spr_certified"]}))
    v.extend(extra)
    # Sec. 5.1.1 (Fig. 3): with the tip mass x1.5 "the system is regulated to zero, although there is
    # a slight increase in the amount of overshoot and settling time" (flat keys for published rows)
    nom, pert = v["nominal"], v["tip_mass_x1.5"]
    v.add("tip_mass_x1.5_stable", bool(pert["stable"]), "bool (closed loop Hurwitz with the tip mass x1.5)")
    v.add("tip_mass_x1.5_overshoot_increases", bool(pert["overshoot_pct"] > nom["overshoot_pct"]),
          "bool (overshoot tip mass x1.5 > nominal)")
    ts = [float("inf") if d["settling_time"] is None else d["settling_time"] for d in (nom, pert)]  # null: not settled
    v.add("tip_mass_x1.5_settling_increases", bool(ts[1] > ts[0]), "bool (settling time tip mass x1.5 > nominal)")
    # Secs. 5.1.1, 5.3.1: "each controller rolls off after 100 rad/s"; Sec. 5.1.1: "comes to rest after
    # approximately 7 s" (settling to the 2 % band of the tip position, response_metrics)
    v.add("rolloff_frequency", rolloff_frequency(Ac, Bc, Cc), "rad/s")
    v.add("settling_time_nominal", nom["settling_time"], "s")
    v.add("robustness_map", {"tip_mass_factor": fm.tolist(), "EI_factor": fe.tolist(), "J2": Jmap.tolist(),
                             "spectral_abscissa": sa.tolist()}, ROBUSTNESS_MAP_UNIT)
    return Result(v, status=status, message=message,
                  series=(to_series("responses", series),), systems=sysobj,
                  provenance=dict(provenance or {}, kyp_solver=KYP_SOLVER))
