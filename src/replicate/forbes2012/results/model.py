"""Result ``model``: natural frequencies of the printed and the calibrated link, modal
residues of eq. (5) at mu = 0.6, the largest passive mu per mode, and the PR premise of
g1* (Forbes 2012, Sec. II-A, V-A, V-B)."""
from __future__ import annotations

import numpy as np

from replicate.core.lti import poles
from replicate.core.noncollocation import mass_ratio_bound
from replicate.runtime.result import Result, system_dict
from replicate.forbes2012 import model
from replicate.forbes2012.model import binding_limit, pr_premise
from replicate.forbes2012.design import plants
from replicate.forbes2012.params import load

__all__ = ["compute"]


def compute(options, data_dir) -> Result:
    """Natural frequencies of the printed and the calibrated link, modal residues of
    eq. (5) at mu, the largest passive mu per mode and the PR premise of g1* (Secs. II-A,
    V-A, V-B).

    Parameters
    ----------
    options : dict
        Unused (the result has no options).
    data_dir : Path
        ``data/forbes2012/``: ``parameters.yaml`` (beam, loop, H2 weights, hybrid design,
        testbed).

    Returns
    -------
    Result
        Geometry [m, kg, kg m^2], natural frequencies [rad/s], modal residues [1/kg], the
        passivity limits of mu and the PR premise of g1* (printed and calibrated model);
        ``systems.json`` (g1*, g1, gp).
    """
    P = load(data_dir)
    mu, n = P.loop.mu, P.loop.n_modes
    bp, bc = P.beam_printed(), P.beam()
    w_printed = model.natural_frequencies(bp, n)
    w_cal = model.natural_frequencies(bc, n)
    res_c = model.modal_residues(bc, mu)
    pl = plants(P)
    omega = np.logspace(-2, 4, 20001)
    prem = pr_premise(pl.g1star, omega)
    # the same premise on the printed geometry with handbook steel (no link calibration)
    prem_printed = pr_premise(plants(P, beam=bp).g1star, omega)
    lim_c, lim_p = model.mu_passive_limits(bc, n), model.mu_passive_limits(bp, n)
    bind_c, bind_p = binding_limit(lim_c), binding_limit(lim_p)
    # resonances of g1* (with the proportional loop closed): the paper's 19.6 and 66.0 rad/s
    poles_g1star = poles(pl.g1star)
    wn = np.sort(np.abs(poles_g1star[poles_g1star.imag > 0]))
    M, _, Jt, _ = model.fe_matrices(bc)
    # the mass-ratio bound of [14] (Sec. V-A: "guided by the theoretical developments of [14] mu
    # was found to be approximately 0.4"): M_nc and M_t off the mass matrix of eq. (1)
    # (model.mass_ratio_masses), on the printed inertias (no J_p: not printed) and on the calibrated link
    mnc_p, mt_p = model.mass_ratio_masses(bp)
    mass_ratio = {
        "mu_star_mass_ratio_printed": mass_ratio_bound(mnc_p, mt_p),
        "mu_star_mass_ratio_printed_link_noncollocated": mass_ratio_bound(*model.mass_ratio_masses(bp, "noncollocated")),
        "mu_star_mass_ratio": mass_ratio_bound(*model.mass_ratio_masses(bc)),
        "mass_ratio_M_nc_printed": mnc_p, "mass_ratio_M_t_printed": mt_p,
    }
    # every solution of the link calibration (parameters.yaml link_solutions, issue 30 item 3): its
    # modes and passive limits recomputed here from the stored parameters
    from replicate.forbes2012.link_solutions import describe, solution_beam, stored

    sols = []
    for sol in stored(data_dir)["solutions"]:
        d = describe(P, sol["EI_factor"], sol["payload_rotary_inertia"], sol["hub_inertia"], n)
        b = solution_beam(P, sol["EI_factor"], sol["payload_rotary_inertia"], sol["hub_inertia"])
        lim = binding_limit(d["mu_passive_limit"])[0]
        sols.append({"name": sol["name"], "primary": bool(sol["primary"]), "hub_inertia": sol["hub_inertia"],
                     "EI_factor": sol["EI_factor"], "payload_rotary_inertia": sol["payload_rotary_inertia"], **d,
                     "mu_passive_limit_binding": lim, "passive_at_mu": bool(lim is None or lim > mu),
                     "mu_star_mass_ratio": mass_ratio_bound(*model.mass_ratio_masses(b))})
    values = {
        "link_solutions": sols,
        **mass_ratio,
        "natural_frequencies_printed": w_printed.tolist(),
        "natural_frequencies": w_cal.tolist(),
        "mu_passive_limit": lim_c,
        "mu_passive_limit_printed": lim_p,
        "mu_passive_limit_binding": bind_c[0], "mu_passive_limit_binding_mode": bind_c[1],
        "mu_passive_limit_binding_printed": bind_p[0], "mu_passive_limit_binding_mode_printed": bind_p[1],
        "modal_residues": res_c[:1 + n].tolist(),
        "modal_residues_printed": model.modal_residues(bp, mu)[:1 + n].tolist(),
        "g1star_loop_frequencies": wn.tolist(),
        "g1star_min_re": prem["min_re"],
        "g1star_min_re_freq": prem["omega_min_re"],
        "g1star_is_pr": bool(prem["min_re"] >= 0 and prem["stable"]),
        "g1star_stable": prem["stable"],
        "g1star_min_re_printed": prem_printed["min_re"],
        "g1star_is_pr_printed": bool(prem_printed["min_re"] >= 0 and prem_printed["stable"]),
        "all_residues_nonnegative": bool(np.all(res_c[:1 + n] >= 0)),
        "M_thetatheta": float(M[0, 0]),
        "rigid_modified_mass": float(M[0, 0] / Jt**2),
        # design inputs as used (echoed so published.yaml can check every printed number)
        "mu": mu, "Kp": P.loop.Kp, "omega_f": P.loop.omega_f, "zeta_f": P.loop.zeta_f,
        "link_length": P.link.length, "link_thickness": P.link.thickness, "link_height": P.link.height,
        "payload_mass": P.link.payload_mass, "hub_inertia": P.link.hub_inertia,
    }
    units = {
        "link_solutions": ("per solution of the link calibration (parameters.yaml link_solutions): name, primary, hub "
                           "inertia kg m^2, EI_factor -, payload rotary inertia kg m^2, free modes rad/s, per-mode passive "
                           "mu (null: every mu), the binding one, whether g1* is passive at the mu used, [14]'s bound"),
        "mu_star_mass_ratio_printed": "- (mu* = min eig of M_nc vs M_t, eq. (24) of [14]; printed inertias, link inertia collocated)",
        "mu_star_mass_ratio_printed_link_noncollocated": "- (the same with the link's rigid inertia counted in M_nc)",
        "mu_star_mass_ratio": "- (calibrated link, payload rotary inertia in M_co)",
        "mass_ratio_M_nc_printed": "kg (payload point mass: the theta-theta entry of its mass block over J_theta^2)",
        "mass_ratio_M_t_printed": "kg (M_thetatheta / J_theta^2)",
        "natural_frequencies_printed": "rad/s (free hub, printed geometry, handbook steel)",
        "natural_frequencies": "rad/s (free hub, calibrated model used by every result)",
        "mu_passive_limit": "- (per flexible mode; null: passive for every mu)",
        "mu_passive_limit_printed": "- (printed-geometry model)",
        "mu_passive_limit_binding": "- (smallest finite per-mode limit: g1* is PR only for mu below it)",
        "mu_passive_limit_binding_mode": "- (1-based flexible mode that binds)",
        "mu_passive_limit_binding_printed": "- (printed-geometry model)",
        "mu_passive_limit_binding_mode_printed": "- (printed-geometry model)",
        "g1star_min_re_printed": "m/(N s) (printed geometry, handbook steel, same loop and damping)",
        "g1star_is_pr_printed": "bool",
        "modal_residues": "1/kg (c_alpha b_alpha of eq. (5) at mu; rigid term first)",
        "modal_residues_printed": "1/kg", "g1star_loop_frequencies": "rad/s (|poles| of g1*, Kp loop closed)",
        "g1star_min_re": "m/(N s)", "g1star_min_re_freq": "rad/s", "g1star_is_pr": "bool", "g1star_stable": "bool",
        "all_residues_nonnegative": "bool", "M_thetatheta": "kg m^2", "rigid_modified_mass": "kg (M_thth / J_th^2)",
        "mu": "-", "Kp": "N/m", "omega_f": "rad/s", "zeta_f": "-", "link_length": "m", "link_thickness": "m",
        "link_height": "m", "payload_mass": "kg", "hub_inertia": "kg m^2",
    }
    systems = {"g1star": system_dict(pl.g1star.A, pl.g1star.B, pl.g1star.C, pl.g1star.D),
               "g1": system_dict(pl.g1.A, pl.g1.B, pl.g1.C, pl.g1.D),
               "gp": system_dict(pl.gp.A, pl.gp.B, pl.gp.C, pl.gp.D)}
    return Result(values=values, units=units, systems=systems,
                  provenance={"model": "Hermite FE beam, modal truncation", "n_elements": bc.n_elements})
