"""Shared body of the single-design results (third_order, full_order, h2_optimal)."""
from __future__ import annotations

from replicate.core.result import Result, Values
from replicate.forbes2011 import analysis

__all__ = ["design_result", "EVALUATE_UNITS", "RESPONSE_UNIT", "EVALUATION_UNIT", "ROBUSTNESS_MAP_UNIT"]

#: one closed-loop response of :func:`analysis.evaluate` (``nominal``, ``tip_mass_x1.5``)
RESPONSE_UNIT = ("{stable: bool, J2 [-], slowest_pole [1/s], overshoot_pct [%], settling_time [s] (2 % band; "
                 "null: not settled)}")
#: units of the keys :func:`analysis.evaluate` returns (SPR certificate: :func:`analysis.certify`);
#: the controller g maps y = rho_mu' [m/s] to u [N]
EVALUATE_UNITS = {
    "J2": "", "Kp": "N/m", "closed_loop_poles": "1/s [re, im]", "slowest_pole": "1/s", "dc_gain_db": "dB",
    "controller_order": "states",
    "hurwitz": "bool (controller Ac Hurwitz)",
    "min_re_g": "N s/m (min of Re g(j omega) on analysis.VERIFY_GRID)",
    "omega_min_re_g": "rad/s",
    "lim_w2_re_g": "N/(m s) (lim omega^2 Re g(j omega))",
    "spr_frequency": "bool (Definition 1 on analysis.VERIFY_GRID)",
    "kyp_feasible": "bool (KYP LMI (1a)-(1b) feasible)",
    "kyp_solver": "cvxpy solver name",
    "kyp_status": "solver status (or why the LMI was not run)",
    "spr_certified": "bool (spr_frequency and kyp_feasible)",
    "nominal": RESPONSE_UNIT, "tip_mass_x1.5": RESPONSE_UNIT,
}
#: one whole :func:`analysis.evaluate` dict, as an element of a list (table2 published / optimized)
EVALUATION_UNIT = ("{J2 [-], Kp [N/m], closed_loop_poles [1/s [re, im]], slowest_pole [1/s], dc_gain_db [dB], "
                   "controller_order, SPR certificate (min_re_g [N s/m], omega_min_re_g [rad/s], lim_w2_re_g "
                   "[N/(m s)], bools, kyp_solver, kyp_status), nominal and tip_mass_x1.5 " + RESPONSE_UNIT + "}")
#: :func:`analysis.robustness_map` as a summary value
ROBUSTNESS_MAP_UNIT = ("{tip_mass_factor [-], EI_factor [-], J2 [-] (rows: tip mass; null where unstable), "
                       "spectral_abscissa [1/s]}")


def design_result(P, M, Kp, Ac, Bc, Cc, extra: Values, *, status="ok", message="", provenance=None,
                  spr_key="spr_certified") -> Result:
    """Evaluate one controller (J2, poles, DC gain, SPR certificate, responses, robustness map).

    ``extra`` holds the design's own values with their units; ``spr_key`` names the SPR
    certificate (``is_spr`` for the H2 design, which is not meant to be SPR)."""
    ev, series, sysobj = analysis.evaluate(P, M, Kp, Ac, Bc, Cc)
    fm, fe, Jmap, sa = analysis.robustness_map(P, Kp, Ac, Bc, Cc)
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
    # approximately 7 s" (settling to the 2 % band of the tip position, analysis.response_metrics)
    v.add("rolloff_frequency", analysis.rolloff_frequency(Ac, Bc, Cc), "rad/s")
    v.add("settling_time_nominal", nom["settling_time"], "s")
    v.add("robustness_map", {"tip_mass_factor": fm.tolist(), "EI_factor": fe.tolist(), "J2": Jmap.tolist(),
                             "spectral_abscissa": sa.tolist()}, ROBUSTNESS_MAP_UNIT)
    return Result(v, status=status, message=message,
                  series=(analysis.to_series("responses", series),), systems=sysobj,
                  provenance=dict(provenance or {}, kyp_solver=analysis.KYP_SOLVER))
