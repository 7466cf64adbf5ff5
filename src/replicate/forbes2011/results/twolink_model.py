"""Result ``twolink_model``: the two-link arm of Forbes & Damaren 2011 (Sec. 3.1, Table 3)
checked against itself and against the paper's premises.

* Table 3 self-consistency: I = h w^3 / 12 and m = rho L h w with the printed width
  (4 mm) and with w = 5 mm (which makes both agree at rho = 2700 kg/m^3).
* Tip positions at theta_a and theta_b (Sec. 6 prints [1, 0] and [0.8365, -0.4830] m).
* Natural frequencies of the linearized arm about theta_b (joints free, and with the
  joints clamped), their convergence with 1, 2, 3 modes per link.
* Passivity of u -> rho_mu' (Sec. 3.1, eq. 2) at mu = 0.8 and mu = 1: modal residues
  (R_k = c_k b_k^T must be symmetric PSD for a lossless PR map), the minimum Hermitian part
  of G(j omega) + G^H(j omega) normalized by |G|, and the KYP LMI (non-strict, PR) on the
  Kp-wrapped plant.
* Energy drift of the unforced, undamped nonlinear model (integrator check).
"""
from __future__ import annotations

import numpy as np

from replicate.runtime.result import Result, Series, Values
from replicate.forbes2011.twolink import evaluation
from replicate.forbes2011.twolink import model as mdl

__all__ = ["compute", "residue_asymmetry", "modes"]


def modes(lin):
    """Natural frequencies [rad/s] and mass-normalized mode shapes of M q'' + K q = 0."""
    from scipy.linalg import eigh

    w2, Phi = eigh(lin["K"], lin["M"])
    return np.sqrt(np.clip(w2, 0.0, None)), Phi


def residue_asymmetry(lin, mu):
    """Per mode: eigenvalues of R_k + R_k^T for ``R_k = c_k b_k^T`` (u -> rho_mu' residue at
    s^2 = -omega_k^2; c_k = (J_theta, mu J_e) phi_k, b_k = J_theta phi_theta,k). A lossless map
    is PR iff every R_k is symmetric PSD: the ratio min/max eigenvalue is the violation."""
    w, Phi = modes(lin)
    Jt, Je = lin["J_theta"], lin["J_e"]
    C = np.hstack([Jt, mu * Je])
    ratios = []
    for k in range(Phi.shape[1]):
        c = C @ Phi[:, k]
        b = Jt @ Phi[:2, k]
        ev = np.linalg.eigvalsh(np.outer(c, b) + np.outer(b, c))
        ratios.append(float(ev[0] / ev[1]) if ev[1] > 0 else -np.inf)
    return w, np.array(ratios)


def _hermitian_sweep(lin, Kp, mu_rate_C, omega):
    """min eig (G + G^H)/2 / max singular value of G over omega for the Kp-wrapped plant."""
    from replicate.core.lti import freqresp

    A = lin["A"] - lin["B"] @ Kp @ lin["C_mu_pos"]
    # the undamped plant, evaluated off its poles (the grid is generic); the free plant
    # (double pole at 0, defective A) by a linear solve per frequency
    G = freqresp(A, lin["B"], mu_rate_C, None, omega, method="auto" if np.any(Kp) else "solve")
    H = 0.5 * (G + np.conj(np.swapaxes(G, 1, 2)))
    mh = np.linalg.eigvalsh(H)[:, 0]
    sv = np.linalg.norm(G, ord=2, axis=(1, 2))
    return mh / sv


def compute(options, data_dir) -> Result:
    """The two-link arm (Sec. 3.1, Table 3) checked against itself and the paper's
    premises (module docstring).

    Parameters
    ----------
    options : dict
        Read by :class:`replicate.forbes2011.twolink.evaluation.Setup`: ``horizon`` [s] (the
        simulation horizon, at least the slew), ``weights_family`` (``position_noise``,
        default, or ``torque_noise``), ``weight_scale`` (default 1), ``workers`` (forked
        processes of the independent slews and searches; the numbers do not depend on it).
    data_dir : Path
        ``data/forbes2011/``: ``twolink.yaml`` (Table 3 arm, manoeuvre, weights, choices).

    Returns
    -------
    Result
        Table 3 consistency, tip positions [m], natural frequencies [rad/s] and their
        convergence, the mass matrix and Jacobians at theta_b, the passivity of u -> rho_mu'
        at mu = 0.8 and 1, the energy drift of the unforced model; log ``energy``.
    """
    from replicate.core.passivity import kyp_certificate

    S = evaluation.setup(data_dir, options)
    P, arm, lin = S.P, S.arm, S.lin
    t3, ch, mv = P.table3, P.choices, P.manoeuvre
    # --- Table 3 consistency ---
    I_w4 = t3.h * t3.w**3 / 12.0
    m_w4 = ch.density * t3.L * t3.h * t3.w
    w5 = 0.005
    I_w5 = t3.h * w5**3 / 12.0
    m_w5 = ch.density * t3.L * t3.h * w5
    w_from_I = (12.0 * t3.I / t3.h) ** (1.0 / 3.0)
    # --- kinematics ---
    q = np.zeros(arm.nq)
    q[:2] = mv.theta_a
    tip_a = mdl.tip(arm, q)
    q[:2] = mv.theta_b
    tip_b = mdl.tip(arm, q)
    # --- modes and convergence ---
    w_free, _ = modes(lin)
    conv = {}
    for nm in (1, 2, 3):
        a2 = P.arm(n_modes=(nm, nm))
        l2 = mdl.linearize(a2, np.array(mv.theta_b), mv.mu)
        wf, _ = modes(l2)
        Kc = l2["K"][2:, 2:]
        Mc = l2["M"][2:, 2:]
        from scipy.linalg import eigh

        wc = np.sqrt(eigh(Kc, Mc, eigvals_only=True))
        conv[str(nm)] = {"free": wf[2:].tolist(), "clamped": wc.tolist()}
    # --- passivity ---
    Kp = np.diag([80.0, 120.0])
    omega = np.logspace(-1, 5, 1201)
    out_pass = {}
    for mu in (mv.mu, 1.0):
        _, ratios = residue_asymmetry(lin, mu)
        C = np.hstack([np.zeros((2, arm.nq)), np.hstack([lin["J_theta"], mu * lin["J_e"]])])
        # avoid evaluating exactly on a pole: the grid is generic
        herm = _hermitian_sweep(lin, 0.0 * Kp, C, omega)
        A = lin["A"] - lin["B"] @ Kp @ lin["C_mu_pos"]
        ky = kyp_certificate(A, lin["B"], C, strict=False)
        out_pass[f"{mu:g}"] = {"residue_ratio_min": float(np.min(ratios)), "residue_ratios": ratios.tolist(),
                               "hermitian_over_gain_min": float(herm.min()),
                               "hermitian_over_gain_min_omega": float(omega[np.argmin(herm)]),
                               "kyp_pr_feasible": bool(ky.feasible), "kyp_status": ky.status}
    # --- energy drift (unforced, undamped) ---
    from replicate.forbes2011.twolink.simulate import energy_drift

    q0 = np.zeros(arm.nq)
    q0[:2] = mv.theta_b
    q0[2:] = 1e-3
    qd0 = np.zeros(arm.nq)
    qd0[:2] = [0.5, -0.5]
    horizon = 0.1
    t, E, nfev, ok = energy_drift(arm, q0, qd0, horizon, method=ch.method, rtol=ch.rtol, atol=ch.atol)
    drift = float((E.max() - E.min()) / E[0])
    series = Series("energy", t, {"/energy": {"E": E, "E_rel_drift": (E - E[0]) / E[0]}},
                    units={"E": "J", "E_rel_drift": "1"}, descriptions={"E_rel_drift": "(E - E(0)) / E(0)"},
                    solver={"method": ch.method, "rtol": ch.rtol, "atol": ch.atol, "nfev": nfev})
    p08, p1 = out_pass[f"{mv.mu:g}"], out_pass["1"]
    v = Values()
    v.update({"I_printed": t3.I, "I_from_printed_w": I_w4, "I_from_w_5mm": I_w5}, "m^4")
    v.add("w_from_printed_I", w_from_I, "m")
    v.update({"m_link_printed": t3.m_link, "m_from_printed_w": m_w4, "m_from_w_5mm": m_w5}, "kg")
    v.add("table3_consistent_as_printed",
          bool(abs(I_w4 - t3.I) / t3.I < 1e-3 and abs(m_w4 - t3.m_link) / t3.m_link < 1e-3),
          "bool (I = h w^3 / 12 and m = rho L h w within 0.1 % at the printed w)")
    v.add("table3_consistent_w_5mm", bool(abs(I_w5 - t3.I) / t3.I < 1e-3 and abs(m_w5 - t3.m_link) / t3.m_link < 1e-3),
          "bool (the same with w = 5 mm)")
    v.add("EI", t3.EI, "N m^2")
    for k, unit in (("L", "m"), ("m_link", "kg"), ("E", "Pa"), ("h", "m"), ("w", "m"), ("I", "m^4"), ("m_tip1", "kg"),
                    ("J_tip1", "kg m^2"), ("m_tip2", "kg"), ("J_tip2", "kg m^2")):
        v.add(f"input_{k}", getattr(t3, k), unit)
    v.add("input_theta_b_deg", [float(np.degrees(x)) for x in mv.theta_b], "deg")
    v.update({"tip_theta_a": tip_a.tolist(), "tip_theta_b": tip_b.tolist()}, "m")
    v.add("natural_frequencies_free", w_free[2:].tolist(), "rad/s (joints free, Kp = 0)")
    v.add("natural_frequencies_by_modes", conv, "rad/s, elastic modes, joints free / clamped, per modes-per-link")
    v.add("mass_matrix_theta_b", lin["M"].tolist(), "kg m^2, kg m, kg")
    v.add("mass_matrix_min_eig", float(np.linalg.eigvalsh(lin["M"]).min()),
          "(smallest eigenvalue of mass_matrix_theta_b, blocks in kg m^2, kg m, kg)")
    v.add("J_theta_b", lin["J_theta"].tolist(), "m/rad (tip velocity per joint rate at theta_b)")
    v.add("J_e_b", lin["J_e"].tolist(), "m/m (tip velocity per elastic rate at theta_b; phi normalized to L)")
    ratio = "(min over modes of min / max eigenvalue of R_k + R_k^T)"
    herm = "(min over omega of min eig (G + G^H)/2 / sigma_max(G), joints free)"
    kyp = "bool (non-strict KYP LMI feasible on the Kp-wrapped plant)"
    v.update({"passivity_mu08_residue_ratio_min": p08["residue_ratio_min"],
              "passivity_mu1_residue_ratio_min": p1["residue_ratio_min"]}, ratio)
    v.update({"passivity_mu08_hermitian_min": p08["hermitian_over_gain_min"],
              "passivity_mu1_hermitian_min": p1["hermitian_over_gain_min"]}, herm)
    v.update({"passivity_mu08_kyp_pr": p08["kyp_pr_feasible"], "passivity_mu1_kyp_pr": p1["kyp_pr_feasible"]}, kyp)
    v.add("passivity", out_pass, "{mu: {residue_ratio_min [-], residue_ratios [-] per mode, hermitian_over_gain_min "
                                 "[-], hermitian_over_gain_min_omega [rad/s], kyp_pr_feasible, kyp_status}} "
                                 "(ratios: see docstring)")
    v.add("mu08_nearly_passive",
          bool(p08["residue_ratio_min"] > -0.01 and p08["hermitian_over_gain_min"] > -0.01),
          "bool (residue and Hermitian ratios > -0.01 at mu = 0.8)")
    v.add("mu1_not_passive", bool(p1["residue_ratio_min"] < -0.1), "bool (residue ratio < -0.1 at mu = 1)")
    v.add("passivity_mu08_residue_ratio_min_payload_x10", float(np.min(residue_asymmetry(
        mdl.linearize(P.arm(payload_scale=10.0), np.array(mv.theta_b), mv.mu), mv.mu)[1])),
          ratio[:-1] + ", link-2 payload x10)")
    v.add("energy_relative_drift", drift, "(max - min)/E0 over the horizon")
    v.add("energy_drift_horizon", horizon, "s")
    prov = {"kyp_solver": "CLARABEL", "energy_nfev": nfev, "energy_ok": ok}
    return Result(v, series=(series,), provenance=prov)
