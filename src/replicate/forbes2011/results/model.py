"""Result ``model``: natural frequencies of the discretized link, their convergence with
the number of elastic coordinates (and the J2 of the printed Table 2 controllers under
each), and the premise of Sec. 3.2 of Forbes & Damaren 2011: u -> rho_mu' is PR at
mu = 0.8 and not at mu = 1 (poles/zeros, Re g(jw) on a grid with light damping, KYP)."""
from __future__ import annotations

from dataclasses import replace

import numpy as np

from replicate.core.passivity import certify_spr, default_grid, kyp_certificate
from replicate.runtime.result import Result, Values
from replicate.forbes2011 import controllers
from replicate.forbes2011 import optimize
from replicate.forbes2011 import model as mdl
from replicate.forbes2011.params import load

__all__ = ["compute", "premise"]


def premise(P, mu: float) -> dict:
    """PR test of u -> rho_mu' with the Kp loop of Table 2 row 5 closed (Kp does not alter passivity)."""
    Kp = P.table2[-1].Kp
    A, B, C, *_ = mdl.plant_state_space(P.link, P.disc, mu, Kp)
    poles = np.sort(np.abs(np.linalg.eigvals(A).imag))[::2]
    from scipy.linalg import eigvals

    n = A.shape[0]
    R = np.block([[A, B], [C, np.zeros((1, 1))]])
    E = np.block([[np.eye(n), np.zeros((n, 1))], [np.zeros((1, n + 1))]])
    z = eigvals(R, E)
    z = z[np.isfinite(z) & (np.abs(z) < 1e8)]
    zeros = np.sort(np.abs(z.imag))
    zeros = np.concatenate([zeros[zeros < 1e-6][:1], zeros[zeros >= 1e-6][::2]])
    zr = float(np.max(np.abs(z.real))) if z.size else 0.0
    k = float((C @ B)[0, 0])  # high-frequency gain of the relative-degree-one rate output
    # PR for a lossless SISO system: poles and zeros on the jw axis, interlacing, positive gain
    seq = sorted([(w, "p") for w in poles] + [(w, "z") for w in zeros])
    interlace = zr < 1e-6 and all(seq[i][1] != seq[i + 1][1] for i in range(len(seq) - 1))
    Ad, Bd, Cd, *_ = mdl.plant_state_space(P.link, P.disc, mu, Kp, zeta=P.premise_damping)
    f = certify_spr(Ad, Bd, Cd, default_grid(1e-2, 1e4, 400))
    kyp = kyp_certificate(A, B, C, strict=False)
    return {"mu": mu, "pole_frequencies": poles.tolist(), "zero_frequencies": zeros.tolist(),
            "zeros_off_axis": float(zr), "gain_positive": bool(k > 0), "interlacing": bool(interlace),
            "min_re_g_damped": f.min_hermitian_part, "omega_min_re_g_damped": f.omega_min,
            "kyp_pr_feasible": kyp.feasible, "kyp_status": kyp.status, "kyp_solver": kyp.solver,
            "is_pr": bool(interlace and k > 0 and f.min_hermitian_part >= -1e-9 and kyp.feasible)}


def compute(options, data_dir) -> Result:
    """Natural frequencies, their convergence with the number of elastic coordinates
    and the PR premise of Sec. 3.2 (u -> rho_mu' PR at mu = 0.8, not at mu = 1).

    Parameters
    ----------
    options : dict
        Unused (the result has no options).
    data_dir : Path
        ``data/forbes2011/``: ``parameters.yaml`` (link, discretization, weight families,
        Table 2, optimizer settings).

    Returns
    -------
    Result
        Natural and clamped frequencies [rad/s], Table 1, the convergence study (J2 of the
        printed Table 2 controllers per number of modes), the clamped-free basis and the
        premise at mu = 0.8 and 1.
    """
    P = load(data_dir)
    om = default_grid(P.optimizer.omega_lo, P.optimizer.omega_hi, P.optimizer.per_decade)
    conv = {"n_elastic": [], "natural_frequencies": [], "clamped_frequencies": [], "J2_at_published": [],
            "J2_reoptimized_n1": [], "Kp_reoptimized_n1": []}
    for ne in range(1, 7):
        d = replace(P.disc, n_elastic=ne)
        M = mdl.Model(P.link, d, P.mu, P.weights)
        conv["n_elastic"].append(ne)
        conv["natural_frequencies"].append(mdl.natural_frequencies(P.link, d).tolist())
        conv["clamped_frequencies"].append(mdl.clamped_frequencies(P.link, d).tolist())
        conv["J2_at_published"].append([optimize.j2(M, r.Kp, controllers.ritz(r.a, r.h)) for r in P.table2])
        r1 = P.table2[0]
        d1 = optimize.optimize_ritz(M, np.array([r1.h[0], r1.a, r1.Kp]), om, margin=P.optimizer.spr_margin,
                                  ftol=P.optimizer.ftol, maxiter=P.optimizer.maxiter)
        conv["J2_reoptimized_n1"].append(d1.J2)
        conv["Kp_reoptimized_n1"].append(float(d1.x[-1]))
    alt = replace(P.disc, basis="clamped_free")
    Ma = mdl.Model(P.link, alt, P.mu, P.weights)
    pr08, pr1 = premise(P, P.mu), premise(P, 1.0)
    premise_unit = ("u -> rho_mu' with the Kp loop closed: {mu [-], pole_frequencies [rad/s], zero_frequencies "
                    "[rad/s], zeros_off_axis [1/s] (max |Re z|), gain_positive, interlacing, min_re_g_damped "
                    "[m/(N s)], omega_min_re_g_damped [rad/s], kyp_pr_feasible, kyp_status, kyp_solver, is_pr}")
    v = Values()
    v.update({"natural_frequencies": mdl.natural_frequencies(P.link, P.disc).tolist(),
              "clamped_frequencies": mdl.clamped_frequencies(P.link, P.disc).tolist()}, "rad/s")
    v.add("plant_order", 2 * (P.disc.n_elastic + 1), "states")
    v.add("table1", [P.link.L, P.link.m, P.link.E, P.link.I, P.link.J_hub, P.link.m_tip, P.table1_extra["h"],
                     P.table1_extra["w"], P.table1_extra["m_hub"]],
          "[L m, m kg, E Pa, I m^4, J_hub kg m^2, m_tip kg, h m, w m, m_hub kg]")
    v.add("total_inertia", float(mdl.mass_stiffness(P.link, P.disc)[0][0, 0]), "kg m^2")
    v.add("convergence", conv, "{n_elastic, natural_frequencies [rad/s], clamped_frequencies [rad/s], J2_at_published "
                               "[-] (per Table 2 row), J2_reoptimized_n1 [-], Kp_reoptimized_n1 [N/m]}, each a list "
                               "over n_elastic = 1..6")
    v.add("clamped_free_basis", {"natural_frequencies": mdl.natural_frequencies(P.link, alt).tolist(),
                                 "J2_at_published": [optimize.j2(Ma, r.Kp, controllers.ritz(r.a, r.h))
                                                     for r in P.table2]},
          "clamped-free assumed modes: {natural_frequencies [rad/s], J2_at_published [-] per Table 2 row}")
    v.update({"premise_mu08": pr08, "premise_mu1": pr1}, premise_unit)
    v.add("pr_at_mu08", pr08["is_pr"], "bool (u -> rho_mu' PR at mu = 0.8: premise_mu08.is_pr)")
    v.add("pr_at_mu1", pr1["is_pr"], "bool (u -> rho_mu' PR at mu = 1: premise_mu1.is_pr)")
    return Result(v, provenance={"kyp_solver": "CLARABEL"})
