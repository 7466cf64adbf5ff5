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
* The rank-one residue structure and ref. [20]'s large-payload statement (issue 29, item 4;
  the derivation, equations (R1)-(R10), is :mod:`replicate.forbes2011.twolink.residues`):
  per elastic mode the misalignment theta_k between c_k and b_k and the eigenvalues of the
  symmetric part of R_k, over the link-2 payload x1, x10, x100, x1000 (mass and inertia
  together, and mass alone) and 1, 2, 3 modes per link; each checked against the
  derivation's prediction (rank one, (R6), the O(1/s) rates of (R8), (R10), the limit (R9)).
* Energy drift of the unforced, undamped nonlinear model (integrator check).
"""
from __future__ import annotations

import numpy as np

from replicate.runtime.result import ComputeError, Result, Series, Values
from replicate.forbes2011.twolink import evaluation
from replicate.forbes2011.twolink import model as mdl

__all__ = ["compute", "table3_consistency", "residue_asymmetry", "modes", "payload_sweep", "PAYLOAD_SCALES", "SWEEP_MODES", "SCALINGS",
           "IDENTITY_TOL", "ANGLE_BAND", "RATE_FACTOR", "LIMIT_BAND"]

#: link-2 payload multipliers of the sweep (Table 3's payload x1 to x1000)
PAYLOAD_SCALES = (1.0, 10.0, 100.0, 1000.0)
#: elastic coordinates per link of the sweep
SWEEP_MODES = (1, 2, 3)
#: what the multiplier scales: the payload's mass and rotary inertia together (a heavier body
#: of the same shape: Arm payload_scale, as the robustness runs), or its mass alone
SCALINGS = ("mass_and_inertia", "mass_only")
#: relative error allowed in the rank-one identity (R4) and the closed form (R6): round-off of
#: the eigendecomposition of A, amplified by close poles (374 and 378 rad/s with the mass
#: alone x1000 and one mode per link: 3e-8 measured; <= 1e-11 at Table 3's payload). A wrong
#: structure differs at O(1): c_k c_k^T, or b_k b_k^T, against c_k b_k^T differ by |c_k - b_k|
IDENTITY_TOL = 1e-6
#: a relative change of a misalignment smaller than this is not a decrease (eigenvector
#: round-off is ~1e-12 relative; the sweep's smallest step is 4 %)
ANGLE_BAND = 1e-6
#: the laws (R8), (R10) predict, between x100 and x1000, (theta - theta_lim) falling by 10
#: (O(1/s)) and lambda_min(S_k) by 10 for the payload mode of (R10) (O(1/s)) and by 100 for
#: every other mode (O(1/s^2)), up to O(1/s); a measured ratio within a factor RATE_FACTOR of
#: the prediction agrees (a factor 2 separates 1/s from 1/sqrt(s), 3.2, and from 1/s^2, 100)
RATE_FACTOR = 2.0
#: an extrapolated limit |theta| below LIMIT_BAND x the x1 worst misalignment counts as zero:
#: near the geometric middle of the two outcomes (mass alone: <= 3e-4 of it, the O(1/s^2)
#: remainder of the extrapolation; mass and inertia: 0.25-0.6 of it), 25x from either
LIMIT_BAND = 1e-2


def table3_consistency(t3, density: float) -> dict:
    """Table 3 against itself: I = h w^3 / 12 and m = rho L h w (rho: ``choices.density``)
    with the printed width and with w = 5 mm, and the width the printed I needs (summary keys)."""
    w5 = 0.005
    I_w4, m_w4 = t3.h * t3.w**3 / 12.0, density * t3.L * t3.h * t3.w
    I_w5, m_w5 = t3.h * w5**3 / 12.0, density * t3.L * t3.h * w5
    return {"I_printed": t3.I, "I_from_printed_w": I_w4, "I_from_w_5mm": I_w5,
            "w_from_printed_I": (12.0 * t3.I / t3.h) ** (1.0 / 3.0),
            "m_link_printed": t3.m_link, "m_from_printed_w": m_w4, "m_from_w_5mm": m_w5,
            "table3_consistent_as_printed": bool(abs(I_w4 - t3.I) / t3.I < 1e-3 and abs(m_w4 - t3.m_link) / t3.m_link < 1e-3),
            "table3_consistent_w_5mm": bool(abs(I_w5 - t3.I) / t3.I < 1e-3 and abs(m_w5 - t3.m_link) / t3.m_link < 1e-3)}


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


def _arm_scaled(P, n: int, scale: float, scaling: str):
    """The arm with n modes per link and its link-2 payload scaled (``SCALINGS``)."""
    from dataclasses import replace

    if scaling == "mass_and_inertia":
        return P.arm(n_modes=(n, n), payload_scale=scale)
    base = P.arm(n_modes=(n, n))
    return replace(base, m_tip2=base.m_tip2 * scale)


def payload_sweep(P, theta_b, mu: float) -> dict:
    """The residues of u -> rho_mu' over ``SCALINGS`` x ``SWEEP_MODES`` x ``PAYLOAD_SCALES``
    and the derivation's predictions checked on them (module docstring; equations of
    :mod:`replicate.forbes2011.twolink.residues`). Plain numbers, lists and dicts."""
    from replicate.core.decide import improves
    from replicate.forbes2011.twolink import residues as rs

    theta_b = np.asarray(theta_b, dtype=float)
    table, worst, id_err = {}, {}, 0.0
    modal = {}
    for sc in SCALINGS:
        table[sc], worst[sc], modal[sc] = {}, {}, {}
        for n in SWEEP_MODES:
            rows, wn = {}, []
            for s in PAYLOAD_SCALES:
                lin = mdl.linearize(_arm_scaled(P, n, s, sc), theta_b, mu)
                r = rs.modal_residues(lin, mu)
                om, R = rs.state_space_residues(lin, mu)
                if om.size != r["omega"].size:
                    raise ComputeError(f"twolink_model: {om.size} elastic poles of A against {r['omega'].size} "
                                       f"elastic modes ({sc}, {n} modes per link, payload x{s:g})")
                for k in range(om.size):
                    ref = np.outer(r["c"][:, k], r["b"][:, k])
                    id_err = max(id_err, float(np.abs(R[k] - ref).max() / np.abs(ref).max()),
                                 float(abs(om[k] - r["omega"][k]) / r["omega"][k]))
                scl = np.maximum(np.abs(r["lambda_max"]), np.abs(r["lambda_min"]))
                id_err = max(id_err, float(np.max(np.abs(r["lambda_min"] - r["lambda_min_closed"]) / scl)),
                             float(np.max(np.abs(r["lambda_max"] - r["lambda_max_closed"]) / scl)))
                rows[f"{s:g}"] = {"omega": r["omega"].tolist(), "theta": r["theta"].tolist(),
                                  "lambda_min": r["lambda_min"].tolist(), "lambda_max": r["lambda_max"].tolist(),
                                  "ratio": (r["lambda_min"] / r["lambda_max"]).tolist(),
                                  "lambda_min_over_rigid": (r["lambda_min"] / r["rigid_lambda_max"]).tolist()}
                modal[sc][(n, s)] = r
                wn.append(float(np.max(np.abs(r["theta"]))))
            table[sc][str(n)] = rows
            worst[sc][str(n)] = wn
    # the limit pencil (R9) per modes per link (mass and inertia), and its absence (mass alone)
    pencil = {}
    for n in SWEEP_MODES:
        arm = P.arm(n_modes=(n, n))
        q0 = np.zeros(arm.nq)
        q0[:2] = theta_b
        T = mdl.payload_jacobian(arm, q0)
        Jt, Je = mdl.jacobians(arm, q0)
        pencil[str(n)] = {sc: rs.limit_payload_mode(arm.K, T, arm.m_tip2, arm.J_tip2 if sc == "mass_and_inertia"
                                                    else 0.0, Jt, Je, mu) for sc in SCALINGS}
    # per mode, the O(1/s) rate between x100 and x1000 (sorted by frequency; the payload mode
    # of (R10) is the elastic mode whose omega^2 s approaches lambda*: the lowest one)
    s1, s2 = PAYLOAD_SCALES[-2], PAYLOAD_SCALES[-1]
    rates, lrates, rate_ok, extrap = {}, {}, {}, {}
    step = s2 / s1

    def agrees(x, predicted):
        return predicted / RATE_FACTOR <= x <= predicted * RATE_FACTOR

    for sc in SCALINGS:
        rates[sc], lrates[sc], extrap[sc] = {}, {}, {}
        ok = True
        for n in SWEEP_MODES:
            a, b = modal[sc][(n, s1)], modal[sc][(n, s2)]
            pen = pencil[str(n)][sc]
            lim = np.zeros(a["theta"].size)
            lam_pred = np.full(a["theta"].size, step ** 2)
            if pen["count"] == 1:
                lim[0] = pen["theta_star"]
                lam_pred[0] = step
            rr = ((a["theta"] - lim) / (b["theta"] - lim)).tolist()
            lr = (a["lambda_min"] / b["lambda_min"]).tolist()
            rates[sc][str(n)] = rr
            lrates[sc][str(n)] = lr
            ok = ok and all(agrees(x, step) for x in rr) and all(agrees(x, p) for x, p in zip(lr, lam_pred))
            # Richardson on the worst misalignment (theta = theta_lim + A/s): the model's limit
            w1, w2 = worst[sc][str(n)][-2], worst[sc][str(n)][-1]
            extrap[sc][str(n)] = float((s2 * w2 - s1 * w1) / (s2 - s1))
        rate_ok[sc] = bool(ok)
    decreasing = {sc: bool(all(improves(b, a, band=ANGLE_BAND) for n in SWEEP_MODES
                               for a, b in zip(worst[sc][str(n)], worst[sc][str(n)][1:]))) for sc in SCALINGS}
    limit_passive = {sc: bool(all(abs(extrap[sc][str(n)]) <= LIMIT_BAND * worst[sc][str(n)][0] for n in SWEEP_MODES))
                     for sc in SCALINGS}
    # the pencil's theta* against the model's extrapolated limit: equal up to the O(1/s^2)
    # remainder of the extrapolation (<= 1e-3 relative at x100, x1000)
    pencil_err = max(abs(extrap["mass_and_inertia"][str(n)] - abs(pencil[str(n)]["mass_and_inertia"]["theta_star"]))
                     / abs(pencil[str(n)]["mass_and_inertia"]["theta_star"]) for n in SWEEP_MODES)
    return {"table": table, "worst_theta": worst, "identity_max_error": id_err,
            "rank_one_identity": bool(id_err <= IDENTITY_TOL), "pencil": pencil, "rate_ratio": rates, "lambda_rate_ratio": lrates,
            "rate_consistent": rate_ok, "limit_theta_extrapolated": extrap, "worst_theta_decreases": decreasing,
            "limit_passive": limit_passive, "pencil_limit_error": float(pencil_err),
            "pencil_limit_consistent": bool(pencil_err <= 1e-3
                                            and all(pencil[str(n)]["mass_only"]["count"] == 0 for n in SWEEP_MODES))}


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
    c3 = table3_consistency(t3, ch.density)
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
    v.update({k: c3[k] for k in ("I_printed", "I_from_printed_w", "I_from_w_5mm")}, "m^4")
    v.add("w_from_printed_I", c3["w_from_printed_I"], "m")
    v.update({k: c3[k] for k in ("m_link_printed", "m_from_printed_w", "m_from_w_5mm")}, "kg")
    v.add("table3_consistent_as_printed", c3["table3_consistent_as_printed"],
          "bool (I = h w^3 / 12 and m = rho L h w within 0.1 % at the printed w)")
    v.add("table3_consistent_w_5mm", c3["table3_consistent_w_5mm"], "bool (the same with w = 5 mm)")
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
    sw = payload_sweep(P, mv.theta_b, mv.mu)
    v.add("residue_sweep", sw["table"],
          "{scaling: {modes per link: {payload multiplier: {omega [rad/s], theta [rad] (signed angle from b_k to c_k), "
          "lambda_min, lambda_max [1/kg] (eigenvalues of (R_k + R_k^T)/2; u in N, rho_mu' in m/s), "
          "ratio (lambda_min / lambda_max) [-], lambda_min_over_rigid (lambda_min / the rigid residue's largest "
          "eigenvalue) [-]} per elastic mode, lowest first}}} (mu = 0.8; twolink.residues)")
    v.add("residue_worst_theta", sw["worst_theta"],
          "rad: {scaling: {modes per link: max_k |theta_k| per payload multiplier x1, x10, x100, x1000}}")
    v.add("residue_identity_max_error", sw["identity_max_error"],
          "(max relative error of R_k = c_k b_k^T against 2 x the residues of A's eigendecomposition, of the pole "
          "frequencies, and of the closed form (R6), over the sweep)")
    v.add("residue_rank_one_identity", sw["rank_one_identity"], "bool (residue_identity_max_error <= IDENTITY_TOL)")
    v.add("residue_limit_pencil", sw["pencil"],
          "{modes per link: {scaling: {lambda_star [rad^2/s^2 x multiplier], theta_star [rad], count}}} ((R9); "
          "count 0: no payload-rotation mode)")
    v.add("residue_rate_ratio", sw["rate_ratio"],
          "{scaling: {modes per link: (theta(x100) - theta_lim) / (theta(x1000) - theta_lim) per elastic mode}} "
          "(theta_lim: theta_star for the payload mode, else 0; (R8), (R10) predict 10)")
    v.add("residue_lambda_rate_ratio", sw["lambda_rate_ratio"],
          "{scaling: {modes per link: lambda_min(x100) / lambda_min(x1000) per elastic mode}} ((R10) predicts 10 "
          "for the payload mode, (R8) 100 for every other)")
    v.add("residue_rate_consistent", sw["rate_consistent"],
          "{scaling: bool (every residue_rate_ratio and residue_lambda_rate_ratio within RATE_FACTOR of the "
          "prediction)}")
    v.add("residue_limit_theta_extrapolated", sw["limit_theta_extrapolated"],
          "rad: {scaling: {modes per link: (s2 w(s2) - s1 w(s1)) / (s2 - s1) of the worst misalignment at x100, x1000}}")
    v.add("residue_worst_theta_decreases", sw["worst_theta_decreases"],
          "{scaling: bool (the worst misalignment decreases at every step x1 -> x1000, every modes per link; "
          "core.decide.improves, ANGLE_BAND)}")
    v.add("residue_limit_passive", sw["limit_passive"],
          "{scaling: bool (the extrapolated limit misalignment is zero, |theta| <= LIMIT_BAND x the x1 worst, for "
          "every modes per link)}")
    v.add("residue_pencil_limit_error", sw["pencil_limit_error"],
          "(max relative difference of residue_limit_theta_extrapolated and |theta_star| of (R9), mass and inertia)")
    v.add("residue_pencil_limit_consistent", sw["pencil_limit_consistent"],
          "bool (residue_pencil_limit_error <= 1e-3, and (R9) has no payload mode when the mass alone is scaled)")
    v.add("energy_relative_drift", drift, "(max - min)/E0 over the horizon")
    v.add("energy_drift_horizon", horizon, "s")
    prov = {"kyp_solver": "CLARABEL", "energy_nfev": nfev, "energy_ok": ok}
    return Result(v, series=(series,), provenance=prov)
