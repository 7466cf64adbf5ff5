"""Result ``model``: natural frequencies, modal data, mu* and the rigid-mode closed-loop
eigenvalues of the PD law at mu = mu* (Damaren 2000, Sec. 5)."""
from __future__ import annotations

import numpy as np

from replicate.runtime.result import Result, Series
from replicate.damaren2000 import model
from replicate.damaren2000.params import load

__all__ = ["compute", "rigid_eigenvalues", "OMEGA2_PRINTED_HZ"]

#: Sec. 5 prints omega_2 = 113 Hz; see data/damaren2000/errata.yaml (omega2_table1)
OMEGA2_PRINTED_HZ = 113.0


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
    series = Series("rigid_step", t, {"outputs": {"rho_mu": y[:, 0], "rho_nc": y[:, 1], "rho_co": y[:, 2]}},
                    units={"rho_mu": "rad", "rho_nc": "rad", "rho_co": "rad"},
                    solver={"method": "exact matrix exponential", "dt": dt})
    from dataclasses import replace

    from scipy.optimize import brentq

    J2_printed = brentq(lambda J2: model.natural_frequencies(replace(a, J2=J2))[1] / (2 * np.pi) - OMEGA2_PRINTED_HZ,
                        1e-7, 1e-3, xtol=1e-12)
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
    }
    units = {"J1": "kg m^2", "J2": "kg m^2", "J3": "kg m^2", "k1": "N m/rad", "k2": "N m/rad",
             "Kd": "N m s/rad", "Lambda": "1/s", "Ts": "s", "Gamma": "kg m^2 s^2",
             "mu_star": "", "J2_for_printed_omega2": "kg m^2 (J2 that would give omega_2 = 113 Hz)", "natural_frequencies": "rad/s", "natural_frequencies_hz": "Hz",
             "rigid_eigenvalues": "rad/s ([re, im])", "rigid_eigenvalues_full_model": "rad/s ([re, im])",
             "mode_shapes": "rad (mass-normalized)", "modal_residues_at_mu_star": "1/(kg m^2)",
             "mu_passive_limits": "(null: never loses passivity)", "mass_matrix": "kg m^2",
             "mass_matrix_min_eig": "kg m^2", "M_t": "kg m^2"}
    return Result(values=values, units=units, series=(series,))
