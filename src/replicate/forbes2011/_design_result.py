"""Shared body of the single-design results (third_order, full_order, h2_optimal)."""
from __future__ import annotations

from replicate.core.result import Result
from replicate.forbes2011 import analysis

__all__ = ["design_result"]


def design_result(P, M, Kp, Ac, Bc, Cc, extra: dict, *, status="ok", message="", provenance=None,
                  spr_key="spr_certified") -> Result:
    """Evaluate one controller (J2, poles, DC gain, SPR certificate, responses, robustness map)."""
    v, series, sysobj = analysis.evaluate(P, M, Kp, Ac, Bc, Cc)
    fm, fe, Jmap, sa = analysis.robustness_map(P, Kp, Ac, Bc, Cc)
    v = dict(v)
    v[spr_key] = v.pop("spr_certified") if spr_key != "spr_certified" else v["spr_certified"]
    v.update(extra)
    # Sec. 5.1.1 (Fig. 3): with the tip mass x1.5 "the system is regulated to zero, although there is
    # a slight increase in the amount of overshoot and settling time" (flat keys for published rows)
    nom, pert = v["nominal"], v["tip_mass_x1.5"]
    v["tip_mass_x1.5_stable"] = bool(pert["stable"])
    v["tip_mass_x1.5_overshoot_increases"] = bool(pert["overshoot_pct"] > nom["overshoot_pct"])
    ts = [float("inf") if d["settling_time"] is None else d["settling_time"] for d in (nom, pert)]  # null: not settled
    v["tip_mass_x1.5_settling_increases"] = bool(ts[1] > ts[0])
    # Secs. 5.1.1, 5.3.1: "each controller rolls off after 100 rad/s"; Sec. 5.1.1: "comes to rest after
    # approximately 7 s" (settling to the 2 % band of the tip position, analysis.response_metrics)
    v["rolloff_frequency"] = analysis.rolloff_frequency(Ac, Bc, Cc)
    v["settling_time_nominal"] = nom["settling_time"]
    v["robustness_map"] = {"tip_mass_factor": fm.tolist(), "EI_factor": fe.tolist(), "J2": Jmap.tolist(),
                           "spectral_abscissa": sa.tolist()}
    units = {"J2": "", "Kp": "N/m", "rolloff_frequency": "rad/s", "settling_time_nominal": "s", "slowest_pole": "1/s", "dc_gain_db": "dB",
             "closed_loop_poles": "1/s [re, im]", "robustness_map": "J2 null where unstable"}
    return Result(v, units, status=status, message=message,
                  series=(analysis.to_series("responses", series),), systems=sysobj,
                  provenance=dict(provenance or {}, kyp_solver=analysis.KYP_SOLVER))
