"""Result ``model``: natural frequencies, modal data, mu* and the rigid-mode closed-loop
eigenvalues of the PD law at mu = mu* (Damaren 2000, Sec. 5)."""
from __future__ import annotations

import numpy as np

from replicate.runtime.result import Result, Series
from replicate.damaren2000 import model
from replicate.damaren2000.params import load

__all__ = ["compute", "rigid_eigenvalues", "small_rate_feedback", "OMEGA2_PRINTED_HZ", "SEC3_MU", "SEC3_EPS"]

#: Sec. 5 prints omega_2 = 113 Hz; see data/damaren2000/errata.yaml (omega2_table1)
OMEGA2_PRINTED_HZ = 113.0
#: the mu of Sec. 3's statements on every vibration mode (small rate feedback, minimum phase)
SEC3_MU = np.round(np.arange(0.0, 1.2 + 1e-9, 0.01), 2)
#: the small rate gain u = -eps rho_mu' of Sec. 3 [N m s/rad]
SEC3_EPS = 1e-3


def small_rate_feedback(a, mu: float, eps: float = SEC3_EPS) -> np.ndarray:
    """Real parts [1/s] of the closed-loop eigenvalues of each vibration mode under the small
    rate feedback u = -eps rho_mu' of Sec. 3 (undamped model): the eigenvalue nearest
    j omega_alpha, one per mode, ascending in omega."""
    w = model.natural_frequencies(a)
    ev = np.linalg.eigvals(model.pd_closed_loop(a, mu, eps, 0.0))
    return np.array([ev[np.argmin(np.abs(ev - 1j * wa))].real for wa in w])


def rigid_eigenvalues(M_t: float, Kd: float, Lambda: float) -> np.ndarray:
    """Roots of M_t s^2 + Kd s + Kd Lambda = 0: the rigid mode (eq. 25) under
    f = -Kd (rho' + Lambda rho) when mu = mu* makes every vibration mode unobservable."""
    return np.roots([M_t, Kd, Kd * Lambda])


def compute(options, data_dir) -> Result:
    """Natural frequencies, modal data, mu* and the rigid-mode eigenvalues of the PD
    law at mu = mu* (Damaren 2000, Sec. 5).

    Parameters
    ----------
    options : dict
        Unused (the result has no options).
    data_dir : Path
        ``data/damaren2000/``: ``parameters.yaml`` (Table 1 apparatus, controller gains).

    Returns
    -------
    Result
        Inertias [kg m^2], stiffnesses [N m/rad], gains, natural frequencies [rad/s, Hz],
        mode shapes, modal residues at mu*, the per-mode passivity limits of mu, the rigid
        closed-loop eigenvalues [rad/s] (rigid and full model); log ``rigid_step``.
    """
    P = load(data_dir)
    a, c = P.apparatus, P.controller
    w, Q = model.modes(a)
    mu = a.mu_star
    lam = rigid_eigenvalues(a.M_t, c.Kd, c.Lambda)
    lam = lam[np.argsort(-lam.imag)]
    # closed loop of the full (flexible, undamped) model at mu = mu*: the rigid pair is there too
    Acl = model.pd_closed_loop(a, mu, c.Kd, c.Lambda)
    ev = np.linalg.eigvals(Acl)
    rigid_full = ev[np.argsort(np.abs(ev - lam[0]))[:1]]
    M = model.mass_matrix(a)
    # step of rho_d = 1 rad under f = -Kd (rho_mu' + Lambda (rho_mu - rho_d)) at mu = mu*
    from scipy.linalg import expm

    A, B, C = model.state_space(a, mu, friction=False)
    b = B[:, 0] * c.Kd * c.Lambda
    x_eq = -np.linalg.solve(Acl, b)
    t = np.linspace(0.0, 1.0, 501)
    dt = t[1] - t[0]
    Phi = expm(Acl * dt)
    X = np.empty((t.size, 6))
    x = np.zeros(6)
    for k in range(t.size):
        X[k] = x
        x = x_eq + Phi @ (x - x_eq)
    y = X @ C.T
    series = Series("rigid_step", t, {"/outputs": {"rho_mu": y[:, 0], "rho_nc": y[:, 1], "rho_co": y[:, 2]}},
                    units={"rho_mu": "rad", "rho_nc": "rad", "rho_co": "rad"},
                    solver={"method": "exact matrix exponential", "dt": dt})
    from dataclasses import replace

    from scipy.optimize import brentq

    J2_printed = brentq(lambda J2: model.natural_frequencies(replace(a, J2=J2))[1] / (2 * np.pi) - OMEGA2_PRINTED_HZ,
                        1e-7, 1e-3, xtol=1e-12)
    re = np.array([small_rate_feedback(a, m) for m in SEC3_MU])
    below, above = SEC3_MU < mu, SEC3_MU > mu
    # minimum phase over mu != 1 (at mu = 1, rho_nc, two zeros go to infinity)
    zmax = {float(m): float(np.max(model.zeros_undamped(a, m).real)) for m in SEC3_MU if abs(m - 1.0) > 1e-9}
    w_scale = float(np.max(w))
    rhp = {m: z > 1e-6 * w_scale for m, z in zmax.items()}
    used = {"J1": a.J1, "J2": a.J2, "J3": a.J3, "k1": a.k1, "k2": a.k2, "Kd": c.Kd, "Lambda": c.Lambda,
            "Ts": c.Ts, "Gamma": c.Gamma}
    values = {
        **used,
        "mu_star": mu,
        "J2_for_printed_omega2": J2_printed,
        "natural_frequencies": w.tolist(),
        "natural_frequencies_hz": (w / (2 * np.pi)).tolist(),
        "rigid_eigenvalues": [[float(z.real), float(z.imag)] for z in lam],
        "rigid_eigenvalues_full_model": [[float(z.real), float(z.imag)] for z in rigid_full],
        "mode_shapes": Q.tolist(),
        "modal_residues_at_mu_star": model.modal_residues(a, mu).tolist(),
        "mu_passive_limits": [float(v) if np.isfinite(v) else None for v in model.mu_passive_limits(a)],
        "mass_matrix": M.tolist(),
        "mass_matrix_min_eig": float(np.linalg.eigvalsh(M).min()),
        "M_t": a.M_t,
        "output_over_input_coefficient_at_mu_star": (
            model.modal_residues(a, mu) / model.modal_residues(a, 0.0)).tolist(),
        "sec3_mu_grid": SEC3_MU.tolist(),
        "small_rate_feedback_real_parts": re.tolist(),
        "small_rate_feedback_stabilizes_every_mode_below_mu_star": bool(np.all(re[below] < 0)),
        "small_rate_feedback_destabilizes_every_mode_above_mu_star": bool(np.all(re[above] > 0)),
        "small_rate_feedback_stable_modes_above_mu_star": [
            [i + 1 for i in range(re.shape[1]) if re[k, i] < 0] for k in np.nonzero(above)[0]],
        "mode2_stable_above_mu_star_mu": [float(m) for m, r in zip(SEC3_MU, re) if m > mu and r[1] < 0],
        "minimum_phase_below_mu_star": not any(v for m, v in rhp.items() if m < mu),
        "nonminimum_phase_above_mu_star": all(v for m, v in rhp.items() if m > mu),
        "zeros_max_real_part": [zmax.get(float(m)) for m in SEC3_MU],
    }
    units = {"J1": "kg m^2", "J2": "kg m^2", "J3": "kg m^2", "k1": "N m/rad", "k2": "N m/rad",
             "Kd": "N m s/rad", "Lambda": "1/s", "Ts": "s", "Gamma": "kg m^2 s^2",
             "mu_star": "", "J2_for_printed_omega2": "kg m^2 (J2 that would give omega_2 = 113 Hz)", "natural_frequencies": "rad/s", "natural_frequencies_hz": "Hz",
             "rigid_eigenvalues": "rad/s ([re, im])", "rigid_eigenvalues_full_model": "rad/s ([re, im])",
             "mode_shapes": "rad (mass-normalized)", "modal_residues_at_mu_star": "1/(kg m^2)",
             "mu_passive_limits": "(null: never loses passivity)", "mass_matrix": "kg m^2",
             "mass_matrix_min_eig": "kg m^2", "M_t": "kg m^2",
             "output_over_input_coefficient_at_mu_star": "c_alpha / b_alpha per mode at mu* (0: unobservable)",
             "sec3_mu_grid": "mu of the Sec. 3 statements (0 to 1.2, step 0.01)",
             "small_rate_feedback_real_parts": f"1/s, [[mode 1, mode 2] per grid mu], u = -{SEC3_EPS} rho_mu'",
             "small_rate_feedback_stabilizes_every_mode_below_mu_star": "every grid mu < mu*: both modes stable",
             "small_rate_feedback_destabilizes_every_mode_above_mu_star": "every grid mu > mu*: both modes unstable",
             "small_rate_feedback_stable_modes_above_mu_star": "per grid mu > mu*: the 1-based modes still stable",
             "mode2_stable_above_mu_star_mu": "grid mu > mu* where mode 2 stays stable",
             "minimum_phase_below_mu_star": "no zero of G(s) (model.zeros_undamped) in the right half plane, grid mu < mu*",
             "nonminimum_phase_above_mu_star": "a right-half-plane zero at every grid mu > mu* (mu = 1 skipped)",
             "zeros_max_real_part": "rad/s per grid mu (null at mu = 1: rho_nc, zeros at infinity)"}
    return Result(values=values, units=units, series=(series,))
